// The planes' table and curves, read back as text: one row per plane, one per frame, the numbers
// where their column's name says.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "flowlens/review/PlaneTable.h"

using namespace flowlens;

TEST(PlaneTable, EachPlaneIsARowAndEachFrameACurvePoint) {
  test::TempDir dir("plane-table");
  std::vector<pipeline::MeasurementPlaneParameters> planes = {
      {"ascending", {1, 2, 3}, {0, 0, 1}, 15.0, {}},
      {"descending", {4, 5, 6}, {0, 0, -1}, 12.0, {{0, 0}, {1, 0}, {0, 1}}}};
  std::vector<analysis::FlowThroughPlane> flows(2);
  flows[0].strokeVolumeMl = 71.5;
  flows[0].regurgitantFraction = 0.125;
  flows[0].flowRateMlS = {10, 350};
  flows[0].peakThroughPlaneVelocityCmSPerFrame = {20, 96};
  flows[1].strokeVolumeMl = 60.25;
  flows[1].flowRateMlS = {5, 300};
  flows[1].peakThroughPlaneVelocityCmSPerFrame = {15, 80};
  const auto table = dir / "planes.csv";
  review::writePlaneTable(planes, flows, table);
  review::writePlaneCurves(planes, flows, {0.0, 40.5}, review::curvesFileBeside(table));
  EXPECT_EQ(review::curvesFileBeside(table), dir / "planes_curves.csv");

  const auto rows = test::readCsvRows(table);
  ASSERT_EQ(rows.size(), 3u);
  const auto& header = rows[0];
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  EXPECT_EQ(rows[1][column("plane")], "ascending");
  EXPECT_EQ(rows[1][column("stroke_volume_ml")], "71.5");
  EXPECT_EQ(rows[1][column("regurgitant_fraction_percent")], "12.5");
  EXPECT_EQ(rows[1][column("lumen")], "vessel mask");
  EXPECT_EQ(rows[2][column("centre_s_mm")], "6");
  EXPECT_EQ(rows[2][column("lumen")], "contour");

  const auto curves = test::readCsvRows(dir / "planes_curves.csv");
  ASSERT_EQ(curves.size(), 3u);  // the header and 2 frames
  EXPECT_EQ(curves[0][2], "ascending_flow_rate_ml_per_s");
  EXPECT_EQ(curves[2][1], "40.5");
  EXPECT_EQ(curves[2][2], "350");
  EXPECT_EQ(curves[2][5], "80");  // descending's peak velocity in frame 1
  flows.pop_back();
  EXPECT_THROW(review::writePlaneTable(planes, flows, table), std::logic_error);
}

TEST(PlaneTable, TheConsistencyIsSaidInWordsWithQpQs) {
  std::vector<pipeline::MeasurementPlaneParameters> planes = {
      {"AAo", {0, 0, 0}, {0, 0, 1}, 15.0, {}}, {"MPA", {0, 40, 0}, {0, 0, 1}, 15.0, {}}};
  std::vector<analysis::FlowThroughPlane> flows(2);
  flows[0].strokeVolumeMl = 80.0;
  flows[1].strokeVolumeMl = 100.0;
  const pipeline::CaseParameters defaults;
  EXPECT_EQ(review::planeConsistencyText(defaults, planes, flows),
            "the first plane against the others: 100.0 ml out against 80.0 ml in, +25.0 % "
            "(beyond 10 %)\nQp/Qs 1.25");
  pipeline::CaseParameters named = defaults;
  named.quantification.consistencyChecks = {{"shunt", {"AAo"}, {"Ductus"}}};
  EXPECT_NE(review::planeConsistencyText(named, planes, flows).find("'Ductus'"), std::string::npos);
  EXPECT_EQ(review::planeConsistencyText(defaults, {planes[0]}, {flows[0]}), "");
}
