#include "PlanesPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "flowlens/report/SvgPlot.h"

namespace flowlens::report {
namespace {

constexpr double kPixelsPerMm = 2.0;
constexpr double kMarginPx = 24.0;

// A projection: the image's horizontal and vertical patient axes (unit LPS vectors; the
// vertical one points up on the page).
struct View {
  const char* title;
  Eigen::Vector3d right, up;
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

Eigen::Vector3d vectorOf(const nlohmann::json& j) {
  return j.is_array() && j.size() == 3
             ? Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>())
             : Eigen::Vector3d::Zero();
}

std::string viewSvg(const View& view, const std::vector<Eigen::Vector3d>& vesselLps, double cellMm,
                    const nlohmann::json& planes, const nlohmann::json& planeParameters) {
  // Page coordinates (mm) of a patient position.
  const auto page = [&](const Eigen::Vector3d& p) {
    return std::pair<double, double>{p.dot(view.right), -p.dot(view.up)};
  };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  std::set<std::pair<long, long>> cells;  // the vessel's shadow on a grid of cellMm: row, column
  for (const auto& p : vesselLps) {
    const auto [x, y] = page(p);
    cells.insert({std::lround(y / cellMm), std::lround(x / cellMm)});
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  constexpr double kTitleWidthPx = 260.0;  // the title's room at the plots' 11 px font
  const double width =
      std::max(kTitleWidthPx, (x1 - x0 + 2 * cellMm) * kPixelsPerMm + 2 * kMarginPx);
  const double height = (y1 - y0 + 2 * cellMm) * kPixelsPerMm + 2 * kMarginPx + 16;
  const auto px = [&](double x) { return (x - x0 + cellMm) * kPixelsPerMm + kMarginPx; };
  const auto py = [&](double y) { return (y - y0 + cellMm) * kPixelsPerMm + kMarginPx + 16; };
  std::string svg = "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    number(width) + "\" height=\"" + number(height) + "\">";
  svg += "<text class=\"plot-title\" x=\"4\" y=\"14\">" + htmlEscaped(view.title) + "</text>";
  // One rectangle per run of cells along a row (the set holds a row's cells in order).
  for (auto it = cells.begin(); it != cells.end();) {
    const auto [cy, cx] = *it;
    long run = 1;
    while (cells.count({cy, cx + run})) ++run;
    svg += "<rect x=\"" + number(px((static_cast<double>(cx) - 0.5) * cellMm)) + "\" y=\"" +
           number(py((static_cast<double>(cy) - 0.5) * cellMm)) + "\" width=\"" +
           number(static_cast<double>(run) * cellMm * kPixelsPerMm) + "\" height=\"" +
           number(cellMm * kPixelsPerMm) + "\" fill=\"#9db8dc\"/>";
    std::advance(it, run);
  }
  for (std::size_t i = 0; i < planes.size() && i < planeParameters.size(); ++i) {
    const Eigen::Vector3d centre =
        vectorOf(planeParameters[i].value("centre_lps_mm", nlohmann::json()));
    const double radius = planeParameters[i].value("radius_mm", 0.0);
    const Eigen::Vector3d forward =
        vectorOf(planes[i].value("forward_direction_lps", nlohmann::json()));
    if (forward.norm() < 0.5 || !(radius > 0.0)) continue;
    const Eigen::Vector3d helper =
        std::abs(forward.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d e1 = forward.cross(helper).normalized(), e2 = forward.cross(e1);
    std::string points;
    for (int k = 0; k < 48; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 48.0;
      const auto [x, y] = page(centre + radius * (std::cos(a) * e1 + std::sin(a) * e2));
      points += number(px(x)) + "," + number(py(y)) + " ";
    }
    svg +=
        "<polygon points=\"" + points + "\" fill=\"none\" stroke=\"#b5000f\" stroke-width=\"2\"/>";
    const auto [cx, cy] = page(centre);
    const auto [tx, ty] = page(centre + 1.2 * radius * forward);
    svg += "<line x1=\"" + number(px(cx)) + "\" y1=\"" + number(py(cy)) + "\" x2=\"" +
           number(px(tx)) + "\" y2=\"" + number(py(ty)) +
           "\" stroke=\"#b5000f\" stroke-width=\"2\"/><circle cx=\"" + number(px(tx)) + "\" cy=\"" +
           number(py(ty)) + "\" r=\"3\" fill=\"#b5000f\"/>";
    // Each plane's label one line lower than the one before, so that planes side by side in
    // this view do not write over each other.
    svg += "<text x=\"" + number(px(cx) + 6) + "\" y=\"" + number(py(cy) - 6 + 13.0 * double(i)) +
           "\" fill=\"#b5000f\">" + htmlEscaped(planes[i].value("name", std::string("?"))) +
           "</text>";
  }
  return svg + "</svg>";
}

}  // namespace

std::string planesPictureSvg(const io::VtiContents& segmentation, const nlohmann::json& planes,
                             const nlohmann::json& parameters) {
  const auto& g = segmentation.geometry;
  const auto& mask = segmentation.array("vessel_mask").at(0);
  std::vector<Eigen::Vector3d> vessel;
  for (std::size_t v = 0; v < mask.size(); ++v)
    if (mask[v] > 0.5f) {
      const auto ijk = g.ijkOf(v);
      vessel.push_back(g.lpsFromIjk(Eigen::Vector3d(ijk[0], ijk[1], ijk[2])));
    }
  if (vessel.empty()) return "";
  const nlohmann::json planeParameters =
      parameters.contains("quantification")
          ? parameters["quantification"].value("planes", nlohmann::json::array())
          : nlohmann::json::array();
  // Cells as large as the coarsest spacing, so that the shadow has no gaps between slices.
  const double cell = g.spacingMm.maxCoeff();
  // Coronal from the front: +L to the right; sagittal from the patient's left: anterior (-P) on
  // the left, so +P to the right.
  return viewSvg({"Coronal, from the front (L right, S up)", Eigen::Vector3d::UnitX(),
                  Eigen::Vector3d::UnitZ()},
                 vessel, cell, planes, planeParameters) +
         viewSvg({"Sagittal, from the left (P right, S up)", Eigen::Vector3d::UnitY(),
                  Eigen::Vector3d::UnitZ()},
                 vessel, cell, planes, planeParameters);
}

}  // namespace flowlens::report
