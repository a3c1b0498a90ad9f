#include "flowlens/dicom/PhantomStudyWriter.h"

#include <dcmtk/dcmdata/dcuid.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "DicomAttributes.h"
#include "WriterCommon.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/dicom/SiemensEncoding.h"

namespace fs = std::filesystem;

namespace flowlens::dicom {
namespace detail {

std::string newUid() {
  char buf[100];
  dcmGenerateUniqueIdentifier(buf, SITE_INSTANCE_UID_ROOT);
  return buf;
}

Uint16 clampStored(double value, int bitsStored) {
  const double maxValue = std::ldexp(1.0, bitsStored) - 1.0;
  const double r = std::round(value);
  return static_cast<Uint16>(r < 0.0 ? 0.0 : (r > maxValue ? maxValue : r));
}

Uint16 magnitudeStored(float magnitude) { return clampStored(1000.0 * magnitude, 12); }

void writeCommonModules(DcmDataset& ds, const StudyContext& ctx, int role, int seriesNumber,
                        const std::string& seriesDescription, const std::string& sopClassUid) {
  const auto& o = ctx.options;
  putString(ds, DCM_SpecificCharacterSet, "ISO_IR 100");
  putString(ds, DCM_SOPClassUID, sopClassUid);
  putString(ds, DCM_SOPInstanceUID, newUid());
  putString(ds, DCM_InstanceCreationDate, ctx.date);
  putString(ds, DCM_InstanceCreationTime, ctx.time);
  putString(ds, DCM_PatientName, o.patientName);
  putString(ds, DCM_PatientID, o.patientId);
  putString(ds, DCM_PatientBirthDate, o.patientBirthDate);
  putString(ds, DCM_PatientSex, o.patientSex);
  putString(ds, DCM_StudyInstanceUID, ctx.studyUid);
  putString(ds, DCM_StudyDate, ctx.date);
  putString(ds, DCM_StudyTime, ctx.time);
  putString(ds, DCM_StudyID, "1");
  putString(ds, DCM_AccessionNumber, "FL0001");
  putString(ds, DCM_ReferringPhysicianName, "");
  putString(ds, DCM_StudyDescription, o.studyDescription);
  putString(ds, DCM_Modality, "MR");
  putString(ds, DCM_SeriesInstanceUID, ctx.seriesUid[role]);
  putString(ds, DCM_SeriesNumber, std::to_string(seriesNumber));
  putString(ds, DCM_SeriesDescription, seriesDescription);
  putString(ds, DCM_SeriesDate, ctx.date);
  putString(ds, DCM_SeriesTime, ctx.time);
  putString(ds, DCM_PatientPosition, "HFS");
  putString(ds, DCM_BodyPartExamined, "CHEST");
  putString(ds, DCM_FrameOfReferenceUID, ctx.frameOfReferenceUid);
  putString(ds, DCM_PositionReferenceIndicator, "");
  putString(ds, DCM_Manufacturer, ctx.manufacturer);
  putString(ds, DCM_ManufacturerModelName, ctx.model);
  putString(ds, DCM_InstitutionName, "FlowLens Phantom Laboratory");
  putString(ds, DCM_StationName, "FLOWLENS");
  putString(ds, DCM_DeviceSerialNumber, "0001");
  putString(ds, DCM_SoftwareVersions, "FlowLens phantom writer 1");
  putString(ds, DCM_ContentDate, ctx.date);
  putString(ds, DCM_ContentTime, ctx.time);
}

void saveDataset(DcmFileFormat& file, const fs::path& path) {
  const OFCondition status = file.saveFile(path.c_str(), EXS_LittleEndianExplicit);
  if (status.bad()) {
    throw InputError("cannot write DICOM file " + path.string() + ": " + status.text());
  }
}

}  // namespace detail

namespace {

using namespace detail;

const char* kAxisName[3] = {"L", "P", "S"};

struct VariantEntry {
  StudyVariant variant;
  const char* name;
  std::optional<VendorStyle> style;  // none: every style
};
constexpr VariantEntry kVariants[] = {
    {StudyVariant::Usual, "usual", std::nullopt},
    {StudyVariant::SiemensPrivateFlowCode, "private-flow-code", VendorStyle::Siemens},
    {StudyVariant::SiemensXaEnhanced, "xa-enhanced", VendorStyle::Siemens},
    {StudyVariant::GeComplexDifference, "complex-difference", VendorStyle::GE},
    {StudyVariant::GeScaleDisagrees, "scale-disagrees", VendorStyle::GE},
    {StudyVariant::PhilipsPcVelocityOnly, "pc-velocity-only", VendorStyle::Philips},
};

// Role of the extra GE complex-difference images (after magnitude 0 and velocity 1..3).
constexpr int kComplexDifferenceRole = 4;

// Writes the tags that tell each vendor's importer what the image is, and returns the stored
// pixel values of the plane.
struct ClassicImage {
  int role;  // 0 magnitude, 1..3 velocity along encoding axis role-1, kComplexDifferenceRole
  std::size_t frame;
  int slice;
};

void writeVendorTags(DcmDataset& ds, const StudyContext& ctx, const ClassicImage& im,
                     std::vector<Uint16>& stored, Uint16& pixelRepresentation) {
  const auto& acq = *ctx.acquisition;
  const auto& g = acq.geometry;
  const std::size_t planeSize = static_cast<std::size_t>(g.size[0]) * g.size[1];
  const std::size_t offset = planeSize * static_cast<std::size_t>(im.slice);
  stored.resize(planeSize);
  pixelRepresentation = 0;
  const bool phase = im.role >= 1 && im.role <= 3;
  const int axis = phase ? im.role - 1 : 0;
  const StudyVariant variant = ctx.options.variant;
  const double venc = phase ? acq.encoding[axis].vencCmS : acq.encoding[0].vencCmS;
  const int vencInt = static_cast<int>(std::lround(venc));
  const float* values = phase ? acq.encodedVelocityCmS[im.frame][axis].data() + offset
                              : acq.magnitude[im.frame].data() + offset;

  switch (ctx.options.style) {
    case VendorStyle::Siemens: {
      putString(ds, DCM_ImageType, phase ? "ORIGINAL\\PRIMARY\\P\\ND" : "ORIGINAL\\PRIMARY\\M\\ND");
      const auto codes = siemensCodesFor(g.direction.col(0), g.direction.col(1));
      std::string flowCode = "v";  // appended: GCC 12 warns falsely on "v" + ... (PR 105651)
      flowCode += std::to_string(vencInt) + codes[axis];
      if (variant == StudyVariant::SiemensPrivateFlowCode) {
        // Avanto: SequenceName without the code, which sits in a private string instead.
        putString(ds, DCM_SequenceName, phase ? "*fl3d1" : "*fl3d1r3");
        if (phase)
          ds.putAndInsertString(reservePrivateTag(ds, 0x0051, "SIEMENS MR HEADER", 0x14, EVR_LO),
                                siemensPrivateFlowCode(codes[axis], vencInt).c_str());
      } else {
        putString(ds, DCM_SequenceName, phase ? "*fl3d1_" + flowCode : "*fl3d1r3");
      }
      if (phase) {
        // v = (2 s - 4096) / 4096 VENC, i.e. s = 2048 (v / VENC + 1), 12 bits.
        putString(ds, DCM_RescaleIntercept, "-4096");
        putString(ds, DCM_RescaleSlope, "2");
        putString(ds, DCM_RescaleType, "US");
        for (std::size_t p = 0; p < planeSize; ++p) {
          stored[p] = clampStored(2048.0 * (values[p] / venc + 1.0), 12);
        }
        return;
      }
      break;
    }
    case VendorStyle::GE: {
      putString(ds, DCM_ImageType, phase ? "ORIGINAL\\PRIMARY\\OTHER" : "ORIGINAL\\PRIMARY\\OTHER");
      DcmTag vas = reservePrivateTag(ds, 0x0043, "GEMS_PARM_01", 0x30, EVR_SS);
      const int vasCollapse = phase ? 3 + axis : (im.role == kComplexDifferenceRole ? 7 : 2);
      ds.putAndInsertSint16(vas, static_cast<Sint16>(vasCollapse));
      DcmTag vencTag = reservePrivateTag(ds, 0x0019, "GEMS_ACQU_01", 0xCC, EVR_SS);
      ds.putAndInsertSint16(vencTag, static_cast<Sint16>(std::lround(venc * 10.0)));  // mm/s
      // Velocity Encode Scale = VENC / pi: the stored phase x scale is the velocity in mm/s.
      DcmTag scale = reservePrivateTag(ds, 0x0019, "GEMS_ACQU_01", 0xE2, EVR_DS);
      const double scaleError = variant == StudyVariant::GeScaleDisagrees ? 1.1 : 1.0;
      ds.putAndInsertString(scale, formatDs(scaleError * venc * 10.0 / std::numbers::pi).c_str());
      if (phase) {
        // Signed velocity in mm/s.
        pixelRepresentation = 1;
        for (std::size_t p = 0; p < planeSize; ++p) {
          const long mmPerS = std::lround(values[p] * 10.0);
          stored[p] = static_cast<Uint16>(static_cast<Sint16>(mmPerS));
        }
        return;
      }
      break;
    }
    case VendorStyle::Philips: {
      putString(
          ds, DCM_ImageType,
          phase ? "ORIGINAL\\PRIMARY\\VELOCITY MAP\\P\\PCA" : "ORIGINAL\\PRIMARY\\M_PCA\\M\\PCA");
      ds.putAndInsertString(
          reservePrivateTag(ds, 0x2005, "Philips MR Imaging DD 001", 0x11, EVR_CS),
          phase ? "P" : "M");
      ds.putAndInsertString(reservePrivateTag(ds, 0x2001, "Philips Imaging DD 001", 0x16, EVR_SS),
                            "3");
      // PC Velocity: VENC on the encoded patient axis, 0 on the others (all three: magnitude).
      const Eigen::Vector3d direction =
          phase ? acq.encoding[axis].directionLps : Eigen::Vector3d::Ones();
      std::vector<double> pcVelocity(3);
      for (int c = 0; c < 3; ++c) pcVelocity[c] = std::abs(direction[c]) > 0.5 ? venc : 0.0;
      ds.putAndInsertString(reservePrivateTag(ds, 0x2001, "Philips Imaging DD 001", 0x1A, EVR_FL),
                            formatDs(pcVelocity).c_str());
      if (phase && variant != StudyVariant::PhilipsPcVelocityOnly) {
        // The encoded direction in patient coordinates, inside the private per-frame sequence.
        DcmItem* item = new DcmItem();
        putString(*item, DCM_VelocityEncodingDirection,
                  formatDs({direction[0], direction[1], direction[2]}));
        auto* sequence = new DcmSequenceOfItems(
            reservePrivateTag(ds, 0x2005, "Philips MR Imaging DD 005", 0x0F, EVR_SQ));
        sequence->insert(item);
        ds.insert(sequence, OFTrue);
      }
      // Philips numbers cardiac phases and slices from 1 in private tags.
      ds.putAndInsertString(reservePrivateTag(ds, 0x2001, "Philips Imaging DD 001", 0x08, EVR_IS),
                            std::to_string(im.frame + 1).c_str());
      ds.putAndInsertString(reservePrivateTag(ds, 0x2001, "Philips Imaging DD 001", 0x0A, EVR_IS),
                            std::to_string(im.slice + 1).c_str());
      // Philips rescales each image on its own: the range varies slightly from image to image.
      const double range =
          (phase ? venc : 2.0) * (1.0 + 0.01 * static_cast<double>((im.frame + im.slice) % 5));
      const double slope = 2.0 * range / 4095.0;
      const double intercept = phase ? -range : 0.0;
      putString(ds, DCM_RescaleIntercept, formatDs(intercept));
      putString(ds, DCM_RescaleSlope, formatDs(slope));
      putString(ds, DCM_RescaleType, phase ? "cm/s" : "normalized");
      // Stored values use the rounded header values, so decoding is exact to quantisation.
      const double slopeDs = std::stod(formatDs(slope));
      const double interceptDs = std::stod(formatDs(intercept));
      for (std::size_t p = 0; p < planeSize; ++p) {
        stored[p] = clampStored((values[p] - interceptDs) / slopeDs, 12);
      }
      return;
    }
    case VendorStyle::Enhanced:
      break;
  }
  for (std::size_t p = 0; p < planeSize; ++p) {
    stored[p] = magnitudeStored(values[p]);
  }
}

void writeClassicImage(const StudyContext& ctx, const ClassicImage& im, const fs::path& file) {
  const auto& acq = *ctx.acquisition;
  const auto& g = acq.geometry;
  DcmFileFormat format;
  DcmDataset& ds = *format.getDataset();
  static const char* kRoleDescription[4] = {"magnitude", "velocity 1", "velocity 2", "velocity 3"};
  // GE's complex-difference images join the magnitude series.
  const int seriesRole = im.role == kComplexDifferenceRole ? 0 : im.role;
  std::string description = std::string("4D flow ") + kRoleDescription[seriesRole];
  if (seriesRole > 0 && ctx.options.style != VendorStyle::Philips) {
    description = std::string("4D flow velocity ") + kAxisName[seriesRole - 1];
  }
  writeCommonModules(ds, ctx, seriesRole, 10 + seriesRole, description, UID_MRImageStorage);

  const int imagesPerRole = static_cast<int>(acq.triggerTimesMs.size()) * g.size[2];
  const int instance = static_cast<int>(im.frame) * g.size[2] + im.slice + 1 +
                       (im.role == kComplexDifferenceRole ? imagesPerRole : 0);
  putString(ds, DCM_InstanceNumber, std::to_string(instance));
  putString(ds, DCM_AcquisitionNumber, "1");
  putString(ds, DCM_ScanningSequence, "GR");
  putString(ds, DCM_SequenceVariant, "SP");
  putString(ds, DCM_ScanOptions, "CG");
  putString(ds, DCM_MRAcquisitionType, "3D");
  putString(ds, DCM_RepetitionTime, "5.2");
  putString(ds, DCM_EchoTime, "2.6");
  putString(ds, DCM_EchoTrainLength, "1");
  putString(ds, DCM_FlipAngle, "15");
  putString(ds, DCM_MagneticFieldStrength, "3");
  putString(ds, DCM_ImagingFrequency, "123.25");
  putString(ds, DCM_SliceThickness, formatDs(g.spacingMm[2]));
  putString(ds, DCM_SpacingBetweenSlices, formatDs(g.spacingMm[2]));
  putString(ds, DCM_InPlanePhaseEncodingDirection, "COL");
  putString(ds, DCM_TriggerTime, formatDs(acq.triggerTimesMs[im.frame]));
  putString(ds, DCM_NominalInterval, formatDs(ctx.options.rrIntervalMs));
  putString(ds, DCM_CardiacNumberOfImages, std::to_string(acq.triggerTimesMs.size()));

  const Eigen::Vector3d position = g.lpsFromIjk(Eigen::Vector3d(0.0, 0.0, im.slice));
  putString(ds, DCM_ImagePositionPatient, formatDs({position[0], position[1], position[2]}));
  const Eigen::Vector3d row = g.direction.col(0), col = g.direction.col(1);
  putString(ds, DCM_ImageOrientationPatient,
            formatDs({row[0], row[1], row[2], col[0], col[1], col[2]}));
  putString(ds, DCM_SliceLocation, formatDs(position.dot(g.direction.col(2))));
  // PixelSpacing is (between rows, between columns) = (spacing along j, spacing along i).
  putString(ds, DCM_PixelSpacing, formatDs({g.spacingMm[1], g.spacingMm[0]}));

  std::vector<Uint16> stored;
  Uint16 pixelRepresentation = 0;
  writeVendorTags(ds, ctx, im, stored, pixelRepresentation);
  const bool signedVelocity = pixelRepresentation == 1;
  putUint16(ds, DCM_SamplesPerPixel, 1);
  putString(ds, DCM_PhotometricInterpretation, "MONOCHROME2");
  putUint16(ds, DCM_Rows, static_cast<Uint16>(g.size[1]));
  putUint16(ds, DCM_Columns, static_cast<Uint16>(g.size[0]));
  putUint16(ds, DCM_BitsAllocated, 16);
  putUint16(ds, DCM_BitsStored, signedVelocity ? 16 : 12);
  putUint16(ds, DCM_HighBit, signedVelocity ? 15 : 11);
  putUint16(ds, DCM_PixelRepresentation, pixelRepresentation);
  if (ds.putAndInsertUint16Array(DCM_PixelData, stored.data(), stored.size()).bad()) {
    throw InputError("DICOM writer: cannot store pixel data for " + file.string());
  }
  saveDataset(format, file);
}

const char* manufacturerOf(VendorStyle style) {
  switch (style) {
    case VendorStyle::Siemens:
      return "SIEMENS";
    case VendorStyle::GE:
      return "GE MEDICAL SYSTEMS";
    case VendorStyle::Philips:
      return "Philips Medical Systems";
    case VendorStyle::Enhanced:
      return "FlowLens";
  }
  return "";
}

}  // namespace

std::vector<std::string> variantNames() {
  std::vector<std::string> names;
  for (const auto& v : kVariants) names.emplace_back(v.name);
  return names;
}

std::string variantName(StudyVariant variant) {
  for (const auto& v : kVariants)
    if (v.variant == variant) return v.name;
  return "usual";
}

StudyVariant parseVariant(const std::string& name, VendorStyle style) {
  std::string known;
  for (const auto& v : kVariants) {
    if (v.style && *v.style != style) continue;
    if (name == v.name) return v.variant;
    known += std::string(known.empty() ? "" : ", ") + v.name;
  }
  throw InputError("unknown DICOM variant '" + name + "' for the " + styleName(style) +
                   " style (known: " + known + ")");
}

std::size_t writePhantomStudy(const phantom::SimulatedAcquisition& acquisition,
                              const StudyWriteOptions& options, const fs::path& directory,
                              const Progress& progress) {
  const auto& g = acquisition.geometry;
  if (g.size[0] > 65535 || g.size[1] > 65535) {
    throw InputError("image too large for DICOM rows/columns");
  }
  fs::create_directories(directory);
  StudyContext ctx;
  ctx.acquisition = &acquisition;
  ctx.options = options;
  ctx.studyUid = newUid();
  ctx.frameOfReferenceUid = newUid();
  for (auto& uid : ctx.seriesUid) uid = newUid();
  ctx.dimensionOrganizationUid = newUid();
  ctx.manufacturer = manufacturerOf(options.style);
  ctx.model = "FlowLens " + styleName(options.style) + " phantom";
  parseVariant(variantName(options.variant), options.style);  // refuses another style's variant
  if (options.style == VendorStyle::Enhanced ||
      options.variant == StudyVariant::SiemensXaEnhanced) {
    return writeEnhancedStudy(ctx, directory, progress);
  }

  const std::size_t frames = acquisition.triggerTimesMs.size();
  const std::size_t perRole = frames * static_cast<std::size_t>(g.size[2]);
  const std::size_t roles = options.variant == StudyVariant::GeComplexDifference ? 5 : 4;
  const std::size_t total = roles * perRole;
  std::atomic<std::size_t> done{0};
  // Work is split by (role, frame) so each task writes a whole frame's slices.
  for (std::size_t role = 0; role < roles; ++role) {
    progress.throwIfCancelled();
    progress.report("writing DICOM", static_cast<double>(done.load()) / static_cast<double>(total));
    parallelFor(0, frames, [&](std::size_t f) {
      for (int k = 0; k < g.size[2]; ++k) {
        char name[64];
        // The complex-difference images are named after the magnitude series they join.
        const std::size_t series = 10 + (role == kComplexDifferenceRole ? 0 : role);
        std::snprintf(name, sizeof name, "S%02zu_F%03zu_Z%03d%s.dcm", series, f, k,
                      role == kComplexDifferenceRole ? "_cd" : "");
        writeClassicImage(ctx, {static_cast<int>(role), f, k}, directory / name);
        ++done;
      }
    });
  }
  progress.report("writing DICOM", 1.0);
  return total;
}

}  // namespace flowlens::dicom
