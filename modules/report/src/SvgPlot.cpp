#include "flowlens/report/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "flowlens/analysis/Statistics.h"

namespace flowlens::report {
namespace {

constexpr double kWidth = 600, kHeight = 260, kLeft = 64, kRight = 190, kTop = 28, kBottom = 44;
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string fixed(double v, int digits = 1) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

// About 5 round tick values covering [low, high].
std::vector<double> ticks(double low, double high) {
  const double span = high - low;
  const double raw = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> out;
  // At most a dozen: beyond 2^53 adding the step may not change t.
  for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * span && out.size() < 12;
       t += step)
    out.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
  return out;
}

int digitsFor(const std::vector<double>& t) {
  if (t.size() < 2) return 1;
  const double step = t[1] - t[0];
  return step >= 1.0 ? 0 : int(std::ceil(-std::log10(step)));
}

}  // namespace

std::string htmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svgLinePlot(const PlotAxes& axes, const std::vector<PlotSeries>& series) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i])) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        for (const auto* v : {&s.y, &s.low, &s.high})
          if (i < v->size() && std::isfinite((*v)[i]))
            y0 = std::min(y0, (*v)[i]), y1 = std::max(y1, (*v)[i]);
      }
  for (const auto& [name, y] : axes.levels)
    if (std::isfinite(y)) y0 = std::min(y0, y), y1 = std::max(y1, y);
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                    fixed(kWidth, 0) + "\" height=\"" + fixed(kHeight, 0) + "\" viewBox=\"0 0 " +
                    fixed(kWidth, 0) + " " + fixed(kHeight, 0) + "\" role=\"img\" aria-label=\"" +
                    htmlEscaped(axes.title) + "\">";
  svg += "<text x=\"" + fixed(kLeft, 0) + "\" y=\"16\" class=\"plot-title\">" +
         htmlEscaped(axes.title) + "</text>";
  if (!std::isfinite(x0) || !std::isfinite(y0))
    return svg + "<text x=\"70\" y=\"120\">no values</text></svg>";
  if (axes.yFromZero) y0 = std::min(y0, 0.0);  // flows and volumes are read against zero
  const double margin = axes.yFromZero ? 0.0 : 0.05 * (y1 - y0);
  y0 -= margin, y1 += margin;
  if (x1 == x0) x1 = x0 + 1.0;
  if (y1 == y0) y1 = y0 + 1.0;
  const double w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * w; };
  const auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * h; };
  svg += "<rect x=\"" + fixed(kLeft) + "\" y=\"" + fixed(kTop) + "\" width=\"" + fixed(w) +
         "\" height=\"" + fixed(h) + "\" fill=\"none\" stroke=\"#888\"/>";
  std::vector<double> xt = ticks(x0, x1);
  if (!axes.xNames.empty()) {
    xt.clear();
    for (std::size_t n = 0; n < axes.xNames.size(); ++n) xt.push_back(double(n));
  }
  const auto yt = ticks(y0, y1);
  for (std::size_t n = 0; n < xt.size(); ++n) {
    const double t = xt[n];
    svg += "<line x1=\"" + fixed(px(t)) + "\" y1=\"" + fixed(kTop + h) + "\" x2=\"" + fixed(px(t)) +
           "\" y2=\"" + fixed(kTop + h + 4) + "\" stroke=\"#888\"/><text x=\"" + fixed(px(t)) +
           "\" y=\"" + fixed(kTop + h + 16) + "\" text-anchor=\"middle\">" +
           (axes.xNames.empty() ? fixed(t, digitsFor(xt)) : htmlEscaped(axes.xNames[n])) +
           "</text>";
  }
  for (double t : yt)
    svg += "<line x1=\"" + fixed(kLeft - 4) + "\" y1=\"" + fixed(py(t)) + "\" x2=\"" +
           fixed(kLeft + w) + "\" y2=\"" + fixed(py(t)) + "\" stroke=\"#ddd\"/><text x=\"" +
           fixed(kLeft - 6) + "\" y=\"" + fixed(py(t) + 4) + "\" text-anchor=\"end\">" +
           fixed(t, digitsFor(yt)) + "</text>";
  svg += "<text x=\"" + fixed(kLeft + w / 2) + "\" y=\"" + fixed(kHeight - 8) +
         "\" text-anchor=\"middle\">" + htmlEscaped(axes.xLabel) + "</text>";
  svg += "<text transform=\"translate(14," + fixed(kTop + h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + htmlEscaped(axes.yLabel) + "</text>";
  int legendRows = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const char* colour =
        kColours[(s.colour >= 0 ? std::size_t(s.colour) : k) % std::size(kColours)];
    std::string points;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        points += fixed(px(s.x[i])) + "," + fixed(py(s.y[i])) + " ";
    if (s.low.size() == s.x.size() && s.high.size() == s.x.size()) {
      std::string band;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.high[i])) band += fixed(px(s.x[i])) + "," + fixed(py(s.high[i])) + " ";
      for (std::size_t i = s.x.size(); i-- > 0;)
        if (std::isfinite(s.low[i])) band += fixed(px(s.x[i])) + "," + fixed(py(s.low[i])) + " ";
      svg += "<polygon fill=\"" + std::string(colour) + "\" fill-opacity=\"0.2\" points=\"" + band +
             "\"/>";
    }
    if (s.points) {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          svg += "<circle cx=\"" + fixed(px(s.x[i])) + "\" cy=\"" + fixed(py(s.y[i])) +
                 "\" r=\"3\" fill=\"" + colour + "\"/>";
    } else {
      svg += "<polyline fill=\"none\" stroke=\"" + std::string(colour) +
             "\" stroke-width=\"2\" points=\"" + points + "\"/>";
    }
    if (s.name.empty()) continue;
    const double ly = kTop + 14 + 18 * double(legendRows++);
    svg += "<line x1=\"" + fixed(kLeft + w + 10) + "\" y1=\"" + fixed(ly - 4) + "\" x2=\"" +
           fixed(kLeft + w + 28) + "\" y2=\"" + fixed(ly - 4) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/><text x=\"" + fixed(kLeft + w + 32) + "\" y=\"" + fixed(ly) +
           "\">" + htmlEscaped(s.name) + "</text>";
  }
  for (const auto& [name, y] : axes.levels)
    if (std::isfinite(y))
      svg += "<line x1=\"" + fixed(kLeft) + "\" y1=\"" + fixed(py(y)) + "\" x2=\"" +
             fixed(kLeft + w) + "\" y2=\"" + fixed(py(y)) +
             "\" stroke=\"#555\" stroke-dasharray=\"5,3\"/><text x=\"" + fixed(kLeft + w + 4) +
             "\" y=\"" + fixed(py(y) + 4) + "\">" + htmlEscaped(name) + "</text>";
  return svg + "</svg>";
}

std::string svgBoxPlot(const PlotAxes& axes, const std::vector<PlotGroup>& groups) {
  // Drawn on the line plot's frame: each group at x = its index, the box as a band series.
  std::vector<PlotSeries> series;
  PlotAxes frame = axes;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<double> v;
    for (double x : groups[g].values)
      if (std::isfinite(x)) v.push_back(x);
    if (v.empty()) continue;
    const analysis::Summary s = analysis::summarise(v);
    const double q1 = s.q1, q3 = s.q3, median = s.median, reach = 1.5 * (q3 - q1);
    double lowWhisker = median, highWhisker = median;
    for (double x : v) {
      if (x >= q1 - reach) lowWhisker = std::min(lowWhisker, x);
      if (x <= q3 + reach) highWhisker = std::max(highWhisker, x);
    }
    const double x = double(g);
    const int colour = int(g);
    series.push_back({groups[g].name + " (n " + std::to_string(v.size()) + ")",
                      {x - 0.25, x + 0.25},
                      {median, median},
                      {q1, q1},
                      {q3, q3},
                      false,
                      colour});
    series.push_back({"", {x, x}, {lowWhisker, highWhisker}, {}, {}, false, colour});
    series.push_back({"", std::vector<double>(v.size(), x), v, {}, {}, true, colour});
  }
  for (const auto& g : groups) frame.xNames.push_back(g.name);
  frame.yFromZero = false;  // groups are compared with each other, not with zero
  // Room on either side of the outer boxes.
  series.push_back({"", {-0.6, double(groups.size()) - 0.4}, {NAN, NAN}, {}, {}, true});
  return svgLinePlot(frame, series);
}

}  // namespace flowlens::report
