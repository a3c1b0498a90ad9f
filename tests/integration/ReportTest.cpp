// flowlens-cli report end to end (issue 16): a processed phantom case with two measurement
// planes becomes one self-contained HTML page that headless Chromium (Debian's package) loads
// and draws, and a PDF that poppler's pdftoppm reads. What the report states is checked against
// what the phantom was written with (VENC, phases, grid), not against our own numbers; --anonymise
// leaves out every identifier.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "TestSupport.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/phantom/Phantoms.h"

namespace fs = std::filesystem;
using namespace flowlens;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(Report, IsOneSelfContainedPageThatChromiumDrawsAndAnonymises) {
  ASSERT_TRUE(test::toolAvailable("chromium")) << "chromium (.ci/install-deps.sh installs it)";
  test::TempDir dir("report");
  std::string output;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                         " --size 96x72x13 --spacing 3.4x3.4x4.4 --frames 10 --venc 160 --quiet"),
            0);
  // The arch's ascending and descending legs (Phantoms.h: centre 4,-12,20, arch radius 35 mm),
  // the normals along the flow.
  std::ofstream(dir / "planes.json") << R"({"quantification": {"planes": [
      {"name": "ascending", "centre_lps_mm": [4, -47, 20], "normal_lps": [0, 0, 1], "radius_mm": 14},
      {"name": "descending", "centre_lps_mm": [4, 23, 20], "normal_lps": [0, 0, -1], "radius_mm": 14,
       "lumen_contour_mm": [[13, 0], [9.19, 9.19], [0, 13], [-9.19, 9.19], [-13, 0],
                            [-9.19, -9.19], [0, -13], [9.19, -9.19]]}
    ]}})";
  ASSERT_EQ(test::runCli("process " + (dir / "case" / "dicom").string() + " --out " +
                             (dir / "processed").string() + " --params " +
                             (dir / "planes.json").string() + " --no-cache --quiet",
                         &output),
            0)
      << output;
  const fs::path html = dir / "report.html";
  ASSERT_EQ(test::runCli(
                "report " + (dir / "processed").string() + " --out " + html.string() + " --quiet",
                &output),
            0)
      << output;
  EXPECT_NE(output.find("(3 renders)"), std::string::npos) << output;
  const std::string page = test::readFile(html);
  // Self-contained: nothing to fetch, the renders inline.
  EXPECT_EQ(count(page, "src=\"http"), 0u);
  EXPECT_EQ(count(page, "<link"), 0u);
  EXPECT_EQ(count(page, "src=\"data:image/png;base64,"), 3u);
  // What the phantom was written with.
  EXPECT_NE(page.find("<th>VENC per encoding axis</th><td>160, 160, 160 cm/s</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<th>Cardiac phases</th><td>10</td>"), std::string::npos);
  EXPECT_NE(page.find("<th>Reconstructed voxel size</th><td>3.40 x 3.40 x 4.40 mm</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<th>Temporal resolution (reconstructed)</th><td>100.0 ms</td>"),
            std::string::npos);
  // The lumen across each plane: the phantom's tube (radius 11 mm) over 3.4 mm voxels, 6.5
  // voxels, within a voxel (the mask's wall layer is partial volume).
  const std::regex across("<th>Voxels across the vessel at ascending</th><td>([0-9.]+) \\(lumen");
  std::smatch a;
  ASSERT_TRUE(std::regex_search(page, a, across));
  EXPECT_NEAR(std::stod(a[1]), 22.0 / 3.4, 1.0) << a[0];
  // The phantom's tube has no branch: what goes up comes down. Its flow conservation is
  // reported within 10 %.
  const std::regex bias("relative bias (-?[0-9.]+) %");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page, m, bias));
  EXPECT_LT(std::abs(std::stod(m[1])), 10.0) << m[0];
  EXPECT_NE(page.find("<th>Flow consistency: the first plane against the others</th>"),
            std::string::npos);
  EXPECT_EQ(page.find("Warning: flow consistency"), std::string::npos);
  // The wall shear stress of the whole wall and of each plane's band: a peak in systole (the
  // phantom's waveform peaks at 200 ms) above its cycle's average.
  for (const char* region : {"whole wall", "ascending", "descending"}) {
    const std::regex wss(std::string("<th>Wall shear stress: ") + region +
                         "</th><td>peak ([0-9.]+) Pa at ([0-9]+) ms, time-averaged ([0-9.]+) Pa");
    std::smatch w;
    ASSERT_TRUE(std::regex_search(page, w, wss)) << region;
    EXPECT_GT(std::stod(w[1]), 1.5 * std::stod(w[3])) << w[0];
    EXPECT_NEAR(std::stod(w[2]), 200.0, 100.0) << w[0];
  }
  // The pressure drop from the first plane to the second over the arch, with its time.
  const std::regex drop(
      "<th>Pressure drop, ascending to descending</th><td>peak (-?[0-9.]+) mmHg at ([0-9]+) ms");
  std::smatch d;
  ASSERT_TRUE(std::regex_search(page, d, drop));
  EXPECT_LT(std::abs(std::stod(d[1])), 20.0) << d[0];
  for (const char* section :
       {"Corrections applied", "Quality control", "Segmentation", "Flow", "Wall shear stress",
        "Relative pressure", "Vortex burden", "Renders", "Parameters and software"})
    EXPECT_NE(page.find(std::string("<h2>") + section), std::string::npos) << section;
  // Names for people: no DICOM '^' anywhere, the name as FAMILY, GIVEN.
  EXPECT_NE(page.find("<th>Patient name</th><td>PHANTOM, FLOWLENS</td>"), std::string::npos);
  EXPECT_EQ(page.find("PHANTOM^"), std::string::npos);
  // The first numbers against what the phantom was written with: peak speed 120 cm/s, and per
  // plane the analytic Poiseuille stroke volume v_peak pi R^2 / 2 x the waveform's mean x RR.
  const std::regex peak("<th>Peak velocity</th><td>([0-9.]+) cm/s");
  std::smatch pm;
  ASSERT_TRUE(std::regex_search(page, pm, peak));
  EXPECT_NEAR(std::stod(pm[1]), 120.0, 12.0) << pm[0];
  double waveformMean = 0.0;
  for (int f = 0; f < 10; ++f) waveformMean += phantom::systolicWaveform(f / 10.0) / 10.0;
  const double trueStrokeMl = 0.5 * 120.0 * waveformMean * 3.14159265358979 * 11.0 * 11.0 * 0.01;
  for (const char* plane : {"ascending", "descending"}) {
    const std::regex row(std::string("<th>Plane ") + plane +
                         "</th><td>stroke volume ([0-9.]+) ml \\(forward ([0-9.]+) ml, backward "
                         "([0-9.]+) ml\\), regurgitant fraction ([0-9.]+) %");
    std::smatch r;
    ASSERT_TRUE(std::regex_search(page, r, row)) << plane;
    EXPECT_NEAR(std::stod(r[1]), trueStrokeMl, 0.1 * trueStrokeMl) << r[0];
    EXPECT_NEAR(std::stod(r[2]) - std::stod(r[3]), std::stod(r[1]), 0.15) << r[0];
    EXPECT_LT(std::stod(r[4]), 3.0) << r[0];
  }
  // Where the planes lie: each plane's disk in the coronal and the sagittal projection.
  // The ascending plane as its disk (48 points), the descending one as its outline: an octagon
  // 13 mm from the centre to each corner (outside the 11 mm tube, so its flow is the tube's),
  // 26 mm across in both projections at the picture's 2 px per mm.
  EXPECT_EQ(count(page, "<polygon "), 4u);
  std::vector<std::size_t> pointCounts;
  const std::regex polygon("<polygon points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), polygon);
       it != std::sregex_iterator(); ++it) {
    std::istringstream points((*it)[1].str());
    std::vector<double> xs;
    for (std::string point; points >> point;) xs.push_back(std::stod(point));
    pointCounts.push_back(xs.size());
    if (xs.size() == 8) {
      EXPECT_NEAR(*std::max_element(xs.begin(), xs.end()) - *std::min_element(xs.begin(), xs.end()),
                  52.0, 0.5);
    }
  }
  std::sort(pointCounts.begin(), pointCounts.end());
  EXPECT_EQ(pointCounts, (std::vector<std::size_t>{8, 8, 48, 48}));

  // Chromium loads it and draws it: the DOM holds the sections and the three images, and the
  // screenshot shows text and pictures (not a blank or an error page).
  ASSERT_EQ(test::runCommand(
                test::headlessChromium(dir / "profile", "--dump-dom file://" + html.string()) +
                    " 2>/dev/null",
                &output),
            0);
  EXPECT_EQ(count(output, "<h2>"), count(page, "<h2>"));
  EXPECT_EQ(count(output, "<img "), 3u);
  EXPECT_EQ(count(output, "<svg "), count(page, "<svg "));
  const fs::path shot = dir / "report.png";
  ASSERT_EQ(test::runCommand(test::headlessChromium(
                                 dir / "profile", "--window-size=1100,3000 --screenshot=" +
                                                      shot.string() + " file://" + html.string()) +
                                 " 2>&1",
                             &output),
            0)
      << output;
  const auto png = io::readPng(shot);
  std::size_t dark = 0, coloured = 0;
  for (std::size_t p = 0; p + 3 < png.rgba.size(); p += 4) {
    const int r = png.rgba[p], g = png.rgba[p + 1], b = png.rgba[p + 2];
    dark += r + g + b < 200;
    coloured += std::max({r, g, b}) - std::min({r, g, b}) > 60;
  }
  const double pixels = double(png.width) * png.height;
  EXPECT_GT(double(dark) / pixels, 0.01) << "text and the flow texture's black background";
  EXPECT_GT(double(coloured) / pixels, 0.001) << "plots and renders in colour";

  // The same page printed to PDF by Chromium, and read back by poppler's pdftoppm: pages that
  // hold text and pictures.
  ASSERT_TRUE(test::toolAvailable("pdftoppm")) << "pdftoppm (.ci/install-deps.sh installs it)";
  const fs::path pdf = dir / "report.pdf";
  ASSERT_EQ(test::runCli("report " + (dir / "processed").string() + " --out " + html.string() +
                             " --pdf " + pdf.string() + " --quiet",
                         &output),
            0)
      << output;
  EXPECT_EQ(test::readFile(pdf).substr(0, 5), "%PDF-");
  ASSERT_EQ(
      test::runCommand(
          "pdftoppm -r 40 -png " + pdf.string() + " " + (dir / "page").string() + " 2>&1", &output),
      0)
      << output;
  int pages = 0;
  double darkest = 1.0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().rfind("page-", 0) == 0) {
      ++pages;
      const auto printed = io::readPng(e.path());
      std::size_t inked = 0;
      for (std::size_t p = 0; p + 3 < printed.rgba.size(); p += 4)
        inked += printed.rgba[p] + printed.rgba[p + 1] + printed.rgba[p + 2] < 300;
      darkest = std::min(darkest, 1.0 - double(inked) / (double(printed.width) * printed.height));
    }
  EXPECT_GE(pages, 3) << "the sections, plots and renders do not fit on fewer";
  EXPECT_LT(darkest, 0.99) << "some page holds ink";

  // Anonymised: no name, ID, birth or study date, UID or input path.
  ASSERT_EQ(test::runCli("report " + (dir / "processed").string() + " --out " + html.string() +
                             " --anonymise --no-renders --quiet",
                         &output),
            0)
      << output;
  const std::string anonymous = test::readFile(html);
  const std::string study = test::readFile(dir / "processed" / "study.json");
  const auto dateAt = study.find("\"study_date\": \"");
  ASSERT_NE(dateAt, std::string::npos);
  const std::string studyDate = study.substr(dateAt + 15, 8);
  // Dates for people: YYYY-MM-DD.
  const std::string isoStudyDate =
      studyDate.substr(0, 4) + "-" + studyDate.substr(4, 2) + "-" + studyDate.substr(6, 2);
  EXPECT_NE(page.find("<th>Study date</th><td>" + isoStudyDate + "</td>"), std::string::npos);
  for (const std::string& identifier :
       {std::string("PHANTOM"), std::string("FLOWLENS-PHANTOM"), std::string("19700101"),
        std::string("1970-01-01"), std::string("1.2.276."), studyDate, isoStudyDate})
    EXPECT_EQ(anonymous.find(identifier), std::string::npos) << identifier;
  EXPECT_EQ(anonymous.find((dir / "case").string()), std::string::npos);
  EXPECT_EQ(count(anonymous, "<img "), 0u);
  // A case without vortices (a Womersley tube): nothing for a cutaway to reveal; the page says
  // so in place of that picture and keeps the other two.
  ASSERT_EQ(
      test::runCli("phantom --out " + (dir / "tube").string() +
                   " --shape tube-womersley --size 48x40x24 --spacing 2x2x2 --frames 8 --quiet"),
      0);
  ASSERT_EQ(test::runCli("process " + (dir / "tube" / "dicom").string() + " --out " +
                             (dir / "tube-processed").string() + " --no-cache --quiet",
                         &output),
            0)
      << output;
  ASSERT_EQ(test::runCli("report " + (dir / "tube-processed").string() + " --out " +
                             (dir / "tube.html").string() + " --quiet",
                         &output),
            0)
      << output;
  const std::string tube = test::readFile(dir / "tube.html");
  EXPECT_NE(tube.find("<b>Automatic cutaway.</b> Not made: an automatic cutaway needs something "
                      "to reveal"),
            std::string::npos);
  EXPECT_EQ(count(tube, "src=\"data:image/png;base64,"), 2u);

  // A folder that is not a processed case is named.
  EXPECT_EQ(test::runCli("report " + dir.path().string() + " --out " + html.string(), &output), 1);
  EXPECT_NE(output.find("is not a processed case"), std::string::npos) << output;
}
