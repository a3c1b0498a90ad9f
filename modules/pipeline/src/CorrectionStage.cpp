#include <fstream>

#include "Stages.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/pipeline/CaseFiles.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline::detail {
namespace {

nlohmann::json correctionReport(const CaseParameters& p, const preprocess::CorrectionReport& report,
                                const FlowSeries& series) {
  const auto& options = p.correction;
  nlohmann::json j = {{"format", "FlowLens correction report"},
                      {"units", {{"velocity", "cm/s along patient L, P, S"}, {"time", "s"}}},
                      {"input", series.provenance.source},
                      {"order_of_stages", {"phase unwrapping", "eddy-current correction"}},
                      {"parameters", sectionJson(p, "correction")},
                      {"unwrap",
                       {{"method", preprocess::methodName(options.unwrap.method)},
                        {"signal_voxels", report.unwrap.signalVoxels},
                        {"changed_voxel_components_per_frame", report.unwrap.changedPerFrame},
                        {"seconds", report.unwrapSeconds}}}};
  if (!report.eddy) {
    j["eddy"] = {{"applied", false},
                 {"requested", options.eddy.has_value()},
                 {"reason", report.eddyNotAppliedReason}};
    return j;
  }
  const auto& fit = *report.eddy;
  nlohmann::json exponents = nlohmann::json::array();
  for (const auto& e : fit.exponents) exponents.push_back({e[0], e[1], e[2]});
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json{v[0], v[1], v[2]}; };
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& b : fit.edgeBands)
    bands.push_back({{"face", std::string(1, "ijk"[b.axis]) + (b.highEnd ? "+" : "-")},
                     {"layers", b.layers},
                     {"static_voxels", b.voxels},
                     {"step_sigmas", b.stepSigmas}});
  j["eddy"] = {
      {"applied", true},
      {"requested", true},
      {"order", fit.order},
      {"model", "v_b = sum_n c_n x^a y^b z^c, x = (p - centre) / half_extent per LPS axis"},
      {"normalisation",
       {{"centre_lps_mm", vec(fit.frame.centreLps)},
        {"half_extent_mm", vec(fit.frame.halfExtentMm)}}},
      {"exponents_abc", exponents},
      {"coefficients_cm_per_s",
       {{"L", fit.coefficientsCmS[0]},
        {"P", fit.coefficientsCmS[1]},
        {"S", fit.coefficientsCmS[2]}}},
      {"static_mask",
       {{"voxels", fit.staticVoxels},
        {"fraction_of_fov", fit.staticFraction},
        {"rejected_by_robust_fit", fit.rejectedVoxels},
        {"edge_bands", bands},
        {"robust_fit_fell_back", fit.robustFitFellBack}}},
      // The residual here is the fit's noise, not its bias.
      {"acceptable_offset_cm_per_s", preprocess::kAcceptableBackgroundOffsetCmS},
      {"residual_rms_cm_per_s",
       {{"L", fit.residualRmsCmS[0]}, {"P", fit.residualRmsCmS[1]}, {"S", fit.residualRmsCmS[2]}}},
      {"seconds", report.eddySeconds}};
  return j;
}

void writeStaticMask(const fs::path& file, const FlowSeries& series,
                     const preprocess::EddyFit& fit) {
  const auto& g = series.geometry;
  std::array<std::vector<float>, 3> background;
  for (auto& b : background) b.resize(g.voxelCount());
  for (int k = 0; k < g.size[2]; ++k) {
    for (int j = 0; j < g.size[1]; ++j) {
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d b = fit.backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
        for (int c = 0; c < 3; ++c)
          background[c][g.linearIndex(i, j, k)] = static_cast<float>(b[c]);
      }
    }
  }
  io::writeVti(file, g,
               {{"static_mask", {}, fit.staticMask, {}},
                {"background_velocity", {background[0], background[1], background[2]}, {}, {}}});
}

}  // namespace

const std::vector<std::string> kCorrectionFiles = {
    case_files::kStudySeries, case_files::kStudy, case_files::kStudyFrames, case_files::kCorrection,
    case_files::kStaticMask};

FlowSeries importInput(const fs::path& input, const dicom::ImportOptions& options,
                       const Progress& progress) {
  if (fs::exists(input / case_files::kStudySeries)) {
    FlowSeries s = io::importExportedStudy(input);
    s.provenance.source = fs::absolute(input).string();
    return s;
  }
  return dicom::importFlowStudy(input, options, progress);
}

CorrectionResult computeCorrection(const fs::path& input, const CaseParameters& p,
                                   const Progress& progress) {
  return computeCorrection(importInput(input, p.import, progress), p, progress);
}

CorrectionResult computeCorrection(FlowSeries series, const CaseParameters& p,
                                   const Progress& progress) {
  auto report = preprocess::correctStudy(series, p.correction, progress);
  series.provenance.notes.push_back(
      "corrected: unwrap " + preprocess::methodName(p.correction.unwrap.method) +
      (report.eddy ? ", eddy currents order " + std::to_string(report.eddy->order)
                   : ", no eddy-current correction (" + report.eddyNotAppliedReason + ")"));
  CorrectionResult result;
  result.reportJson = correctionReport(p, report, series);
  result.report = std::move(report);
  result.series = std::make_shared<const FlowSeries>(std::move(series));
  return result;
}

void writeCorrectionFiles(const CorrectionResult& result, const fs::path& dir,
                          const Progress& progress) {
  if (!result.report) throw std::logic_error("writeCorrectionFiles: the result was not computed");
  const auto& report = *result.report;
  io::ExportExtras extras;
  extras.frameArrays = [&](std::size_t f) {
    const auto& n = report.unwrap.wrapCount[f];
    return std::vector<io::VolumeArray>{{"wrap_count", {}, {}, {n[0], n[1], n[2]}}};
  };
  io::writeStudyFiles(*result.series, dir, progress, extras);
  if (report.eddy) writeStaticMask(dir / case_files::kStaticMask, *result.series, *report.eddy);
  writeTextFileAtomically(dir / case_files::kCorrection, io::jsonText(result.reportJson) + "\n");
}

std::string eddyNotAppliedWarning(const nlohmann::json& report) {
  const nlohmann::json eddy = report.value("eddy", nlohmann::json());
  if (!eddy.is_object() || eddy.value("applied", true) || !eddy.value("requested", false))
    return "";
  return "no eddy-current (background) correction was applied: " +
         eddy.value("reason", std::string("no reason given")) +
         " (correction.require_eddy_fit or --strict-eddy refuses such a study)";
}

CorrectionResult loadCorrection(const fs::path& entry) {
  CorrectionResult result;
  FlowSeries series = io::importExportedStudy(entry);
  std::ifstream report(entry / case_files::kCorrection);
  result.reportJson = nlohmann::json::parse(report);
  series.provenance.source = result.reportJson.value("input", std::string());
  result.series = std::make_shared<const FlowSeries>(std::move(series));
  return result;
}

}  // namespace flowlens::pipeline::detail
