#pragma once
// Small line plots as inline SVG, for self-contained HTML reports: axes with ticks and units,
// one polyline per series, a legend.

#include <string>
#include <vector>

namespace flowlens::pipeline {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
};

struct PlotAxes {
  std::string title;
  std::string xLabel;  // with its unit, e.g. "time (ms)"
  std::string yLabel;
};

std::string svgLinePlot(const PlotAxes& axes, const std::vector<PlotSeries>& series);

// Text with &, <, > and " escaped for HTML and SVG.
std::string htmlEscaped(const std::string& text);

}  // namespace flowlens::pipeline
