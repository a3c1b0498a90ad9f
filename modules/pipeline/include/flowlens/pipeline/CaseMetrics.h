#pragma once
// The per-case numbers a cohort compares (docs/cohorts.md), taken from a case's metrics.json:
// one place for their names, units and meaning. Names carry their unit.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flowlens::pipeline {

struct CaseMetric {
  std::string name;    // e.g. "peak_velocity_cm_per_s", "plane_ao_stroke_volume_ml"
  double value = 0.0;  // NaN where the case has no such value (e.g. no eddy-current fit)
};

// In a fixed order: the whole-case metrics, then three per measurement plane.
std::vector<CaseMetric> caseMetrics(const nlohmann::json& metrics);

// Each metric as "name: meaning" (a plane's as "plane_NAME_suffix: meaning"), for docs/cohorts.md.
std::vector<std::string> caseMetricDescriptions();

}  // namespace flowlens::pipeline
