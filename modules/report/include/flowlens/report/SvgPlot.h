#pragma once
// Small line plots as inline SVG, for self-contained HTML reports: axes with ticks and units,
// one polyline per series, a legend.

#include <string>
#include <vector>

namespace flowlens::report {

struct PlotSeries {
  std::string name;
  std::vector<double> x = {}, y = {};
  std::vector<double> low = {}, high = {};  // optional: a shaded band from low to high at each x
  bool points = false;                      // dots instead of a line (a scatter plot)
  int colour = -1;                          // an index into the palette; -1: the series' own place
};

struct PlotAxes {
  std::string title;
  std::string xLabel;  // with its unit, e.g. "time (ms)"
  std::string yLabel;
  std::vector<std::pair<std::string, double>> levels = {};  // dashed horizontal lines, labelled
  std::vector<std::string> xNames = {};  // when set: the x ticks are 0, 1, ... with these names
  bool yFromZero = true;  // the y axis includes 0 (flows, volumes); false: fitted to the values
};

std::string svgLinePlot(const PlotAxes& axes, const std::vector<PlotSeries>& series);

// One box per group: the quartiles, the median, whiskers to the furthest value within 1.5 IQR,
// and every value as a dot.
struct PlotGroup {
  std::string name;
  std::vector<double> values;
};
std::string svgBoxPlot(const PlotAxes& axes, const std::vector<PlotGroup>& groups);

// Text with &, <, > and " escaped for HTML and SVG.
std::string htmlEscaped(const std::string& text);

}  // namespace flowlens::report
