#include "VendorRecognition.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <regex>

#include "DicomAttributes.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/dicom/SiemensEncoding.h"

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

// Bounds on a linear map from stored values: a slope of 0 loses the image, and beyond these no
// 16-bit value maps to a velocity or signal any scanner writes.
constexpr double kMaxMappingSlope = 1e4;
constexpr double kMaxMappingIntercept = 1e8;

// A slope and intercept (Rescale or Real World Value) of `item`, the identity where absent. A value
// that is present but not a number, a slope of 0, or one beyond the bounds above is refused naming
// the file and element: read as the identity it would give wrong velocities without a word.
void readLinearMapping(DcmItem& item, const DcmTagKey& slopeKey, const DcmTagKey& interceptKey,
                       const ImageRecord& r, PixelMapping& m) {
  const auto slope = presentNumber(item, slopeKey, r.file);
  const auto intercept = presentNumber(item, interceptKey, r.file);
  if (slope && (*slope == 0.0 || std::abs(*slope) > kMaxMappingSlope))
    throw InputError(r.file.string() + ": " + elementName(slopeKey) + " of " + formatDs(*slope) +
                     " cannot map stored values (it must be non-zero and within +/-" +
                     formatDs(kMaxMappingSlope) + ")");
  if (intercept && std::abs(*intercept) > kMaxMappingIntercept)
    throw InputError(r.file.string() + ": " + elementName(interceptKey) + " of " +
                     formatDs(*intercept) + " is beyond +/-" + formatDs(kMaxMappingIntercept));
  m.slope = slope.value_or(1.0);
  m.intercept = intercept.value_or(0.0);
}

// Rescale Slope/Intercept of a classic image or a Pixel Value Transformation.
void readRescale(DcmItem& item, ImageRecord& r) {
  readLinearMapping(item, DCM_RescaleSlope, DCM_RescaleIntercept, r, r.mapping);
}

// A VENC a header gives, in cm/s, from `source`: used within kMinVencCmS..kMaxVencCmS; else
// noted in vencProblem, so that the import names it (and --venc can replace it).
void setHeaderVenc(ImageRecord& r, double cmS, const std::string& source) {
  if (cmS >= kMinVencCmS && cmS <= kMaxVencCmS) {
    r.vencCmS = cmS;
    return;
  }
  r.vencCmS.reset();
  r.vencProblem = "the header's VENC, " + formatDs(cmS) + " cm/s from " + source + ", is outside " +
                  formatDs(kMinVencCmS) + "-" + formatDs(kMaxVencCmS) + " cm/s";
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

// A Siemens flow code as SequenceName ("*fl3d1_v150in", "fl3d1_v150fh") or the private
// strings of (0051,xx14) and (0021,xx29) ("v150_through", "v150_inplane_ap") write it.
struct SiemensFlowCode {
  double vencCmS = 0.0;
  std::string code;  // in, through, rl, ap, fh
};

std::optional<SiemensFlowCode> parseSiemensFlowCode(const std::string& text) {
  static const std::regex pattern(
      R"((?:^|[_*])v(\d+(?:\.\d+)?)_?(?:inplane_)?(through|in|rl|ap|fh))", std::regex::icase);
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return std::nullopt;
  return SiemensFlowCode{std::stod(match[1]), lower(match[2])};
}

FileRecognition recogniseSiemens(DcmDataset& ds, const ImageRecord& base,
                                 const std::vector<std::string>& imageType) {
  FileRecognition out;
  out.vendorStyle = "siemens";
  const std::string flavour = imageType.size() > 2 ? imageType[2] : "";
  const bool velocity = flavour == "P" || std::find(imageType.begin(), imageType.end(),
                                                    "VELOCITY") != imageType.end();
  ImageRecord r = base;
  readRescale(ds, r);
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
  const std::string sequenceName = text(ds, DCM_SequenceName);
  std::optional<SiemensFlowCode> flow = parseSiemensFlowCode(sequenceName);
  if (flow) out.vencSource = "SequenceName (0018,0024)";
  // Avanto: (0051,xx14); Avanto Fit and XA: (0021,xx29).
  const std::pair<Uint16, const char*> privateStrings[] = {{0x0051, "SIEMENS MR HEADER"},
                                                           {0x0021, "SIEMENS MR SD"}};
  for (const auto& [group, creator] : privateStrings) {
    if (flow) break;
    const auto value =
        stringValue(findPrivate(ds, group, creator, group == 0x0051 ? 0x14 : 0x29), 0);
    if (value) flow = parseSiemensFlowCode(*value);
    if (flow) out.vencSource = group == 0x0051 ? "Siemens (0051,xx14)" : "Siemens (0021,xx29)";
  }
  const auto direction =
      flow ? siemensEncodingDirection(flow->code, r.rowDirection, r.columnDirection) : std::nullopt;
  if (!direction) {
    out.ignoredReason = "phase image without a known encoding direction (SequenceName '" +
                        sequenceName +
                        "' has no _v<VENC><in|rl|ap|fh> code, nor (0051,xx14) or (0021,xx29))";
    return out;
  }
  setHeaderVenc(r, flow->vencCmS, out.vencSource);
  r.encodingLabel = flow->code;
  r.encodingDirectionLps = *direction;
  out.images.push_back(r);
  return out;
}

FileRecognition recogniseGe(DcmDataset& ds, const ImageRecord& base, int vasCollapse) {
  FileRecognition out;
  out.vendorStyle = "ge";
  ImageRecord r = base;
  readRescale(ds, r);
  r.encodingLabel = "vas_collapse " + std::to_string(vasCollapse);
  // 8-11 are 2-5 for "oblique" acquisitions; what they mean is not verified on real data.
  if (vasCollapse >= 8 && vasCollapse <= 11)
    out.note = "GE vas_collapse " + std::to_string(vasCollapse) + " (oblique) read as " +
               std::to_string(vasCollapse - 6) +
               ": unverified convention, check the encoding-direction report";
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
    case 7:
      out.ignoredReason = "GE complex-difference image (vas_collapse 7): an extra image, not used";
      return out;
    default:
      out.ignoredReason = "GE speed or other derived image (vas_collapse " +
                          std::to_string(vasCollapse) + "), not a velocity component";
      return out;
  }
  r.role = ImageRole::Velocity;
  // The stored value is phase x Velocity Encode Scale, and the scale is VENC / pi: the pixel is
  // the velocity in mm/s already.
  r.mapping.unit = PixelMapping::Unit::MmPerS;
  const auto vencMmS = presentNumber(findPrivate(ds, 0x0019, "GEMS_ACQU_01", 0xCC), r.file,
                                     "GE VelocityEncoding (0019,xxCC)");
  if (vencMmS) {
    out.vencSource = "GE VelocityEncoding (0019,xxCC), mm/s";
    setHeaderVenc(r, *vencMmS / 10.0, out.vencSource);
  }
  const auto scale = numberOf(findPrivate(ds, 0x0019, "GEMS_ACQU_01", 0xE2));
  if (scale && vencMmS && *vencMmS > 0 &&
      std::abs(*scale * std::numbers::pi - *vencMmS) > 0.01 * *vencMmS)
    out.note = "GE Velocity Encode Scale (0019,xxE2) " + std::to_string(*scale) +
               " x pi = " + std::to_string(*scale * std::numbers::pi) +
               " mm/s disagrees with the VENC " + std::to_string(*vencMmS) +
               " mm/s of (0019,xxCC); pixels read as mm/s";
  out.images.push_back(r);
  return out;
}

// Philips classic: which image this is, from ImageType and the private image-type flag.
enum class PhilipsRole { Velocity, Magnitude, Other };

PhilipsRole philipsRole(DcmDataset& ds, const std::vector<std::string>& imageType,
                        const double (&pcVelocity)[3]) {
  const std::string mr =
      stringValue(findPrivate(ds, 0x2005, "Philips MR Imaging DD 001", 0x11), 0).value_or("");
  const bool velocityMap =
      std::find(imageType.begin(), imageType.end(), "VELOCITY MAP") != imageType.end();
  if (velocityMap || mr == "P") return PhilipsRole::Velocity;
  const auto directions = numberOf(findPrivate(ds, 0x2001, "Philips Imaging DD 001", 0x16));
  if (mr == "M" && directions && *directions == 3) return PhilipsRole::Magnitude;
  const int nonzero = (pcVelocity[0] != 0) + (pcVelocity[1] != 0) + (pcVelocity[2] != 0);
  if (nonzero == 3) return PhilipsRole::Magnitude;
  if (nonzero == 1) return PhilipsRole::Velocity;
  return PhilipsRole::Other;
}

FileRecognition recognisePhilips(DcmDataset& ds, const ImageRecord& base,
                                 const std::vector<std::string>& imageType) {
  FileRecognition out;
  out.vendorStyle = "philips";
  double v[3] = {0, 0, 0};
  DcmElement* pcVelocity = findPrivate(ds, 0x2001, "Philips Imaging DD 001", 0x1A);
  for (unsigned long i = 0; i < 3; ++i) v[i] = numberOf(pcVelocity, i).value_or(0.0);
  ImageRecord r = base;
  readRescale(ds, r);
  const PhilipsRole role = philipsRole(ds, imageType, v);
  if (role == PhilipsRole::Magnitude) {
    r.role = ImageRole::Magnitude;
    r.encodingLabel = "M";
    out.images.push_back(r);
    return out;
  }
  if (role == PhilipsRole::Other) {
    out.ignoredReason =
        "Philips image that is neither a velocity map nor the phase-contrast magnitude";
    return out;
  }
  // The encoded direction along the patient axes: the Velocity Encoding Direction in the private
  // per-frame sequence (2005,xx0F), else the one non-zero element of PC Velocity (0 R/L, 1 A/P,
  // 2 F/H, signed), else the series description.
  static const char* kAxisCodes[3] = {"RL", "AP", "FH"};
  DcmElement* vector = nullptr;
  ds.findAndGetElement(DCM_VelocityEncodingDirection, vector, OFTrue);
  const int nonzero = (v[0] != 0) + (v[1] != 0) + (v[2] != 0);
  const int axis = v[0] != 0 ? 0 : (v[1] != 0 ? 1 : 2);
  if (vector) {
    Eigen::Vector3d d;
    bool complete = true;
    for (unsigned long i = 0; i < 3; ++i) {
      const auto x = numberOf(vector, i);
      complete = complete && x.has_value();
      d[static_cast<int>(i)] = x.value_or(0.0);
    }
    if (!complete || d.norm() < 1e-6) {
      out.ignoredReason = "Philips Velocity Encoding Direction (0018,9090) is not a direction";
      return out;
    }
    r.encodingDirectionLps = d.normalized();
    r.encodingLabel = "(0018,9090)";
  } else if (nonzero == 1) {
    r.encodingDirectionLps = Eigen::Vector3d::Unit(axis) * (v[axis] > 0 ? 1.0 : -1.0);
    r.encodingLabel = std::string(v[axis] > 0 ? "" : "-") + kAxisCodes[axis];
    out.note = "encoding direction from PC Velocity (2001,xx1A) (no (0018,9090))";
  } else {
    const std::string description = text(ds, DCM_SeriesDescription);
    static const std::regex suffix(R"((?:^|[_ \-])(RL|AP|FH)$)", std::regex::icase);
    std::smatch m;
    if (!std::regex_search(description, m, suffix)) {
      out.ignoredReason =
          "Philips velocity image without an encoding direction ((0018,9090), PC Velocity or a "
          "series description ending in RL, AP or FH)";
      return out;
    }
    const std::string code = m[1];
    const int a = lower(code) == "rl" ? 0 : (lower(code) == "ap" ? 1 : 2);
    r.encodingDirectionLps = Eigen::Vector3d::Unit(a);
    r.encodingLabel = kAxisCodes[a];
    out.note = "encoding direction from the series description '" + description + "'";
  }
  r.role = ImageRole::Velocity;
  // Philips velocity pixels are counts that only Rescale Slope/Intercept turn into cm/s.
  if (!number(ds, DCM_RescaleSlope)) {
    out.ignoredReason =
        "Philips velocity image without Rescale Slope (0028,1053): its stored "
        "values cannot be converted to cm/s";
    return out;
  }
  const double venc = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (venc > 0) {
    out.vencSource = "Philips PCVelocity (2001,xx1A)";
    setHeaderVenc(r, venc, out.vencSource);
  }
  r.mapping.unit = PixelMapping::Unit::CmPerS;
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

// Siemens XA (Numaris X) enhanced objects without a standard MR Velocity Encoding Sequence: the
// per-frame private sequence (0021,xxFE) "SIEMENS MR SDI 02" holds the flow code string
// (0021,xx29), as in classic images ("v150_through"), and FlowVENC (0021,xx34) in cm/s. The
// stored values are a fraction of VENC as in classic Siemens phase images.
bool siemensXaEncoding(DcmItem* frame, ImageRecord& r) {
  if (frame == nullptr) return false;
  auto* sequence =
      dynamic_cast<DcmSequenceOfItems*>(findPrivate(*frame, 0x0021, "SIEMENS MR SDI", 0xFE));
  if (sequence == nullptr || sequence->card() == 0) return false;
  DcmItem& item = *sequence->getItem(0);
  const auto code = stringValue(findPrivate(item, 0x0021, "SIEMENS MR SDI", 0x29), 0);
  if (!code) return false;
  const auto flow = parseSiemensFlowCode(*code);
  const auto direction =
      flow ? siemensEncodingDirection(flow->code, r.rowDirection, r.columnDirection) : std::nullopt;
  if (!direction) return false;
  r.encodingDirectionLps = *direction;
  r.encodingLabel = flow->code;
  const auto flowVenc = presentNumber(findPrivate(item, 0x0021, "SIEMENS MR SDI", 0x34), r.file,
                                      "Siemens FlowVENC (0021,xx34)");
  setHeaderVenc(r, flowVenc.value_or(flow->vencCmS),
                flowVenc ? "Siemens FlowVENC (0021,xx34)" : "Siemens (0021,xx29)");
  siemensPhaseMapping(r.mapping, r.bitsStored);
  return true;
}

}  // namespace

FileRecognition recogniseClassic(DcmDataset& ds, const ImageRecord& base) {
  if (DcmElement* vas = findPrivate(ds, 0x0043, "GEMS_PARM_01", 0x30)) {
    if (const auto v = numberOf(vas)) return recogniseGe(ds, base, static_cast<int>(*v));
  }
  const auto imageType = splitValues(text(ds, DCM_ImageType));
  const std::string manufacturer = lower(text(ds, DCM_Manufacturer));
  if (findPrivate(ds, 0x2001, "Philips Imaging DD 001", 0x1A) ||
      findPrivate(ds, 0x2005, "Philips MR Imaging DD 001", 0x11) ||
      (manufacturer.find("philips") != std::string::npos &&
       std::find(imageType.begin(), imageType.end(), "VELOCITY MAP") != imageType.end())) {
    return recognisePhilips(ds, base, imageType);
  }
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
      readRescale(*pvt, r);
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
    r.role = ImageRole::Velocity;
    if (!direction || direction->norm() < 1e-6) {
      // Siemens XA: the flow encoding only in the private per-frame sequence.
      if (!siemensXaEncoding(frame, r)) {
        out.ignoredReason =
            "phase frames without MR Velocity Encoding Sequence (0018,9197) direction, nor "
            "Siemens (0021,xxFE) flow encoding";
        out.images.clear();
        return out;
      }
      out.vendorStyle = "siemens-xa-enhanced";
      out.vencSource = "Siemens (0021,xxFE) FlowVENC";
      out.images.push_back(r);
      continue;
    }
    r.encodingDirectionLps = direction->normalized();
    r.encodingLabel = "MR Velocity Encoding";
    const auto vmin = presentNumber(*encoding, DCM_VelocityEncodingMinimumValue, r.file);
    const auto vmax = presentNumber(*encoding, DCM_VelocityEncodingMaximumValue, r.file);
    if (vmax) {
      if (vmin && std::abs(*vmin + *vmax) > 1e-3 * std::abs(*vmax)) {
        throw InputError(base.file.string() + " " + where + ": asymmetric velocity encoding (min " +
                         std::to_string(*vmin) + ", max " + std::to_string(*vmax) +
                         " cm/s) is not supported");
      }
      out.vencSource = "Velocity Encoding Maximum Value (0018,9217)";
      setHeaderVenc(r, *vmax, out.vencSource);
    }
    // Real World Value Mapping in cm/s wins; else a rescale typed as cm/s; else fraction of VENC.
    DcmItem* rwv = macro(frame, shared, DCM_RealWorldValueMappingSequence);
    DcmItem* units = rwv ? firstItem(*rwv, DCM_MeasurementUnitsCodeSequence) : nullptr;
    const std::string rescaleType = lower(
        macro(frame, shared, DCM_PixelValueTransformationSequence)
            ? text(*macro(frame, shared, DCM_PixelValueTransformationSequence), DCM_RescaleType)
            : "");
    if (units && lower(text(*units, DCM_CodeValue)) == "cm/s") {
      readLinearMapping(*rwv, DCM_RealWorldValueSlope, DCM_RealWorldValueIntercept, r, r.mapping);
      r.mapping.unit = PixelMapping::Unit::CmPerS;
    } else if (rescaleType == "cm/s") {
      r.mapping.unit = PixelMapping::Unit::CmPerS;
    } else {
      siemensPhaseMapping(r.mapping, r.bitsStored);
      out.note =
          "phase frames without a Real World Value Mapping or Rescale Type in cm/s: stored "
          "values read as a fraction of VENC, as Siemens writes them";
    }
    out.images.push_back(r);
  }
  return out;
}

}  // namespace flowlens::dicom::detail
