// The encoding-direction check on the data: studies whose stored components were negated or
// swapped by pydicom, as a scanner with another convention would write them, are caught, the
// warning names the options that undo it, and those options give the original velocities back.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "flowlens/io/StudyExport.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

// A Siemens-style aortic arch (divergence-free analytic flow) at SNR 15, sagittal slab.
void writeArch(const fs::path& out) {
  std::string log;
  ASSERT_EQ(test::runCli("phantom --quiet --out " + out.string() +
                             " --shape aorta --style siemens --size 64x56x20 --spacing 2.2x2.2x2.5 "
                             "--frames 8 --snr 15 --venc 150 --peak-velocity 110",
                         &log),
            0)
      << log;
}

void alter(const fs::path& dicom, const std::string& how) {
  std::string log;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/alter_encoding.py " + dicom.string() + " " + how,
                             &log),
            0)
      << log;
}

}  // namespace

TEST(EncodingCheck, TheTrueMappingIsConfirmedAndAlteredOnesAreUndone) {
  test::TempDir dir("encoding-check");
  writeArch(dir / "case");
  std::string log;
  ASSERT_EQ(test::runCli("import --quiet " + (dir / "case/dicom").string() + " --out " +
                             (dir / "original").string(),
                         &log),
            0)
      << log;
  EXPECT_NE(log.find("the imported mapping is consistent"), std::string::npos) << log;
  const FlowSeries original = io::importExportedStudy(dir / "original");

  struct Alteration {
    std::string name, how, fix;
  };
  for (const Alteration& a : {Alteration{"negated", "negate ap", "--flip P"},
                              Alteration{"swapped", "swap ap fh", "--permute L,S,P"}}) {
    const fs::path copy = dir / a.name;
    fs::copy(dir / "case/dicom", copy);
    alter(copy, a.how);
    ASSERT_EQ(test::runCli("import --quiet " + copy.string() + " --out " +
                               (dir / (a.name + "-out")).string(),
                           &log),
              0)
        << log;
    EXPECT_NE(log.find("ANOTHER MAPPING IS CLEARLY BETTER"), std::string::npos) << log;
    EXPECT_NE(log.find("the data fit better after " + a.fix + " applied"), std::string::npos)
        << a.name << "\n"
        << log;
    // QA use: an error, and no result.
    EXPECT_EQ(test::runCli("import --quiet --strict-encoding " + copy.string() + " --out " +
                               (dir / (a.name + "-strict")).string(),
                           &log),
              1)
        << log;
    EXPECT_FALSE(fs::exists(dir / (a.name + "-strict")));
    // The named fix gives the original velocities back (within one quantisation step).
    ASSERT_EQ(test::runCli("import --quiet " + copy.string() + " " + a.fix + " --out " +
                               (dir / (a.name + "-fixed")).string(),
                           &log),
              0)
        << log;
    EXPECT_NE(log.find("the imported mapping is consistent"), std::string::npos) << log;
    EXPECT_LE(test::largestVelocityDifference(io::importExportedStudy(dir / (a.name + "-fixed")),
                                              original),
              2 * 150.0 / 2048)
        << a.name;
  }
}

TEST(EncodingCheck, ProcessReportsItInMetricsAndStrictModeRefuses) {
  test::TempDir dir("encoding-process");
  writeArch(dir / "case");
  std::string log;
  const std::string base = "process --quiet --no-cache --last-stage correction --eddy-order -1 " +
                           (dir / "case/dicom").string() + " --flip S --out ";
  ASSERT_EQ(test::runCli(base + (dir / "out").string(), &log), 0) << log;
  EXPECT_NE(log.find("warning: encoding-direction check"), std::string::npos) << log;
  const std::string metrics = test::readFile(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"verdict\": \"another mapping is better\""), std::string::npos);
  EXPECT_NE(metrics.find("\"best_other_options\": \"--flip S\""), std::string::npos) << metrics;
  EXPECT_EQ(test::runCli(base + (dir / "strict").string() + " --strict-encoding", &log), 1) << log;
  EXPECT_FALSE(fs::exists(dir / "strict"));
}

// Two velocity series on one encoding direction (issue 34, item 3): a study of the independent
// writer whose A/P series is relabelled F/H by pydicom. The refusal names both series on that
// direction with their codes, and what to do.
TEST(EncodingCheck, TwoSeriesOnOneDirectionAreBothNamedWithTheirCodes) {
  test::TempDir dir("encoding-collision");
  std::string log;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/vendor_studies/make_vendor_study.py --style siemens-inplane "
                                 "--size 12x10x4 --frames 2 --out " +
                                 (dir / "study").string(),
                             &log),
            0)
      << log;
  alter(dir / "study" / "dicom", "relabel ap fh");
  EXPECT_EQ(test::runCli("info " + (dir / "study" / "dicom").string(), &log), 1) << log;
  EXPECT_NE(log.find("found 2"), std::string::npos) << log;
  EXPECT_NE(log.find("in 2 series: "), std::string::npos) << log;
  std::size_t named = 0;
  for (auto at = log.find("(code "); at != std::string::npos; at = log.find("(code ", at + 1))
    ++named;
  EXPECT_EQ(named, 3u) << log;  // the colliding two and the third direction's series
  EXPECT_NE(log.find("--permute"), std::string::npos) << log;
}
