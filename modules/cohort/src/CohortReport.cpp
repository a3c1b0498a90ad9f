// The cohort's agreement table and its HTML report (docs/cohorts.md).

#include <algorithm>
#include <cmath>
#include <map>

#include "CohortData.h"
#include "flowlens/io/CsvTable.h"
#include "flowlens/report/SvgPlot.h"

namespace flowlens::cohort {
namespace {

using Json = nlohmann::json;

// The pairs of cases of one subject in groups a and b: indices into data.done.
std::vector<std::pair<std::size_t, std::size_t>> pairsOf(const CohortData& data,
                                                         const std::string& a,
                                                         const std::string& b) {
  std::map<std::string, std::pair<long, long>> bySubject;
  for (std::size_t i = 0; i < data.done.size(); ++i) {
    const auto& c = *data.done[i].c;
    if (c.pair.empty()) continue;
    auto& slot = bySubject.try_emplace(c.pair, -1, -1).first->second;
    if (c.group == a) slot.first = long(i);
    if (c.group == b) slot.second = long(i);
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& [subject, slot] : bySubject)
    if (slot.first >= 0 && slot.second >= 0)
      out.emplace_back(std::size_t(slot.first), std::size_t(slot.second));
  return out;
}

struct AgreementRow {
  std::string metric, a, b;
  analysis::BlandAltman ba;
  double icc = 0.0;
  std::vector<double> means, differences;  // per pair, for the plot
};

std::vector<AgreementRow> agreementRows(const CohortData& data) {
  std::vector<AgreementRow> rows;
  for (std::size_t i = 0; i < data.groups.size(); ++i)
    for (std::size_t j = i + 1; j < data.groups.size(); ++j) {
      const auto pairs = pairsOf(data, data.groups[i], data.groups[j]);
      if (pairs.empty()) continue;
      for (std::size_t m = 0; m < data.metricNames.size(); ++m) {
        AgreementRow r{data.metricNames[m], data.groups[i], data.groups[j], {}, 0.0, {}, {}};
        std::vector<double> a, b;
        std::vector<std::vector<double>> ratings;
        for (const auto& [x, y] : pairs) {
          a.push_back(data.done[x].metrics[m].value);
          b.push_back(data.done[y].metrics[m].value);
          ratings.push_back({a.back(), b.back()});
          r.means.push_back(0.5 * (a.back() + b.back()));
          r.differences.push_back(b.back() - a.back());
        }
        r.ba = analysis::blandAltman(a, b);
        r.icc = analysis::iccAbsoluteAgreement(ratings);
        rows.push_back(std::move(r));
      }
    }
  return rows;
}

std::string shown(double v, int digits = 3) {
  if (!std::isfinite(v)) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string pValue(double p) {
  if (!std::isfinite(p)) return "n/a";
  if (p < 0.001) return "&lt;0.001";
  char text[16];
  std::snprintf(text, sizeof text, "%.3f", p);
  return text;
}

// A per-frame series of a case, sampled at 0, 5, ..., 95 % of the cardiac cycle (linear
// interpolation, periodic), so that cases with other frame counts can be averaged.
constexpr int kCycleSamples = 20;
std::vector<double> onCycle(const DoneCase& d, const std::string& pointer) {
  const Json::json_pointer p(pointer);
  std::vector<double> v;
  if (d.metricsJson.contains(p))
    for (const auto& x : d.metricsJson[p]) v.push_back(x.is_number() ? x.get<double>() : NAN);
  const Json::json_pointer rrAt("/flow/rr_interval_ms");
  const double rr = d.metricsJson.contains(rrAt) && d.metricsJson[rrAt].is_number()
                        ? d.metricsJson[rrAt].get<double>()
                        : 0.0;
  std::vector<double> out(kCycleSamples, NAN);
  if (v.empty() || d.triggerTimesMs.size() != v.size() || !(rr > 0.0)) return out;
  const auto& times = d.triggerTimesMs;
  const std::size_t n = v.size();
  for (int s = 0; s < kCycleSamples; ++s) {
    const double t = rr * s / kCycleSamples;
    // The frames on either side of t, across the end of the cycle where needed.
    double t0 = times[n - 1] - rr, v0 = v[n - 1], t1 = times[0], v1 = v[0];
    for (std::size_t k = 0; k < n && times[k] <= t; ++k) {
      t0 = times[k], v0 = v[k];
      t1 = k + 1 < n ? times[k + 1] : times[0] + rr;
      v1 = k + 1 < n ? v[k + 1] : v[0];
    }
    out[std::size_t(s)] = t1 > t0 ? v0 + (t - t0) / (t1 - t0) * (v1 - v0) : v0;
  }
  return out;
}

std::string curvePlot(const CohortData& data, const std::string& title, const std::string& unit,
                      const std::string& pointer) {
  std::vector<report::PlotSeries> series;
  std::vector<double> x;
  for (int s = 0; s < kCycleSamples; ++s) x.push_back(100.0 * s / kCycleSamples);
  for (std::size_t g = 0; g < data.groups.size(); ++g) {
    std::vector<std::vector<double>> cases;
    for (const auto& d : data.done)
      if (d.c->group == data.groups[g]) cases.push_back(onCycle(d, pointer));
    report::PlotSeries s{data.groups[g] + " (mean, SD)", x, {}, {}, {}, false, int(g)};
    for (int k = 0; k < kCycleSamples; ++k) {
      std::vector<double> at;
      for (const auto& c : cases) at.push_back(c[std::size_t(k)]);
      const analysis::Summary sum = analysis::summarise(at);
      s.y.push_back(sum.mean);
      s.low.push_back(sum.mean - (std::isfinite(sum.sd) ? sum.sd : 0.0));
      s.high.push_back(sum.mean + (std::isfinite(sum.sd) ? sum.sd : 0.0));
    }
    series.push_back(std::move(s));
  }
  return report::svgLinePlot({title, "time (% of the cardiac cycle)", unit}, series);
}

std::string primaryVortexPointer(const Json& m) {
  const Json::json_pointer p("/vortices/primary_criterion");
  return m.contains(p) && m[p].is_string() ? "/vortices/" + m[p].get<std::string>() : "/none";
}

}  // namespace

std::vector<double> groupValues(const CohortData& data, const std::string& group,
                                std::size_t metric) {
  std::vector<double> v;
  for (const auto& d : data.done)
    if (d.c->group == group) v.push_back(d.metrics[metric].value);
  return v;
}

void writeAgreement(const CohortLayout& layout, const CohortData& data) {
  io::CsvTable table({"metric", "group_a", "group_b", "pairs", "bias_b_minus_a", "sd_difference",
                      "lower_limit_of_agreement", "upper_limit_of_agreement", "icc_2_1"});
  for (const auto& r : agreementRows(data)) {
    table.newRow();
    table.add(r.metric);
    table.add(r.a);
    table.add(r.b);
    table.add(static_cast<long long>(r.ba.pairs));
    for (double v : {r.ba.bias, r.ba.sdDifference, r.ba.lowerLimit, r.ba.upperLimit, r.icc})
      if (std::isfinite(v))
        table.add(v);
      else
        table.add(std::string());
  }
  table.write(layout.agreementTable());
}

std::string cohortReportHtml(const CohortManifest& manifest, const CohortData& data) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>FlowLens cohort report</title><style>body{font-family:sans-serif;"
      "max-width:70em;margin:2em auto;color:#222}table{border-collapse:collapse}"
      "th,td{padding:2px 8px;border-bottom:1px solid #ddd;text-align:right}"
      "th:first-child,td:first-child{text-align:left}h2{border-bottom:2px solid #246}"
      ".plot text{font-size:11px}.plot-title{font-weight:bold}.fail{color:#a00}"
      "</style></head><body>\n<h1>FlowLens cohort report</h1>\n";
  h += "<p>Manifest " + report::htmlEscaped(manifest.file.string()) + ": " +
       std::to_string(manifest.cases.size()) + " cases, " + std::to_string(data.done.size()) +
       " done, " + std::to_string(data.failed.size()) +
       " failed. FlowLens " FLOWLENS_VERSION
       ". Welch's t-test and the Mann-Whitney U test, two-sided, Holm-corrected over the "
       "table.</p>\n";
  if (!data.failed.empty()) {
    h += "<h2>Failed cases</h2><table><tr><th>case</th><th>group</th><th>error</th></tr>\n";
    for (std::size_t k = 0; k < data.failed.size(); ++k)
      h += "<tr class=\"fail\"><td>" + report::htmlEscaped(data.failed[k]->id) + "</td><td>" +
           report::htmlEscaped(data.failed[k]->group) + "</td><td>" +
           report::htmlEscaped(data.failureErrors[k]) + "</td></tr>\n";
    h += "</table>\n";
  }
  h += "<h2>Group comparison</h2><table><tr><th>metric</th><th>groups</th><th>a: mean (SD)"
       "</th><th>b: mean (SD)</th><th>a: median [IQR]</th><th>b: median [IQR]</th>"
       "<th>Welch p (Holm)</th><th>Mann-Whitney p (Holm)</th></tr>\n";
  for (const auto& r : data.comparison)
    h += "<tr><td>" + report::htmlEscaped(r.metric) + "</td><td>" +
         report::htmlEscaped(r.a + " / " + r.b) + "</td><td>" + shown(r.sa.mean) + " (" +
         shown(r.sa.sd) + ")</td><td>" + shown(r.sb.mean) + " (" + shown(r.sb.sd) + ")</td><td>" +
         shown(r.sa.median) + " [" + shown(r.sa.q1) + ", " + shown(r.sa.q3) + "]</td><td>" +
         shown(r.sb.median) + " [" + shown(r.sb.q1) + ", " + shown(r.sb.q3) + "]</td><td>" +
         pValue(r.welch.p) + " (" + pValue(r.welchHolm) + ")</td><td>" + pValue(r.mw.p) + " (" +
         pValue(r.mwHolm) + ")</td></tr>\n";
  h += "</table>\n<h2>Metrics by group</h2>\n";
  for (std::size_t m = 0; m < data.metricNames.size(); ++m) {
    std::vector<report::PlotGroup> groups;
    for (const auto& g : data.groups) groups.push_back({g, groupValues(data, g, m)});
    h += report::svgBoxPlot({data.metricNames[m], "group", data.metricNames[m]}, groups) + "\n";
  }
  h += "<h2>Curves over the cardiac cycle</h2>\n";
  h += curvePlot(data, "Peak velocity in the vessel", "speed (cm/s)",
                 "/flow/peak_velocity_cm_per_s_per_frame") +
       "\n";
  h += curvePlot(data, "Kinetic energy in the vessel (research)", "energy (mJ)",
                 "/flow/kinetic_energy_mJ_per_frame") +
       "\n";
  if (!data.done.empty())
    h += curvePlot(
             data, "Vortex volume (research)", "volume (ml)",
             primaryVortexPointer(data.done.front().metricsJson) + "/vortex_volume_ml_per_frame") +
         "\n";
  const auto agreement = agreementRows(data);
  if (!agreement.empty()) {
    h += "<h2>Agreement of paired cases</h2><table><tr><th>metric</th><th>groups</th><th>pairs"
         "</th><th>bias (b - a)</th><th>limits of agreement</th><th>ICC(2,1)</th></tr>\n";
    for (const auto& r : agreement)
      h += "<tr><td>" + report::htmlEscaped(r.metric) + "</td><td>" +
           report::htmlEscaped(r.a + " / " + r.b) + "</td><td>" + std::to_string(r.ba.pairs) +
           "</td><td>" + shown(r.ba.bias) + "</td><td>" + shown(r.ba.lowerLimit) + " to " +
           shown(r.ba.upperLimit) + "</td><td>" + shown(r.icc) + "</td></tr>\n";
    h += "</table>\n";
    for (const auto& r : agreement) {
      report::PlotSeries pairs{"pairs", r.means, r.differences, {}, {}, true, 0};
      h +=
          report::svgLinePlot(
              {"Bland-Altman: " + r.metric + " (" + r.b + " - " + r.a + ")",
               "mean",
               "difference",
               {{"bias", r.ba.bias}, {"-1.96 SD", r.ba.lowerLimit}, {"+1.96 SD", r.ba.upperLimit}}},
              {pairs}) +
          "\n";
    }
  }
  return h + "</body></html>\n";
}

}  // namespace flowlens::cohort
