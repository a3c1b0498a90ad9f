#include "PlanesPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "flowlens/analysis/FlowQuantification.h"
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
  const auto px = [&](double x) { return (x - x0 + cellMm) * kPixelsPerMm + kMarginPx; };
  // Wide enough for the title and for each plane's name written right of its centre.
  constexpr double kLabelCharPx = 7.0;  // an upper bound of a character's width at 11 px
  double width = std::max(kTitleWidthPx, (x1 - x0 + 2 * cellMm) * kPixelsPerMm + 2 * kMarginPx);
  for (std::size_t i = 0; i < planes.size() && i < planeParameters.size(); ++i) {
    const auto [cx, cy] =
        page(vectorOf(planeParameters[i].value("centre_lps_mm", nlohmann::json())));
    const auto name = planes[i].value("name", std::string("?"));
    width = std::max(width, px(cx) + 6 + kLabelCharPx * static_cast<double>(name.size()) + 4);
  }
  const double height = (y1 - y0 + 2 * cellMm) * kPixelsPerMm + 2 * kMarginPx + 16;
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
    std::string points;
    const auto addPoint = [&](const Eigen::Vector3d& lps) {
      const auto [x, y] = page(lps);
      points += number(px(x)) + "," + number(py(y)) + " ";
    };
    // The lumen's outline when the plane has one (on the axes of its own normal), else its disk.
    const Eigen::Vector3d normal =
        vectorOf(planeParameters[i].value("normal_lps", nlohmann::json())).normalized();
    const nlohmann::json contour =
        planeParameters[i].value("lumen_contour_mm", nlohmann::json::array());
    if (contour.is_array() && contour.size() >= 3 && normal.allFinite()) {
      const analysis::PlaneAxes axes = analysis::planeAxes(normal);
      for (const auto& uv : contour)
        addPoint(centre + uv.at(0).get<double>() * axes.u + uv.at(1).get<double>() * axes.v);
    } else {
      const analysis::PlaneAxes axes = analysis::planeAxes(forward.normalized());
      for (int k = 0; k < 48; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 48.0;
        addPoint(centre + radius * (std::cos(a) * axes.u + std::sin(a) * axes.v));
      }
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
