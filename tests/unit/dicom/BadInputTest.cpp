// Bad input: every problem gives a message that names the file, series, slice or frame.

#include <dcmtk/dcmdata/dctk.h>
#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

// Loads, edits and saves every file whose name starts with `prefix` (a test's own copy).
void editFiles(const fs::path& dir, const std::string& prefix,
               const std::function<void(DcmDataset&)>& edit) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(prefix, 0) != 0) continue;
    DcmFileFormat file;
    ASSERT_TRUE(file.loadFile(e.path().c_str()).good());
    // DCMTK reads large values lazily from the file: load them before overwriting it.
    ASSERT_TRUE(file.loadAllDataIntoMemory().good());
    edit(*file.getDataset());
    ASSERT_TRUE(file.saveFile(e.path().c_str(), EXS_LittleEndianExplicit).good());
  }
}

// The message of the InputError that importing `dir` throws ("" when it does not throw).
std::string importError(const fs::path& dir, const dicom::ImportOptions& options = {}) {
  try {
    dicom::importFlowStudy(dir, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class BadInput : public ::testing::Test {
 protected:
  void write(dicom::VendorStyle style = dicom::VendorStyle::Siemens) {
    test::SmallStudySpec spec;
    spec.style = style;
    test::writeSmallStudy(spec, dir.path());
  }
  test::TempDir dir{"bad"};
};

}  // namespace

TEST_F(BadInput, MissingFileNamesSeriesSliceAndFrame) {
  write();
  fs::remove(dir / "S12_F002_Z003.dcm");  // velocity P series, frame 2, slice 3
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "missing frame in series 12")) << message;
  EXPECT_TRUE(contains(message, "slice 3 (position")) << message;
  EXPECT_TRUE(contains(message, "frame 2 (trigger time about 500.00 ms)")) << message;
}

TEST_F(BadInput, TruncatedFilesAreSkippedWithAWarningThatNamesThem) {
  write();
  for (const char* name : {"S11_F001_Z002.dcm", "S13_F003_Z000.dcm"}) {
    const fs::path file = dir / name;
    // One file cut in half, one missing only its last bytes.
    const auto size = fs::file_size(file);
    fs::resize_file(file, std::string(name) == "S11_F001_Z002.dcm" ? size / 2 : size - 10);
  }
  const auto scan = dicom::scanDirectory(dir.path());
  std::string warnings;
  for (const auto& w : scan.warnings) warnings += w + "\n";
  EXPECT_TRUE(contains(warnings, "S11_F001_Z002.dcm")) << warnings;
  EXPECT_TRUE(contains(warnings, "S13_F003_Z000.dcm")) << warnings;
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "missing frame in series 11")) << message;
  EXPECT_TRUE(contains(message, "missing frame in series 13")) << message;
  // The import's own error says which files were skipped: they are the missing frames.
  const std::string skipped = message.substr(message.find("files the scan skipped:"));
  EXPECT_TRUE(contains(skipped, "S11_F001_Z002.dcm")) << message;
  EXPECT_TRUE(contains(skipped, "S13_F003_Z000.dcm")) << message;
}

TEST_F(BadInput, NonPhaseContrastSeriesAreIgnoredWithTheirReason) {
  write();
  // Three foreign series built from copies of magnitude images.
  const auto addSeries = [&](const std::string& name,
                             const std::function<void(DcmDataset&)>& edit) {
    fs::copy_file(dir / "S10_F000_Z000.dcm", dir / (name + ".dcm"));
    editFiles(dir.path(), name, [&](DcmDataset& ds) {
      char uid[100];
      ds.putAndInsertString(DCM_SeriesInstanceUID, dcmGenerateUniqueIdentifier(uid));
      ds.putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid));
      ds.putAndInsertString(DCM_SeriesDescription, name.c_str());
      edit(ds);
    });
  };
  addSeries("localizer",
            [](DcmDataset& ds) { ds.putAndInsertString(DCM_PixelSpacing, "1.1\\1.1"); });
  addSeries("derived", [](DcmDataset& ds) {
    ds.putAndInsertString(DCM_ImageType, "DERIVED\\SECONDARY\\OTHER");
  });
  addSeries("ctscan", [](DcmDataset& ds) { ds.putAndInsertString(DCM_Modality, "CT"); });
  std::ofstream(dir / "README.txt") << "not an image";

  auto scan = dicom::scanDirectory(dir.path());
  const auto plan = dicom::planImport(scan, {});
  std::string notes;
  for (const auto& n : plan.notes) notes += n + "\n";
  EXPECT_TRUE(contains(notes, "'localizer'") && contains(notes, "geometry differs")) << notes;
  EXPECT_TRUE(contains(notes, "'derived'") && contains(notes, "neither magnitude")) << notes;
  EXPECT_TRUE(contains(notes, "'ctscan'") && contains(notes, "modality CT")) << notes;
  ASSERT_FALSE(scan.warnings.empty());
  EXPECT_TRUE(contains(scan.warnings[0], "README.txt")) << scan.warnings[0];
  EXPECT_EQ(importError(dir.path()), "");
}

TEST_F(BadInput, MismatchedGeometryNamesBothSeries) {
  write();
  editFiles(dir.path(), "S13_",
            [](DcmDataset& ds) { ds.putAndInsertString(DCM_PixelSpacing, "3.7\\4.2"); });
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "inconsistent geometry between series 11")) << message;
  EXPECT_TRUE(contains(message, "and series 13")) << message;
  EXPECT_TRUE(contains(message, "PixelSpacing")) << message;
}

TEST_F(BadInput, MissingVencSuggestsTheOverride) {
  write(dicom::VendorStyle::GE);
  editFiles(dir.path(), "S12_", [](DcmDataset& ds) {
    // An anonymiser that strips GE's private acquisition group.
    for (Uint16 e = 0x1000; e <= 0x10FF; ++e) delete ds.remove(DcmTagKey(0x0019, e));
  });
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "VENC unknown for series 12")) << message;
  EXPECT_TRUE(contains(message, "--venc")) << message;
  dicom::ImportOptions options;
  options.vencOverrideCmS = {150.0};
  EXPECT_EQ(importError(dir.path(), options), "");
}

TEST_F(BadInput, DuplicatedImageIsReportedWithBothFiles) {
  write();
  fs::copy_file(dir / "S11_F001_Z004.dcm", dir / "copy_of_one.dcm");
  editFiles(dir.path(), "copy_of_one", [](DcmDataset& ds) {
    char uid[100];
    ds.putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid));
  });
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "duplicated frame in series 11")) << message;
  EXPECT_TRUE(contains(message, "copy_of_one.dcm")) << message;
  EXPECT_TRUE(contains(message, "S11_F001_Z004.dcm")) << message;
}

TEST_F(BadInput, SliceMissingFromEverySeriesIsAGap) {
  write();
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().filename().string().find("_Z005") != std::string::npos) fs::remove(e.path());
  }
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "missing slice: 1 slice(s) absent in every series")) << message;
}

TEST_F(BadInput, NothingToImport) {
  std::ofstream(dir / "notes.txt") << "hello";
  EXPECT_TRUE(contains(importError(dir.path()), "no phase-contrast velocity images"));
  EXPECT_THROW(dicom::scanDirectory(dir / "does-not-exist"), InputError);
}

TEST_F(BadInput, AsymmetricEnhancedVelocityEncodingIsRejectedWithFileAndFrame) {
  write(dicom::VendorStyle::Enhanced);
  editFiles(dir.path(), "EMR_velocity2", [](DcmDataset& ds) {
    DcmItem* frame = nullptr;
    ds.findAndGetSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame, 3);
    DcmItem* encoding = nullptr;
    frame->findAndGetSequenceItem(DCM_MRVelocityEncodingSequence, encoding, 0);
    encoding->putAndInsertFloat64(DCM_VelocityEncodingMinimumValue, -100.0);
  });
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "EMR_velocity2.dcm frame 4")) << message;
  EXPECT_TRUE(contains(message, "asymmetric")) << message;
}

TEST_F(BadInput, SeveralStudiesNeedAChoice) {
  test::SmallStudySpec spec;
  test::writeSmallStudy(spec, dir / "first");
  spec.style = dicom::VendorStyle::GE;
  test::writeSmallStudy(spec, dir / "second");
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "several PC-MRI studies")) << message;
  EXPECT_TRUE(contains(message, "--study")) << message;
  // Choosing one by its Study Instance UID imports it.
  const auto scan = dicom::scanDirectory(dir / "second");
  dicom::ImportOptions options;
  options.studyInstanceUid = scan.series[0].studyInstanceUid;
  const FlowSeries s = dicom::importFlowStudy(dir.path(), options);
  EXPECT_EQ(s.provenance.vendorStyle, "ge");
}

TEST_F(BadInput, SecondMagnitudeSeriesIsResolvedByItsAcquisitionOrByTheUser) {
  write();
  // A complete second magnitude series (another reconstruction): same geometry and image count.
  char seriesUid[100];
  dcmGenerateUniqueIdentifier(seriesUid);
  for (const auto& e : std::vector<fs::directory_entry>(fs::directory_iterator(dir.path()), {}))
    if (e.path().filename().string().rfind("S10_", 0) == 0)
      fs::copy_file(e.path(), dir / ("M20_" + e.path().filename().string()));
  auto copyTo = [&](const char* acquisition) {
    editFiles(dir.path(), "M20_", [&](DcmDataset& ds) {
      char uid[100];
      ds.putAndInsertString(DCM_SeriesInstanceUID, seriesUid);
      ds.putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid));
      ds.putAndInsertString(DCM_SeriesNumber, "20");
      ds.putAndInsertString(DCM_AcquisitionNumber, acquisition);
    });
  };
  copyTo("2");  // another acquisition: the importer takes series 10, and says so
  auto scan = dicom::scanDirectory(dir.path());
  auto plan = dicom::planImport(scan, {});
  std::string notes;
  for (const auto& n : plan.notes) notes += n + "\n";
  EXPECT_EQ(scan.series[plan.magnitudeSeries].seriesNumber, 10);
  EXPECT_TRUE(contains(notes, "magnitude from series 10") &&
              contains(notes, "same AcquisitionNumber and SeriesTime") &&
              contains(notes, "also fitting, not used: series 20"))
      << notes;

  copyTo("1");  // the same acquisition, time and size: nothing tells them apart
  const std::string message = importError(dir.path());
  EXPECT_TRUE(contains(message, "choose one with --magnitude-series N") &&
              contains(message, "series 10") && contains(message, "series 20"))
      << message;
  dicom::ImportOptions options;
  options.magnitudeSeriesNumber = 20;
  scan = dicom::scanDirectory(dir.path());
  plan = dicom::planImport(scan, options);
  EXPECT_EQ(scan.series[plan.magnitudeSeries].seriesNumber, 20);
  options.magnitudeSeriesNumber = 12;  // a velocity series
  EXPECT_TRUE(contains(importError(dir.path(), options), "--magnitude-series 12 is not"));
}

// A file whose Series Instance UID alone is damaged still takes its place (same series number,
// direction and position): its series counts as used, and so do its file and UID in the
// provenance, rather than being listed as ignored without a reason.
TEST_F(BadInput, AFileWithADamagedSeriesUidIsCountedAsUsed) {
  write();
  const fs::path file = dir / "S11_F002_Z001.dcm";
  DcmFileFormat format;
  ASSERT_TRUE(format.loadFile(file.c_str()).good());
  ASSERT_TRUE(format.loadAllDataIntoMemory().good());
  format.getDataset()->putAndInsertString(DCM_SeriesInstanceUID, "1.2.3.4.5.6.7.8.9");
  ASSERT_TRUE(format.saveFile(file.c_str(), EXS_LittleEndianExplicit).good());
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++files;
  auto scan = dicom::scanDirectory(dir.path());
  const auto plan = dicom::planImport(scan, {});
  const auto used = dicom::seriesUsedBy(scan, plan);
  EXPECT_EQ(used.size(), 5u);  // magnitude, three velocity series, and the damaged file's
  const FlowSeries s = dicom::decodeImport(scan, plan, {});
  EXPECT_EQ(s.provenance.fileCount, files);
  EXPECT_NE(std::find(s.provenance.seriesInstanceUids.begin(),
                      s.provenance.seriesInstanceUids.end(), "1.2.3.4.5.6.7.8.9"),
            s.provenance.seriesInstanceUids.end());
}
