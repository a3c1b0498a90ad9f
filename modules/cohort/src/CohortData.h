#pragma once
// Internal: what the cohort's tables and report are made from, read once from the folder.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flowlens/analysis/Statistics.h"
#include "flowlens/cohort/Cohort.h"

namespace flowlens::cohort {

struct DoneCase {
  const CohortCase* c = nullptr;
  std::vector<pipeline::CaseMetric> metrics;  // one per CohortData::metricNames, NaN where absent
  nlohmann::json metricsJson;
  std::vector<double> triggerTimesMs;  // from the case's study.json
};

struct ComparisonRow {
  std::string metric, a, b;
  analysis::Summary sa, sb;
  analysis::TestResult welch, mw;
  double welchHolm = 0.0, mwHolm = 0.0;
};

struct CohortData {
  std::vector<std::string> groups;  // in the order they first appear in the manifest
  std::vector<std::string> metricNames;
  std::vector<DoneCase> done;
  std::vector<const CohortCase*> failed;
  std::vector<std::string> failureErrors;  // the failed cases' errors, in the same order
  std::vector<ComparisonRow> comparison;   // every pair of groups, every metric, Holm over all
};

// The metric's values of a group's done cases.
std::vector<double> groupValues(const CohortData& data, const std::string& group,
                                std::size_t metric);

// agreement.csv: for every pair of groups that share pair ids (manifest column `pair`), every
// metric's Bland-Altman bias and limits (b - a) and ICC(2,1). No pairs: no rows.
void writeAgreement(const CohortLayout& layout, const CohortData& data);

// The cohort's report.html (docs/cohorts.md).
std::string cohortReportHtml(const CohortManifest& manifest, const CohortData& data);

}  // namespace flowlens::cohort
