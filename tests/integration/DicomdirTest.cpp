// A DICOMDIR given as the input is followed (made by DCMTK's dcmmkdir, checked with pydicom), and
// never outside its folder.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "flowlens/dicom/FlowImporter.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

// A small two-frame study in DIR/written (returned), and the empty media folder DIR/media/IMAGES
// (media file IDs: upper case, at most 8 characters per component).
fs::path writeTwoFrameStudy(const test::TempDir& dir) {
  test::SmallStudySpec spec;
  spec.frames = 2;
  test::writeSmallStudy(spec, dir / "written");
  fs::create_directories(dir / "media" / "IMAGES");
  return dir / "written";
}

// DCMTK's dcmmkdir writes DIR/media/DICOMDIR for the files in DIR/media/IMAGES.
void makeDicomdir(const test::TempDir& dir) {
  std::string log;
  ASSERT_EQ(
      test::runCommand("cd " + (dir / "media").string() + " && dcmmkdir --recurse IMAGES", &log), 0)
      << log;
}

}  // namespace

TEST(Dicomdir, ImportingTheDicomdirFileReadsTheFilesItLists) {
  if (!test::toolAvailable("dcmmkdir")) GTEST_SKIP() << "dcmmkdir (dcmtk) is not installed";
  test::TempDir dir("dicomdir");
  int n = 0;
  for (const auto& e : fs::directory_iterator(writeTwoFrameStudy(dir))) {
    char name[16];
    std::snprintf(name, sizeof name, "IM%06d", n++);
    fs::copy_file(e.path(), dir / "media" / "IMAGES" / name);
  }
  ASSERT_NO_FATAL_FAILURE(makeDicomdir(dir));
  ASSERT_TRUE(fs::exists(dir / "media" / "DICOMDIR"));
  const FlowSeries s = dicom::importFlowStudy(dir / "media" / "DICOMDIR", {});
  EXPECT_EQ(s.frameCount(), 2u);
  EXPECT_EQ(s.provenance.fileCount, static_cast<std::size_t>(n));
}

TEST(Dicomdir, ReferencesOutsideItsFolderAreNotRead) {
  if (!test::toolAvailable("dcmmkdir")) GTEST_SKIP() << "dcmmkdir (dcmtk) is not installed";
  test::TempDir dir("dicomdir-outside");
  const fs::path first = *fs::directory_iterator(writeTwoFrameStudy(dir));
  fs::copy_file(first, dir / "media" / "IMAGES" / "IM000001");
  fs::copy_file(first, dir / "SECRET");  // beside the media folder, not in it
  ASSERT_NO_FATAL_FAILURE(makeDicomdir(dir));
  std::string log;
  // A crafted DICOMDIR (pydicom): its one image record points up and out of the media folder.
  ASSERT_EQ(
      test::runCommand("/usr/bin/python3 -W ignore -c \"import pydicom; d = pydicom.dcmread('" +
                           (dir / "media" / "DICOMDIR").string() +
                           "'); [setattr(r, 'ReferencedFileID', ['..', 'SECRET']) for r in "
                           "d.DirectoryRecordSequence if 'ReferencedFileID' in r]; "
                           "d.save_as('" +
                           (dir / "media" / "DICOMDIR").string() + "')\"",
                       &log),
      0)
      << log;
  const auto scan = dicom::scanDirectory(dir / "media" / "DICOMDIR");
  std::string warnings;
  for (const auto& w : scan.warnings) warnings += w + "\n";
  EXPECT_NE(warnings.find("outside its folder: skipped"), std::string::npos)
      << warnings << scan.filesSeen << " files, " << scan.images.size() << " images";
  EXPECT_EQ(scan.filesSeen, 1u);  // the DICOMDIR itself, not SECRET
  EXPECT_TRUE(scan.images.empty());
}
