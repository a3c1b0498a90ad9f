// flowlens-cli process: import (DICOM or an exported study), correct phase wraps and eddy
// currents, and write the corrected study with the wrap counts, static mask, fitted background
// and a JSON report of what was corrected.

#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ImportOptionsFromArgs.h"
#include "ProgressLine.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/preprocess/CorrectionPipeline.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

FlowSeries loadStudy(const fs::path& input, const dicom::ImportOptions& options,
                     const Progress& progress) {
  if (fs::exists(input / "study.pvd")) {
    FlowSeries s = io::importExportedStudy(input);
    s.provenance.source = fs::absolute(input).string();
    return s;
  }
  return dicom::importFlowStudy(input, options, progress);
}

nlohmann::json reportJson(const preprocess::CorrectionOptions& options,
                          const preprocess::CorrectionReport& report, const FlowSeries& series) {
  const auto& u = options.unwrap;
  nlohmann::json j = {{"format", "FlowLens correction report"},
                      {"units", {{"velocity", "cm/s along patient L, P, S"}, {"time", "s"}}},
                      {"input", series.provenance.source},
                      {"order_of_stages", {"phase unwrapping", "eddy-current correction"}},
                      {"unwrap",
                       {{"method", preprocess::methodName(u.method)},
                        {"parameters",
                         {{"temporal_weight", u.temporalWeight},
                          {"temporal_jump_venc", u.temporalJumpVenc},
                          {"signal_fraction", u.signalFraction},
                          {"spatial_passes", u.spatialPasses}}},
                        {"signal_voxels", report.unwrap.signalVoxels},
                        {"changed_voxel_components_per_frame", report.unwrap.changedPerFrame},
                        {"seconds", report.unwrapSeconds}}}};
  if (report.eddy) {
    const auto& fit = *report.eddy;
    const auto& m = options.eddy->mask;
    nlohmann::json exponents = nlohmann::json::array();
    for (const auto& e : fit.exponents) exponents.push_back({e[0], e[1], e[2]});
    j["eddy"] = {
        {"order", fit.order},
        {"model", "v_b = sum_n c_n x^a y^b z^c, x = (p - centre) / half_extent per LPS axis"},
        {"normalisation",
         {{"centre_lps_mm",
           {fit.frame.centreLps[0], fit.frame.centreLps[1], fit.frame.centreLps[2]}},
          {"half_extent_mm",
           {fit.frame.halfExtentMm[0], fit.frame.halfExtentMm[1], fit.frame.halfExtentMm[2]}}}},
        {"exponents_abc", exponents},
        {"coefficients_cm_per_s",
         {{"L", fit.coefficientsCmS[0]},
          {"P", fit.coefficientsCmS[1]},
          {"S", fit.coefficientsCmS[2]}}},
        {"robust", options.eddy->robust},
        {"static_mask",
         {{"voxels", fit.staticVoxels},
          {"fraction_of_fov", fit.staticFraction},
          {"magnitude_fraction", m.magnitudeFraction},
          {"noise_factor", m.noiseFactor},
          {"std_fraction_of_venc", m.stdFraction},
          {"pcmra_fraction", m.pcmraFraction},
          {"flow_margin_voxels", m.flowMarginVoxels}}},
        {"residual_rms_cm_per_s",
         {{"L", fit.residualRmsCmS[0]},
          {"P", fit.residualRmsCmS[1]},
          {"S", fit.residualRmsCmS[2]}}},
        {"seconds", report.eddySeconds}};
  } else {
    j["eddy"] = nullptr;
  }
  return j;
}

}  // namespace

int runProcess(const std::vector<std::string>& argv) {
  auto valueOptions = kImportValueOptions;
  valueOptions.insert({"out", "unwrap", "eddy-order", "temporal-weight", "signal-fraction"});
  const CliArgs args(argv, valueOptions, {"quiet", "no-robust"});
  if (args.positional().size() != 1)
    throw UsageError("process needs one input (DICOM directory or imported study)");
  if (!args.has("out")) throw UsageError("process needs --out DIR");
  preprocess::CorrectionOptions options;
  try {
    options.unwrap.method = preprocess::parseUnwrapMethod(args.text("unwrap", "auto"));
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  options.unwrap.temporalWeight = args.number("temporal-weight", options.unwrap.temporalWeight);
  options.unwrap.signalFraction = args.number("signal-fraction", options.unwrap.signalFraction);
  const int order = args.integer("eddy-order", 1);
  if (order < -1 || order > 3) throw UsageError("--eddy-order must be -1 (none) or 0 to 3");
  if (order >= 0) {
    options.eddy = preprocess::EddyOptions{};
    options.eddy->order = order;
    options.eddy->robust = !args.has("no-robust");
  }
  const Progress progress = makeProgressLine(args.has("quiet"));
  FlowSeries series = loadStudy(args.positional()[0], importOptionsFromArgs(args), progress);
  const auto report = preprocess::correctStudy(series, options, progress);
  series.provenance.notes.push_back("corrected: unwrap " +
                                    preprocess::methodName(options.unwrap.method) +
                                    (report.eddy ? ", eddy currents order " + std::to_string(order)
                                                 : ", no eddy-current correction"));

  io::ExportExtras extras;
  extras.frameArrays = [&](std::size_t f) {
    const auto& n = report.unwrap.wrapCount[f];
    return std::vector<io::VolumeArray>{{"wrap_count", {}, {}, {n[0], n[1], n[2]}}};
  };
  extras.writeFiles = [&](const fs::path& dir) {
    if (report.eddy) {
      const auto& g = series.geometry;
      std::array<std::vector<float>, 3> background;
      for (auto& b : background) b.resize(g.voxelCount());
      for (int k = 0; k < g.size[2]; ++k) {
        for (int j = 0; j < g.size[1]; ++j) {
          for (int i = 0; i < g.size[0]; ++i) {
            const Eigen::Vector3d b =
                report.eddy->backgroundAt(g.lpsFromIjk(Eigen::Vector3d(i, j, k)));
            for (int c = 0; c < 3; ++c)
              background[c][g.linearIndex(i, j, k)] = static_cast<float>(b[c]);
          }
        }
      }
      io::writeVti(
          dir / "static_mask.vti", g,
          {{"static_mask", {}, report.eddy->staticMask, {}},
           {"background_velocity", {background[0], background[1], background[2]}, {}, {}}});
    }
    writeTextFileAtomically(dir / "correction.json",
                            reportJson(options, report, series).dump(2) + "\n");
  };
  io::exportStudy(series, args.text("out", ""), progress, extras);

  std::size_t changed = 0;
  for (std::size_t c : report.unwrap.changedPerFrame) changed += c;
  std::cout << "unwrap (" << preprocess::methodName(options.unwrap.method) << "): " << changed
            << " voxel components changed over " << series.frameCount() << " frames, "
            << report.unwrapSeconds << " s\n";
  if (report.eddy) {
    std::cout << "eddy currents (order " << order << "): static tissue "
              << 100.0 * report.eddy->staticFraction << " % of the field of view, residual RMS "
              << report.eddy->residualRmsCmS[0] << " / " << report.eddy->residualRmsCmS[1] << " / "
              << report.eddy->residualRmsCmS[2] << " cm/s (L/P/S), " << report.eddySeconds
              << " s\n";
  }
  std::cout << "corrected study: " << (fs::path(args.text("out", "")) / "study.pvd").string()
            << "\n";
  return 0;
}

}  // namespace flowlens::cli
