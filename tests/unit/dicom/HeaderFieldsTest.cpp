// Every header field the importer reads, and what happens when it is missing, contradictory or
// stripped by an anonymiser: an error or a note that names it, or the same velocities (when the
// field is not needed). Never a velocity off by a factor or an axis without a word.

#include <dcmtk/dcmdata/dctk.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

enum class Outcome { Same, Note, Error };

struct FieldCase {
  std::string name;
  dicom::VendorStyle style;
  std::string filePrefix;  // which files to edit: "S1" all, "S11" the first velocity series, ...
  std::function<void(DcmDataset&)> edit;
  Outcome outcome;
  std::string message;  // part of the error or note; "" for Same
  std::vector<double> vencOverride = {};
};

std::ostream& operator<<(std::ostream& out, const FieldCase& c) { return out << c.name; }

// Removes private element (group, xxLL) in whatever block it sits.
std::function<void(DcmDataset&)> removePrivate(Uint16 group, Uint8 elementLow) {
  return [=](DcmDataset& ds) {
    for (Uint16 block = 0x10; block <= 0xFF; ++block)
      delete ds.remove(DcmTagKey(group, static_cast<Uint16>(block << 8 | elementLow)));
  };
}

std::function<void(DcmDataset&)> removeTag(const DcmTagKey& key) {
  return [=](DcmDataset& ds) { delete ds.remove(key); };
}

std::function<void(DcmDataset&)> setString(const DcmTagKey& key, const char* value) {
  return [=](DcmDataset& ds) { ds.putAndInsertString(key, value); };
}

// What an anonymiser that removes every private group leaves.
void stripPrivateTags(DcmDataset& ds) {
  for (unsigned long i = ds.card(); i-- > 0;)
    if (ds.getElement(i)->getTag().isPrivate()) delete ds.remove(i);
}

// Sets an element wherever it is nested (per frame, shared, or at the top), as FD.
std::function<void(DcmDataset&)> setNestedFloat64(const DcmTagKey& key, Float64 value) {
  return [=](DcmDataset& ds) {
    DcmStack stack;
    while (ds.search(key, stack, ESM_afterStackTop, OFTrue).good())
      static_cast<DcmElement*>(stack.top())->putFloat64(value);
  };
}

// Sets private element (group, xxLL) in whatever block it sits, as SS.
std::function<void(DcmDataset&)> setPrivateSint16(Uint16 group, Uint8 elementLow, Sint16 value) {
  return [=](DcmDataset& ds) {
    for (Uint16 block = 0x10; block <= 0xFF; ++block) {
      const DcmTagKey key(group, static_cast<Uint16>(block << 8 | elementLow));
      if (ds.tagExists(key)) ds.putAndInsertSint16(DcmTag(key, EVR_SS), value);
    }
  };
}

std::function<void(DcmDataset&)> all(std::vector<std::function<void(DcmDataset&)>> edits) {
  return [=](DcmDataset& ds) {
    for (const auto& e : edits) e(ds);
  };
}

class HeaderFields : public ::testing::TestWithParam<FieldCase> {};

FlowSeries importOrThrow(const fs::path& dir, const std::vector<double>& venc) {
  dicom::ImportOptions options;
  options.vencOverrideCmS = venc;
  return dicom::importFlowStudy(dir, options);
}

}  // namespace

TEST_P(HeaderFields, MissingOrContradictoryFieldsAreNamedOrHarmless) {
  const FieldCase& c = GetParam();
  test::TempDir dir("fields-" + c.name);
  test::SmallStudySpec spec;
  spec.style = c.style;
  spec.tiltDeg = {8, -6, 10};
  test::writeSmallStudy(spec, dir / "original");
  const FlowSeries reference = importOrThrow(dir / "original", {});
  fs::copy(dir / "original", dir / "edited");
  int edited = 0;
  for (const auto& e : fs::directory_iterator(dir / "edited")) {
    if (e.path().filename().string().rfind(c.filePrefix, 0) != 0) continue;
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(e.path().c_str()).good());
    ASSERT_TRUE(file.loadAllDataIntoMemory().good());
    c.edit(*file.getDataset());
    ASSERT_TRUE(file.saveFile(e.path().c_str(), EXS_LittleEndianExplicit).good());
    ++edited;
  }
  ASSERT_GT(edited, 0) << "no file starts with " << c.filePrefix;

  std::string error;
  FlowSeries s;
  try {
    s = importOrThrow(dir / "edited", c.vencOverride);
  } catch (const InputError& e) {
    error = e.what();
  }
  if (c.outcome == Outcome::Error) {
    EXPECT_NE(error.find(c.message), std::string::npos) << "error: " << error;
    return;
  }
  ASSERT_EQ(error, "");
  std::string notes;
  for (const auto& n : s.provenance.notes) notes += n + "\n";
  if (c.outcome == Outcome::Note) {
    EXPECT_NE(notes.find(c.message), std::string::npos) << notes;
  }
  // Whatever was said, the velocities must be the right ones.
  for (std::size_t f = 0; f < reference.frameCount(); ++f)
    for (int comp = 0; comp < 3; ++comp)
      for (std::size_t v = 0; v < reference.velocityCmS[f][comp].size(); ++v)
        ASSERT_NEAR(s.velocityCmS[f][comp][v], reference.velocityCmS[f][comp][v], 1e-4)
            << "frame " << f << " component " << comp;
}

using dicom::VendorStyle;
INSTANTIATE_TEST_SUITE_P(
    Table, HeaderFields,
    ::testing::Values(
        // Siemens: the code in SequenceName carries direction and VENC.
        FieldCase{"siemens_sequence_name_missing", VendorStyle::Siemens, "S11",
                  removeTag(DCM_SequenceName), Outcome::Error, "has no _v<VENC><in|rl|ap|fh> code"},
        FieldCase{"siemens_sequence_name_unknown_code", VendorStyle::Siemens, "S12",
                  setString(DCM_SequenceName, "*fl3d1_v150xy"), Outcome::Error,
                  "without a known encoding direction"},
        FieldCase{"siemens_private_only_code", VendorStyle::Siemens, "S11",
                  setString(DCM_SequenceName, "*fl3d1"), Outcome::Error,
                  "without a known encoding direction"},
        FieldCase{"siemens_rescale_missing", VendorStyle::Siemens, "S1",
                  all({removeTag(DCM_RescaleSlope), removeTag(DCM_RescaleIntercept)}),
                  Outcome::Same, ""},
        FieldCase{"siemens_anonymised", VendorStyle::Siemens, "S1", stripPrivateTags, Outcome::Same,
                  ""},
        FieldCase{"siemens_trigger_time_missing", VendorStyle::Siemens, "S12_F001",
                  removeTag(DCM_TriggerTime), Outcome::Error, "frame"},
        FieldCase{"siemens_position_missing", VendorStyle::Siemens, "S13",
                  removeTag(DCM_ImagePositionPatient), Outcome::Error,
                  "ImagePositionPatient (0020,0032) missing"},
        // A value that is present but unusable is named with what it holds, never taken for a
        // missing one (a NaN slope read as 1 gave wrong velocities without a word).
        FieldCase{"siemens_position_nan", VendorStyle::Siemens, "S13",
                  setString(DCM_ImagePositionPatient, "NaN\\1\\2"), Outcome::Error,
                  "ImagePositionPatient (0020,0032) is 'NaN\\1\\2', not 3 numbers"},
        FieldCase{"siemens_pixel_spacing_huge", VendorStyle::Siemens, "S1",
                  setString(DCM_PixelSpacing, "1e308\\1e308"), Outcome::Error,
                  "PixelSpacing (0028,0030) 1e+308\\1e+308 mm is not a plausible spacing"},
        FieldCase{"siemens_rescale_slope_nan", VendorStyle::Siemens, "S11",
                  setString(DCM_RescaleSlope, "NaN"), Outcome::Error,
                  "RescaleSlope (0028,1053) is 'NaN', not a number"},
        FieldCase{"siemens_rescale_slope_huge", VendorStyle::Siemens, "S12",
                  setString(DCM_RescaleSlope, "1e308"), Outcome::Error,
                  "RescaleSlope (0028,1053) of 1e+308 cannot map stored values"},
        FieldCase{"siemens_rescale_slope_zero", VendorStyle::Siemens, "S12",
                  setString(DCM_RescaleSlope, "0"), Outcome::Error,
                  "RescaleSlope (0028,1053) of 0 cannot map stored values"},
        // GE: pixels are mm/s; the scale and VENC only check and bound it.
        FieldCase{"ge_scale_missing", VendorStyle::GE, "S1", removePrivate(0x0019, 0xE2),
                  Outcome::Same, ""},
        FieldCase{"ge_scale_contradicts_venc", VendorStyle::GE, "S1",
                  [](DcmDataset& ds) {
                    for (Uint16 block = 0x10; block <= 0xFF; ++block)
                      if (ds.tagExists(DcmTagKey(0x0019, static_cast<Uint16>(block << 8 | 0xE2))))
                        ds.putAndInsertString(
                            DcmTag(0x0019, static_cast<Uint16>(block << 8 | 0xE2), EVR_DS), "1");
                  },
                  Outcome::Note, "disagrees with the VENC"},
        FieldCase{"ge_venc_missing", VendorStyle::GE, "S1", removePrivate(0x0019, 0xCC),
                  Outcome::Error, "VENC unknown"},
        FieldCase{"ge_venc_missing_given",
                  VendorStyle::GE,
                  "S1",
                  removePrivate(0x0019, 0xCC),
                  Outcome::Same,
                  "",
                  {150.0}},
        FieldCase{"ge_venc_zero", VendorStyle::GE, "S1", setPrivateSint16(0x0019, 0xCC, 0),
                  Outcome::Error,
                  "the header's VENC, 0 cm/s from GE VelocityEncoding (0019,xxCC), mm/s, is "
                  "outside 0.1-10000 cm/s"},
        FieldCase{"ge_venc_negative_given",
                  VendorStyle::GE,
                  "S1",
                  setPrivateSint16(0x0019, 0xCC, -1500),
                  Outcome::Note,
                  "the header's VENC, -150 cm/s from GE",
                  {150.0}},
        FieldCase{"ge_anonymised", VendorStyle::GE, "S1", stripPrivateTags, Outcome::Error,
                  "no phase-contrast markers"},
        // Philips: the direction vector, then PC Velocity; the rescale gives cm/s.
        FieldCase{"philips_direction_vector_missing", VendorStyle::Philips, "S1",
                  removePrivate(0x2005, 0x0F), Outcome::Note,
                  "encoding direction from PC Velocity"},
        FieldCase{"philips_pc_velocity_missing", VendorStyle::Philips, "S1",
                  removePrivate(0x2001, 0x1A), Outcome::Error, "VENC unknown"},
        FieldCase{"philips_pc_velocity_missing_given",
                  VendorStyle::Philips,
                  "S1",
                  removePrivate(0x2001, 0x1A),
                  Outcome::Same,
                  "",
                  {150.0}},
        FieldCase{"philips_rescale_missing", VendorStyle::Philips, "S12",
                  removeTag(DCM_RescaleSlope), Outcome::Error, "without Rescale Slope (0028,1053)"},
        FieldCase{"philips_anonymised", VendorStyle::Philips, "S1", stripPrivateTags,
                  Outcome::Error, "without an encoding direction"},
        // Enhanced MR: the standard per-frame macros.
        FieldCase{"enhanced_venc_missing", VendorStyle::Enhanced, "EMR",
                  [](DcmDataset& ds) {
                    // Everywhere it is nested (per frame or shared).
                    DcmStack stack;
                    while (ds.search(DCM_VelocityEncodingMaximumValue, stack, ESM_afterStackTop,
                                     OFTrue)
                               .good())
                      delete static_cast<DcmItem*>(stack.elem(1))
                          ->remove(static_cast<DcmObject*>(stack.top()));
                  },
                  Outcome::Error, "VENC unknown"},
        FieldCase{
            "enhanced_venc_huge", VendorStyle::Enhanced, "EMR",
            all({setNestedFloat64(DCM_VelocityEncodingMaximumValue, 1e308),
                 setNestedFloat64(DCM_VelocityEncodingMinimumValue, -1e308)}),
            Outcome::Error,
            "the header's VENC, 1e+308 cm/s from Velocity Encoding Maximum Value (0018,9217)"},
        FieldCase{"enhanced_real_world_slope_nan", VendorStyle::Enhanced, "EMR",
                  setNestedFloat64(DCM_RealWorldValueSlope, std::nan("")), Outcome::Error,
                  "RealWorldValueSlope (0040,9225) is 'nan', not a number"},
        FieldCase{"enhanced_anonymised", VendorStyle::Enhanced, "EMR", stripPrivateTags,
                  Outcome::Same, ""}),
    [](const auto& testInfo) { return testInfo.param.name; });
