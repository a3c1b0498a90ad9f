#pragma once
// The report of one processed case (docs/reports.md): one self-contained HTML page (styles,
// plots as inline SVG and images as data URIs; nothing fetched) with what the 2023 4D flow CMR
// consensus asks a report to state, quality control, the results, the renders, every parameter
// and the software version.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::report {

struct ReportImage {
  std::string title;
  std::string caption;
  std::string png;  // the file's bytes; empty: not made, and the caption says why
};

struct ReportOptions {
  // Leaves out the patient's name, ID and birth date, the study date, every UID and the input
  // path.
  bool anonymise = false;
};

// From `caseDirectory` (a `process` result: study.json, metrics.json, parameters.json); throws
// InputError naming the file that is missing or damaged.
std::string caseReportHtml(const std::filesystem::path& caseDirectory,
                           const std::vector<ReportImage>& images, const ReportOptions& options);

}  // namespace flowlens::report
