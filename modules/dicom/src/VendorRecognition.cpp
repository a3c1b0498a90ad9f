#include "VendorRecognition.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>

#include "DicomAttributes.h"
#include "flowlens/core/Error.h"

namespace flowlens::dicom::detail {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> splitValues(const std::string& multi) {
  std::vector<std::string> out;
  std::string current;
  for (char c : multi) {
    if (c == '\\') {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

// Rescale Slope/Intercept of a classic image (identity when absent).
void readRescale(DcmItem& item, PixelMapping& m) {
  m.slope = number(item, DCM_RescaleSlope).value_or(1.0);
  m.intercept = number(item, DCM_RescaleIntercept).value_or(0.0);
  if (m.slope == 0.0) m.slope = 1.0;
}

// Siemens phase images hold phase as a fraction of VENC: centred on 0 when the rescale
// intercept is negative (slope 2, intercept -4096 for 12 bits), else on half the stored range.
void siemensPhaseMapping(PixelMapping& m, int bitsStored) {
  m.unit = PixelMapping::Unit::FractionOfVenc;
  const double half = std::ldexp(1.0, bitsStored - 1);
  if (m.intercept < 0.0) {
    m.centre = 0.0;
    m.halfRange = -m.intercept;
  } else {
    m.centre = m.intercept + m.slope * half;
    m.halfRange = m.slope * half;
  }
}

// Direction named by a Siemens sequence-name suffix: patient axes or the slice normal.
std::optional<Eigen::Vector3d> siemensDirection(const std::string& token, const ImageRecord& r) {
  const std::string t = lower(token);
  if (t == "rl") return Eigen::Vector3d::UnitX();
  if (t == "ap") return Eigen::Vector3d::UnitY();
  if (t == "fh") return Eigen::Vector3d::UnitZ();
  if (t == "in" || t == "through") return r.rowDirection.cross(r.columnDirection).normalized();
  return std::nullopt;
}

FileRecognition recogniseSiemens(DcmDataset& ds, const ImageRecord& base,
                                 const std::vector<std::string>& imageType) {
  FileRecognition out;
  out.vendorStyle = "siemens";
  const std::string flavour = imageType.size() > 2 ? imageType[2] : "";
  const bool velocity = flavour == "P" || std::find(imageType.begin(), imageType.end(),
                                                    "VELOCITY") != imageType.end();
  ImageRecord r = base;
  readRescale(ds, r.mapping);
  if (!velocity) {
    if (flavour != "M") {
      out.ignoredReason = "ImageType " + text(ds, DCM_ImageType) +
                          " marks neither magnitude (M) "
                          "nor phase (P)";
      return out;
    }
    r.role = ImageRole::Magnitude;
    r.encodingLabel = "M";
    out.images.push_back(r);
    return out;
  }
  r.role = ImageRole::Velocity;
  siemensPhaseMapping(r.mapping, r.bitsStored);
  static const std::regex sequencePattern(R"(_v(\d+(?:\.\d+)?)([A-Za-z]+))");
  static const std::regex headerPattern(R"(v(\d+(?:\.\d+)?)_?([A-Za-z]+))");
  std::smatch match;
  const std::string sequenceName = text(ds, DCM_SequenceName);
  std::string venc, token;
  if (std::regex_search(sequenceName, match, sequencePattern)) {
    venc = match[1];
    token = match[2];
    out.vencSource = "SequenceName (0018,0024)";
  } else if (DcmElement* e = findPrivate(ds, 0x0051, "SIEMENS MR HEADER", 0x14)) {
    OFString value;
    e->getOFString(value, 0);
    const std::string s = value.c_str();
    if (std::regex_search(s, match, headerPattern)) {
      venc = match[1];
      token = match[2];
      out.vencSource = "Siemens (0051,1014)";
    }
  }
  if (!venc.empty()) r.vencCmS = std::stod(venc);
  r.encodingLabel = token.empty() ? "unknown direction" : lower(token);
  if (const auto d = siemensDirection(token, r)) {
    r.encodingDirectionLps = *d;
  } else {
    out.ignoredReason = "phase image without a known encoding direction (SequenceName '" +
                        sequenceName + "' has no _v<VENC><rl|ap|fh|in|through> suffix)";
    return out;
  }
  out.images.push_back(r);
  return out;
}

FileRecognition recogniseGe(DcmDataset& ds, const ImageRecord& base, int vasCollapse) {
  FileRecognition out;
  out.vendorStyle = "ge";
  ImageRecord r = base;
  readRescale(ds, r.mapping);
  r.encodingLabel = "vas_collapse " + std::to_string(vasCollapse);
  switch (vasCollapse) {
    case 2:
    case 8:
      r.role = ImageRole::Magnitude;
      out.images.push_back(r);
      return out;
    case 3:
    case 9:
      r.encodingDirectionLps = Eigen::Vector3d::UnitX();
      break;
    case 4:
    case 10:
      r.encodingDirectionLps = Eigen::Vector3d::UnitY();
      break;
    case 5:
    case 11:
      r.encodingDirectionLps = Eigen::Vector3d::UnitZ();
      break;
    case 1:
    case 13:
      out.ignoredReason =
          "GE complex-difference image (vas_collapse " + std::to_string(vasCollapse) + ")";
      return out;
    default:
      out.ignoredReason = "GE speed or other derived image (vas_collapse " +
                          std::to_string(vasCollapse) + "), not a velocity component";
      return out;
  }
  r.role = ImageRole::Velocity;
  r.mapping.unit = PixelMapping::Unit::MmPerS;
  if (const auto scale = numberOf(findPrivate(ds, 0x0019, "GEMS_ACQU_01", 0xE2));
      scale && *scale > 0) {
    r.mapping.mmScale = *scale;
  }
  if (const auto v = numberOf(findPrivate(ds, 0x0019, "GEMS_ACQU_01", 0xCC)); v && *v > 0) {
    r.vencCmS = *v / 10.0;  // stored in mm/s
    out.vencSource = "GE VelocityEncoding (0019,10CC), mm/s";
  }
  out.images.push_back(r);
  return out;
}

FileRecognition recognisePhilips(DcmDataset& ds, const ImageRecord& base, DcmElement* pcVelocity) {
  FileRecognition out;
  out.vendorStyle = "philips";
  double v[3] = {0, 0, 0};
  for (unsigned long i = 0; i < 3; ++i) v[i] = numberOf(pcVelocity, i).value_or(0.0);
  ImageRecord r = base;
  readRescale(ds, r.mapping);
  const int nonzero = (v[0] != 0) + (v[1] != 0) + (v[2] != 0);
  if (nonzero == 3 && v[0] > 0 && v[1] > 0 && v[2] > 0) {
    r.role = ImageRole::Magnitude;
    r.encodingLabel = "PCVelocity all axes";
    out.images.push_back(r);
    return out;
  }
  if (nonzero != 1) {
    out.ignoredReason = "Philips PCVelocity (2001,101A) does not name one encoding axis";
    return out;
  }
  const int axis = v[0] != 0 ? 0 : (v[1] != 0 ? 1 : 2);
  // Philips encodes along its measurement axes M, P, S: P is the in-plane phase-encoding
  // direction, M the other in-plane axis, S the slice normal.
  const bool phaseAlongRows = lower(text(ds, DCM_InPlanePhaseEncodingDirection)) == "row";
  const Eigen::Vector3d p = phaseAlongRows ? r.rowDirection : r.columnDirection;
  const Eigen::Vector3d m = phaseAlongRows ? r.columnDirection : r.rowDirection;
  const Eigen::Vector3d s = r.rowDirection.cross(r.columnDirection).normalized();
  const Eigen::Vector3d axes[3] = {m, p, s};
  static const char* kNames[3] = {"M", "P", "S"};
  r.role = ImageRole::Velocity;
  r.encodingDirectionLps = axes[axis] * (v[axis] > 0 ? 1.0 : -1.0);
  r.vencCmS = std::abs(v[axis]);
  r.encodingLabel = kNames[axis];
  r.mapping.unit = PixelMapping::Unit::CmPerS;
  out.vencSource = "Philips PCVelocity (2001,101A)";
  out.images.push_back(r);
  return out;
}

// A functional-group macro for one frame: per-frame item first, then the shared one.
DcmItem* macro(DcmItem* perFrame, DcmItem* shared, const DcmTagKey& sequence) {
  if (perFrame) {
    if (DcmItem* item = firstItem(*perFrame, sequence)) return item;
  }
  return shared ? firstItem(*shared, sequence) : nullptr;
}

}  // namespace

FileRecognition recogniseClassic(DcmDataset& ds, const ImageRecord& base) {
  if (DcmElement* vas = findPrivate(ds, 0x0043, "GEMS_PARM_01", 0x30)) {
    if (const auto v = numberOf(vas)) return recogniseGe(ds, base, static_cast<int>(*v));
  }
  if (DcmElement* pcv = findPrivate(ds, 0x2001, "Philips Imaging DD 001", 0x1A)) {
    return recognisePhilips(ds, base, pcv);
  }
  const auto imageType = splitValues(text(ds, DCM_ImageType));
  const std::string manufacturer = lower(text(ds, DCM_Manufacturer));
  const std::string sequenceName = text(ds, DCM_SequenceName);
  if (manufacturer.find("siemens") != std::string::npos ||
      std::regex_search(sequenceName, std::regex(R"(_v\d+)"))) {
    return recogniseSiemens(ds, base, imageType);
  }
  FileRecognition out;
  out.ignoredReason =
      "no phase-contrast markers (no Siemens ImageType M/P with sequence name, "
      "no GE vas_collapse, no Philips PCVelocity)";
  return out;
}

FileRecognition recogniseEnhanced(DcmDataset& ds, const ImageRecord& base) {
  FileRecognition out;
  out.vendorStyle = "enhanced";
  const long frames = static_cast<long>(number(ds, DCM_NumberOfFrames).value_or(1.0));
  DcmItem* shared = firstItem(ds, DCM_SharedFunctionalGroupsSequence);
  DcmSequenceOfItems* perFrameSeq = nullptr;
  ds.findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrameSeq);
  if (perFrameSeq == nullptr || static_cast<long>(perFrameSeq->card()) != frames) {
    out.ignoredReason = "Per-frame Functional Groups Sequence missing or not one item per frame";
    return out;
  }
  for (long n = 0; n < frames; ++n) {
    DcmItem* frame = perFrameSeq->getItem(static_cast<unsigned long>(n));
    const std::string where = "frame " + std::to_string(n + 1);
    ImageRecord r = base;
    r.frameInFile = static_cast<int>(n);
    DcmItem* position = macro(frame, shared, DCM_PlanePositionSequence);
    DcmItem* orientation = macro(frame, shared, DCM_PlaneOrientationSequence);
    DcmItem* measures = macro(frame, shared, DCM_PixelMeasuresSequence);
    if (!position || !orientation || !measures) {
      throw InputError(base.file.string() + " " + where +
                       ": plane position, orientation or pixel measures missing");
    }
    const auto ipp = vector3(*position, DCM_ImagePositionPatient);
    const auto row = vector3(*orientation, DCM_ImageOrientationPatient, 0);
    const auto col = vector3(*orientation, DCM_ImageOrientationPatient, 3);
    const auto spacingRow = number(*measures, DCM_PixelSpacing, 0);
    const auto spacingCol = number(*measures, DCM_PixelSpacing, 1);
    if (!ipp || !row || !col || !spacingRow || !spacingCol) {
      throw InputError(base.file.string() + " " + where + ": incomplete plane geometry");
    }
    r.positionLps = *ipp;
    r.rowDirection = row->normalized();
    r.columnDirection = col->normalized();
    r.rowSpacingMm = *spacingRow;
    r.columnSpacingMm = *spacingCol;
    r.spacingBetweenSlicesMm = number(*measures, DCM_SpacingBetweenSlices);
    if (DcmItem* cardiac = macro(frame, shared, DCM_CardiacSynchronizationSequence)) {
      r.triggerTimeMs = number(*cardiac, DCM_NominalCardiacTriggerDelayTime);
    }
    DcmItem* type = macro(frame, shared, DCM_MRImageFrameTypeSequence);
    const std::string component =
        type ? text(*type, DCM_ComplexImageComponent) : text(ds, DCM_ComplexImageComponent);
    if (DcmItem* pvt = macro(frame, shared, DCM_PixelValueTransformationSequence)) {
      readRescale(*pvt, r.mapping);
    }
    if (component == "MAGNITUDE") {
      r.role = ImageRole::Magnitude;
      r.encodingLabel = "MAGNITUDE";
      out.images.push_back(r);
      continue;
    }
    if (component != "PHASE") {
      out.ignoredReason =
          "Complex Image Component '" + component + "' is neither MAGNITUDE nor PHASE";
      out.images.clear();
      return out;
    }
    DcmItem* encoding = macro(frame, shared, DCM_MRVelocityEncodingSequence);
    const auto direction =
        encoding ? vector3(*encoding, DCM_VelocityEncodingDirection) : std::nullopt;
    if (!direction || direction->norm() < 1e-6) {
      out.ignoredReason =
          "phase frames without MR Velocity Encoding Sequence (0018,9197) direction";
      out.images.clear();
      return out;
    }
    r.role = ImageRole::Velocity;
    r.encodingDirectionLps = direction->normalized();
    r.encodingLabel = "MR Velocity Encoding";
    const auto vmin = number(*encoding, DCM_VelocityEncodingMinimumValue);
    const auto vmax = number(*encoding, DCM_VelocityEncodingMaximumValue);
    if (vmax && *vmax > 0) {
      if (vmin && std::abs(*vmin + *vmax) > 1e-3 * *vmax) {
        throw InputError(base.file.string() + " " + where + ": asymmetric velocity encoding (min " +
                         std::to_string(*vmin) + ", max " + std::to_string(*vmax) +
                         " cm/s) is not supported");
      }
      r.vencCmS = *vmax;
      out.vencSource = "Velocity Encoding Maximum Value (0018,9217)";
    }
    // Real World Value Mapping in cm/s wins; else a rescale typed as cm/s; else fraction of VENC.
    DcmItem* rwv = macro(frame, shared, DCM_RealWorldValueMappingSequence);
    DcmItem* units = rwv ? firstItem(*rwv, DCM_MeasurementUnitsCodeSequence) : nullptr;
    const std::string rescaleType = lower(
        macro(frame, shared, DCM_PixelValueTransformationSequence)
            ? text(*macro(frame, shared, DCM_PixelValueTransformationSequence), DCM_RescaleType)
            : "");
    if (units && lower(text(*units, DCM_CodeValue)) == "cm/s") {
      r.mapping.slope = number(*rwv, DCM_RealWorldValueSlope).value_or(1.0);
      r.mapping.intercept = number(*rwv, DCM_RealWorldValueIntercept).value_or(0.0);
      r.mapping.unit = PixelMapping::Unit::CmPerS;
    } else if (rescaleType == "cm/s") {
      r.mapping.unit = PixelMapping::Unit::CmPerS;
    } else {
      siemensPhaseMapping(r.mapping, r.bitsStored);
    }
    out.images.push_back(r);
  }
  return out;
}

}  // namespace flowlens::dicom::detail
