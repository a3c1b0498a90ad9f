// Cancellation stops an import and leaves no output.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/io/StudyExport.h"

using namespace flowlens;
namespace fs = std::filesystem;

TEST(Cancellation, ImportStopsAtTheNextCheckAndExportLeavesNothing) {
  test::TempDir dir("cancel");
  test::SmallStudySpec spec;
  test::writeSmallStudy(spec, dir / "dicom");
  int reports = 0;
  Progress progress([&](std::string_view stage, double) {
    ++reports;
    if (stage == "decoding pixels") progress.requestCancel();
  });
  EXPECT_THROW(dicom::importFlowStudy(dir / "dicom", {}, progress), CancelledError);
  EXPECT_GT(reports, 0);

  const FlowSeries series = dicom::importFlowStudy(dir / "dicom", {});
  Progress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(io::exportStudy(series, dir / "out", cancelled), CancelledError);
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  }
}
