// The cohort manifest: what a hand-written CSV may hold, and the errors that name the line and
// column of what it must not.

#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/cohort/CohortManifest.h"
#include "flowlens/core/Error.h"

using namespace flowlens;
using namespace flowlens::cohort;
namespace fs = std::filesystem;

namespace {

fs::path writeManifest(const test::TempDir& dir, const std::string& text) {
  const fs::path file = dir / "manifest.csv";
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string errorOf(const test::TempDir& dir, const std::string& text) {
  try {
    readCohortManifest(writeManifest(dir, text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CohortManifest, ReadsCasesOverridesAndQuotedCells) {
  test::TempDir dir("manifest");
  const auto m = readCohortManifest(
      writeManifest(dir,
                    "\xEF\xBB\xBFgroup,case_id,path,vortices.seed_fraction,filter.method\r\n"
                    "control,c1,\"studies/one, first\",0.4,\r\n"
                    "\n"
                    "patient,p1,/data/p1,,\"pod\"\r\n"));
  ASSERT_EQ(m.cases.size(), 2u);
  EXPECT_EQ(m.cases[0].id, "c1");
  EXPECT_EQ(m.cases[0].group, "control");
  EXPECT_EQ(m.cases[0].input, dir.path() / "studies/one, first");  // from the manifest's folder
  EXPECT_EQ(m.cases[0].overrides, nlohmann::json({{"vortices.seed_fraction", 0.4}}));
  EXPECT_EQ(m.cases[1].input, fs::path("/data/p1"));
  EXPECT_EQ(m.cases[1].overrides, nlohmann::json({{"filter.method", "pod"}}));
  EXPECT_EQ(m.cases[1].line, 4);
  // Overrides go on top of the cohort's parameters, at the key's place in parameters.json.
  const auto j = caseParameters({{"filter", {{"method", "none"}}}}, m.cases[0]);
  EXPECT_EQ(j["vortices"]["seed_fraction"], 0.4);
  EXPECT_EQ(j["filter"]["method"], "none");
}

TEST(CohortManifest, NamesTheLineAndColumnOfWhatIsWrong) {
  test::TempDir dir("manifest");
  EXPECT_NE(errorOf(dir, "case_id,path\nc1,x\n").find("line 1: no column \"group\""),
            std::string::npos);
  EXPECT_NE(
      errorOf(dir, "case_id,path,group,speed\nc1,x,a,1\n")
          .find("line 1, column 4 \"speed\": neither case_id, path, group, pair nor a parameter"),
      std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\nc1,x,a\nc2,y\n").find("line 3: 2 cells for 3"),
            std::string::npos);
  EXPECT_NE(
      errorOf(dir, "case_id,path,group\nc1,x,a\nc1,y,b\n").find("line 3: case_id c1 appears twice"),
      std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\n../c1,x,a\n").find("must be a plain name"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\nc1,,a\n").find("case c1 has no path"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\nc1,x,\n").find("case c1 has no group"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\nc1,\"x,a\n").find("line 2: a quote is never closed"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group\n").find("lists no case"), std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group,group\nc1,x,a,b\n")
                .find("column 3 \"group\": the column appears twice"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "case_id,path,group,pair\nc1,x,a,s1\nc2,y,a,s1\n")
                .find("line 3: pair s1 has two cases in group a"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, "").find("is empty"), std::string::npos);
  EXPECT_THROW(readCohortManifest(dir / "missing.csv"), InputError);
}
