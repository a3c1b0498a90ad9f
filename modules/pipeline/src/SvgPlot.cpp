#include "flowlens/pipeline/SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace flowlens::pipeline {
namespace {

constexpr double kWidth = 560, kHeight = 260, kLeft = 64, kRight = 150, kTop = 28, kBottom = 44;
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
  for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * span; t += step)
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
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      }
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                    fixed(kWidth, 0) + "\" height=\"" + fixed(kHeight, 0) + "\" viewBox=\"0 0 " +
                    fixed(kWidth, 0) + " " + fixed(kHeight, 0) + "\" role=\"img\" aria-label=\"" +
                    htmlEscaped(axes.title) + "\">";
  svg += "<text x=\"" + fixed(kLeft, 0) + "\" y=\"16\" class=\"plot-title\">" +
         htmlEscaped(axes.title) + "</text>";
  if (!std::isfinite(x0)) return svg + "<text x=\"70\" y=\"120\">no values</text></svg>";
  y0 = std::min(y0, 0.0);  // the zero line shows, as flow and volumes are read against it
  if (x1 == x0) x1 = x0 + 1.0;
  if (y1 == y0) y1 = y0 + 1.0;
  const double w = kWidth - kLeft - kRight, h = kHeight - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * w; };
  const auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * h; };
  svg += "<rect x=\"" + fixed(kLeft) + "\" y=\"" + fixed(kTop) + "\" width=\"" + fixed(w) +
         "\" height=\"" + fixed(h) + "\" fill=\"none\" stroke=\"#888\"/>";
  const auto xt = ticks(x0, x1), yt = ticks(y0, y1);
  for (double t : xt)
    svg += "<line x1=\"" + fixed(px(t)) + "\" y1=\"" + fixed(kTop + h) + "\" x2=\"" + fixed(px(t)) +
           "\" y2=\"" + fixed(kTop + h + 4) + "\" stroke=\"#888\"/><text x=\"" + fixed(px(t)) +
           "\" y=\"" + fixed(kTop + h + 16) + "\" text-anchor=\"middle\">" +
           fixed(t, digitsFor(xt)) + "</text>";
  for (double t : yt)
    svg += "<line x1=\"" + fixed(kLeft - 4) + "\" y1=\"" + fixed(py(t)) + "\" x2=\"" +
           fixed(kLeft + w) + "\" y2=\"" + fixed(py(t)) + "\" stroke=\"#ddd\"/><text x=\"" +
           fixed(kLeft - 6) + "\" y=\"" + fixed(py(t) + 4) + "\" text-anchor=\"end\">" +
           fixed(t, digitsFor(yt)) + "</text>";
  svg += "<text x=\"" + fixed(kLeft + w / 2) + "\" y=\"" + fixed(kHeight - 8) +
         "\" text-anchor=\"middle\">" + htmlEscaped(axes.xLabel) + "</text>";
  svg += "<text transform=\"translate(14," + fixed(kTop + h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + htmlEscaped(axes.yLabel) + "</text>";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const char* colour = kColours[k % std::size(kColours)];
    std::string points;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        points += fixed(px(s.x[i])) + "," + fixed(py(s.y[i])) + " ";
    svg += "<polyline fill=\"none\" stroke=\"" + std::string(colour) +
           "\" stroke-width=\"2\" points=\"" + points + "\"/>";
    const double ly = kTop + 14 + 18 * double(k);
    svg += "<line x1=\"" + fixed(kLeft + w + 10) + "\" y1=\"" + fixed(ly - 4) + "\" x2=\"" +
           fixed(kLeft + w + 28) + "\" y2=\"" + fixed(ly - 4) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/><text x=\"" + fixed(kLeft + w + 32) + "\" y=\"" + fixed(ly) +
           "\">" + htmlEscaped(s.name) + "</text>";
  }
  return svg + "</svg>";
}

}  // namespace flowlens::pipeline
