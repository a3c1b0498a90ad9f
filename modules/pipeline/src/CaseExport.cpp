#include "flowlens/pipeline/CaseExport.h"

#include <stdexcept>

#include "Stages.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/FrameCollection.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtpFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/pipeline/CasePressure.h"
#include "flowlens/pipeline/CasePulseWave.h"
#include "flowlens/pipeline/CaseWallShear.h"
#include "flowlens/pipeline/PlaneFlow.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {
namespace {

nlohmann::json stageJson(const StageRun& run) {
  return {{"from_cache", run.fromCache}, {"seconds", run.seconds}, {"cache_key", run.key}};
}

// The files of a stage that has a cache entry, linked from it; false when the entry is gone.
bool linkFromCache(const std::optional<fs::path>& entry, const std::vector<std::string>& files,
                   const fs::path& dir) {
  if (!entry || !fs::is_directory(*entry)) return false;
  std::vector<std::string> present;
  for (const auto& f : files)
    if (fs::exists(*entry / f)) present.push_back(f);
  copyStageFiles(*entry, dir, present);
  return true;
}

// The stages a case runs with its parameters (up to its last stage), in order.
std::vector<ParameterStage> stagesRun(const CaseParameters& p) {
  switch (p.lastStage) {
    case LastStage::Correction:
      return {ParameterStage::Correction};
    case LastStage::Segmentation:
      return {ParameterStage::Correction, ParameterStage::Segmentation};
    case LastStage::All:
      break;
  }
  return {ParameterStage::Correction, ParameterStage::Segmentation, ParameterStage::Analysis};
}

// Traces as polylines with their time (ms), speed (cm/s) and seed per point.
void writeTraces(const std::vector<analysis::ParticleTrace>& traces, const fs::path& file) {
  const analysis::TracePolylines lines = analysis::tracePolylines(traces);
  io::writePolylinesVtp(
      file, lines.lines,
      {{"time_ms", lines.timesMs}, {"speed_cm_per_s", lines.speedsCmS}, {"seed", lines.seeds}});
}

// The planes' pathlines, and each frame's streamlines through their seeds; nothing without
// planes or with pathlines off.
void writePlaneTraces(const std::vector<analysis::ParticleTrace>& pathlines,
                      const std::vector<std::vector<analysis::ParticleTrace>>& streamlines,
                      const std::vector<double>& triggerTimesMs, const fs::path& dir) {
  if (pathlines.empty()) return;
  writeTraces(pathlines, dir / case_files::kPathlines);
  std::vector<io::PvdEntry> entries;
  for (std::size_t f = 0; f < streamlines.size(); ++f) {
    const std::string file = case_files::streamlineFrameFile(f);
    fs::create_directories((dir / file).parent_path());
    writeTraces(streamlines[f], dir / file);
    entries.push_back({triggerTimesMs[f], file});
  }
  io::writePvd(dir / case_files::kStreamlineSeries, entries);
}

// The wall's shear stress: a .vtp of the wall per frame with the vector (Pa, LPS) and its
// length, and vessel_surface.vtp again with TAWSS and OSI (a new file renamed over the one the
// segmentation wrote, which may be linked from the stage cache).
void writeWallShear(const analysis::WallShear& shear, const TriangleMesh& wall,
                    const std::vector<double>& triggerTimesMs, const fs::path& dir) {
  if (shear.perFramePa.empty()) return;
  std::vector<io::PvdEntry> entries;
  for (std::size_t f = 0; f < shear.perFramePa.size(); ++f) {
    io::MeshScalars vector{"wall_shear_stress_pa", {}, 3},
        length{"wall_shear_stress_magnitude_pa", {}};
    for (const auto& w : shear.perFramePa[f]) {
      vector.values.insert(vector.values.end(), {w[0], w[1], w[2]});
      length.values.push_back(w.norm());
    }
    const std::string file = case_files::wallShearFrameFile(f);
    fs::create_directories((dir / file).parent_path());
    io::writeVtp(dir / file, wall, {vector, length});
    entries.push_back({triggerTimesMs[f], file});
  }
  io::writePvd(dir / case_files::kWallShearSeries, entries);
  io::writeVtp(dir / case_files::kVesselSurface, wall,
               {{"time_averaged_wall_shear_stress_pa", shear.timeAveragedPa},
                {"oscillatory_shear_index", shear.oscillatoryShearIndex}});
}

void writePressure(const Case& c, const fs::path& dir, const Progress& progress) {
  const auto field = c.relativePressure(progress.part(0.0, 0.8));
  const FlowSeries& filtered = *c.analysis()->filtered;
  const auto reference = pressureReference(c.parameters(), filtered.geometry, *field);
  io::writeFrameCollection(
      dir, case_files::kPressureSeries, case_files::kPressureFrames, filtered.geometry,
      filtered.triggerTimesMs,
      [&](std::size_t f) {
        auto values = std::make_shared<const FloatVolume>(
            relativePressureMmHg(filtered.geometry, *field, reference, f));
        return std::vector<io::VolumeArray>{{"relative_pressure_mmHg", {*values}, {}, {}, values}};
      },
      progress.part(0.8, 1.0), "writing relative pressure");
}

}  // namespace

void writeStageFiles(const Case& c, ParameterStage stage, const fs::path& dir,
                     const Progress& progress) {
  progress.throwIfCancelled();
  const auto corrected = c.correction();
  switch (stage) {
    case ParameterStage::Correction:
      if (!linkFromCache(corrected->cacheEntry, detail::kCorrectionFiles, dir)) {
        if (!corrected->report)
          throw InputError(
              "the correction's files were removed from the stage cache after the case ran; run "
              "it again");
        detail::writeCorrectionFiles(*corrected, dir, progress);
      }
      return;
    case ParameterStage::Segmentation: {
      const auto vessel = c.segmentation();
      if (!linkFromCache(vessel->cacheEntry, detail::kSegmentationFiles, dir))
        detail::writeSegmentationFiles(*vessel, corrected->series->geometry, dir);
      return;
    }
    case ParameterStage::Analysis:
      detail::writeAnalysisFiles(*c.analysis(), c.parameters(), c.planeFlows(), dir,
                                 progress.part(0.0, 0.9));
      writePlaneTraces(c.planePathlines(progress.part(0.9, 0.92)),
                       planeStreamlines(c.parameters(), c.segmentation().get(), c.analysis().get(),
                                        progress.part(0.92, 0.94)),
                       c.analysis()->filtered->triggerTimesMs, dir);
      if (const auto lumen = lumenPathlines(c.parameters(), c.segmentation().get(),
                                            c.analysis().get(), progress.part(0.94, 0.95));
          !lumen.empty())
        writeTraces(lumen, dir / case_files::kLumenPathlines);
      writeWallShear(*c.wallShear(progress.part(0.95, 0.97)), c.segmentation()->surface,
                     c.analysis()->filtered->triggerTimesMs, dir);
      writePressure(c, dir, progress.part(0.97, 1.0));
      return;
  }
}

nlohmann::json writeCaseSummary(const Case& c, const fs::path& dir) {
  const CaseParameters& p = c.parameters();
  for (const auto stage : stagesRun(p))
    if (!c.upToDate(stage))
      throw std::logic_error("writeCaseSummary: the " + stageName(stage) + " stage is out of date");
  writeTextFileAtomically(dir / case_files::kParameters, toJson(p).dump(2) + "\n");
  nlohmann::json m = {
      {"format", "FlowLens case metrics"},
      {"input", fs::absolute(c.input()).string()},
      {"units",
       {{"velocity", "cm/s along patient L, P, S"},
        {criterionName(analysis::Criterion::Lambda2), criterionUnit(analysis::Criterion::Lambda2)},
        {criterionName(analysis::Criterion::ResidualVorticity),
         criterionUnit(analysis::Criterion::ResidualVorticity)},
        {"volume", "ml"},
        {"wall_shear_stress", "Pa"},
        {"pressure", "mmHg (relative)"},
        {"pulse_wave_velocity", "m/s"},
        {"kinetic_energy", "mJ"},
        {"time", "ms (trigger time), s (stage durations)"},
        {"positions", "LPS mm"}}}};
  const auto corrected = c.correction();
  m["stages"]["correction"] = stageJson(corrected->run);
  m["correction"] = {{"unwrap", corrected->reportJson.at("unwrap")},
                     {"eddy", corrected->reportJson.at("eddy")}};
  m["encoding_check"] = corrected->encoding.toJson();
  if (p.lastStage != LastStage::Correction) {
    const auto vessel = c.segmentation();
    m["stages"]["segmentation"] = stageJson(vessel->run);
    m["vessel"] = vessel->reportJson;
  }
  if (p.lastStage == LastStage::All) {
    const auto analysis = c.analysis();
    m.update(detail::analysisMetrics(*analysis, p, c.planeFlows()));
    m["pulse_wave_velocity"] = pulseWaveJson(casePulseWave(
        p, c.planeFlows(), corrected->series->geometry, c.segmentation()->segmentation.mask,
        corrected->series->triggerTimesMs, analysis->rrIntervalMs));
    if (const auto shear = c.wallShear(); !shear->perFramePa.empty())
      m["wall_shear_stress"] =
          wallShearJson(p, wallShearRegions(p, c.segmentation()->surface, *shear),
                        analysis->filtered->triggerTimesMs);
    m["relative_pressure"] =
        pressureJson(p, pressureReference(p, analysis->filtered->geometry, *c.relativePressure()),
                     pressureDrops(p, c.segmentation().get(), analysis.get()),
                     analysis->filtered->triggerTimesMs);
    m["stages"]["analysis"] = stageJson(analysis->run);
  }
  writeTextFileAtomically(dir / case_files::kMetrics, io::jsonText(m) + "\n");
  return m;
}

nlohmann::json exportCase(const Case& c, const fs::path& out, const Progress& progress) {
  StagedDirectory staged(out, {{c.input(), "input"}});
  for (const auto stage : stagesRun(c.parameters()))
    writeStageFiles(c, stage, staged.path(), progress);
  nlohmann::json metrics = writeCaseSummary(c, staged.path());
  progress.throwIfCancelled();
  staged.commit();
  return metrics;
}

}  // namespace flowlens::pipeline
