#include "flowlens/pipeline/CaseFiles.h"

#include <cstdio>
#include <fstream>
#include <map>

#include "flowlens/analysis/Criterion.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/VtpFile.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {

std::string case_files::vortexSeries(const std::string& stem) {
  return "vortices_" + stem + ".pvd";
}

namespace {
std::string frameNumber(std::size_t frame) {
  char number[16];
  std::snprintf(number, sizeof number, "%03zu", frame);
  return number;
}
}  // namespace

std::string case_files::vortexFrameFile(const std::string& stem, std::size_t frame) {
  return "vortices/" + stem + "_frame_" + frameNumber(frame) + ".vtp";
}

std::string case_files::streamlineFrameFile(std::size_t frame) {
  return "streamlines/streamlines_" + frameNumber(frame) + ".vtp";
}

std::string case_files::wallShearFrameFile(std::size_t frame) {
  return "wall_shear_stress/frame_" + frameNumber(frame) + ".vtp";
}

std::size_t frameOfLargestVortex(const std::vector<double>& volume) {
  std::size_t best = 0;
  for (std::size_t f = 0; f < volume.size(); ++f)
    if (volume[f] > volume[best]) best = f;
  return best;
}

std::vector<TrackSurface> surfacesByTrack(const TriangleMesh& mesh,
                                          const std::vector<float>* trackPerPoint) {
  std::map<int, TriangleMesh> byTrack;
  for (const auto& t : mesh.triangles) {
    const int id = trackPerPoint ? static_cast<int>((*trackPerPoint)[t[0]]) : 1;
    auto& m = byTrack[id];
    if (m.pointsLps.empty()) {
      m.pointsLps = mesh.pointsLps;  // shared points; unused ones are harmless
      m.normals = mesh.normals;
    }
    m.triangles.push_back(t);
  }
  std::vector<TrackSurface> out;
  for (auto& [id, m] : byTrack) out.push_back({id, std::move(m)});
  return out;
}

bool ProcessedCase::isCase(const fs::path& dir) {
  return fs::is_directory(dir) && fs::exists(dir / case_files::kVesselSurface);
}

ProcessedCase::ProcessedCase(fs::path dir)
    : dir_(std::move(dir)), metrics_(nlohmann::json::object()) {
  std::ifstream in(dir_ / case_files::kMetrics);
  if (!in) return;
  auto m = nlohmann::json::parse(in, nullptr, false);
  if (!m.is_discarded() && m.is_object()) metrics_ = std::move(m);
}

std::vector<double> ProcessedCase::triggerTimesMs() const {
  std::vector<double> out;
  for (const auto& entry : io::readPvd(dir_ / case_files::kAnalysisSeries))
    out.push_back(entry.time);
  return out;
}

double ProcessedCase::rrIntervalMs() const {
  const nlohmann::json::json_pointer at("/flow/rr_interval_ms");
  if (!metrics_.contains(at) || !metrics_[at].is_number())
    throw InputError((dir_ / case_files::kMetrics).string() + ": no flow.rr_interval_ms");
  return metrics_[at].get<double>();
}

std::string ProcessedCase::primaryCriterion() const {
  const auto v = metrics_.find("vortices");
  if (v != metrics_.end() && v->contains("primary_criterion") &&
      (*v)["primary_criterion"].is_string())
    return (*v)["primary_criterion"].get<std::string>();
  return analysis::criterionName(analysis::kPrimaryCriterion);
}

bool ProcessedCase::hasVortexSurfaces(const std::string& criterion) const {
  return fs::exists(dir_ / case_files::vortexSeries(criterion));
}

std::size_t ProcessedCase::frameOfLargestVortex(const std::string& criterion) const {
  const auto v = metrics_.find("vortices");
  if (v == metrics_.end() || !v->contains(criterion)) return 0;
  const auto& volume = (*v)[criterion].value("vortex_volume_ml_per_frame", nlohmann::json::array());
  std::vector<double> ml;
  for (const auto& x : volume) ml.push_back(x.is_number() ? x.get<double>() : 0.0);
  return pipeline::frameOfLargestVortex(ml);
}

TriangleMesh ProcessedCase::vesselSurface() const {
  return io::readVtp(dir_ / case_files::kVesselSurface).mesh;
}

namespace {

// The point array `name` of a .vtp's contents with `components` values a point; InputError
// naming the file without it.
const std::vector<float>& pointArray(const io::VtpContents& vtp, const std::string& name,
                                     int components, const fs::path& file) {
  for (const auto& s : vtp.pointScalars)
    if (s.name == name && s.components == components) return s.values;
  throw InputError(file.string() + ": has no point array " + name);
}

}  // namespace

analysis::WallShear ProcessedCase::wallShear() const {
  analysis::WallShear out;
  if (!fs::exists(dir_ / case_files::kWallShearSeries)) return out;
  const fs::path surfaceFile = dir_ / case_files::kVesselSurface;
  const auto surface = io::readVtp(surfaceFile);
  const auto& tawss = pointArray(surface, "time_averaged_wall_shear_stress_pa", 1, surfaceFile);
  const auto& osi = pointArray(surface, "oscillatory_shear_index", 1, surfaceFile);
  out.timeAveragedPa = tawss;
  out.oscillatoryShearIndex = osi;
  for (const auto& entry : io::readPvd(dir_ / case_files::kWallShearSeries)) {
    const fs::path file = dir_ / entry.relativeFile;
    const auto frame = io::readVtp(file);
    const auto& values = pointArray(frame, "wall_shear_stress_pa", 3, file);
    if (frame.mesh.pointsLps.size() != surface.mesh.pointsLps.size())
      throw InputError(file.string() + ": its wall has " +
                       std::to_string(frame.mesh.pointsLps.size()) + " points, " +
                       surfaceFile.string() + " " + std::to_string(surface.mesh.pointsLps.size()));
    auto& perVertex = out.perFramePa.emplace_back();
    for (std::size_t v = 0; v < frame.mesh.pointsLps.size(); ++v)
      perVertex.emplace_back(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
  }
  return out;
}

ProcessedCase::FrameSurfaces ProcessedCase::vortexSurfaces(const std::string& criterion,
                                                           std::size_t frame) const {
  const auto entries = io::readPvd(dir_ / case_files::vortexSeries(criterion));
  if (frame >= entries.size())
    throw InputError(dir_.string() + ": frame " + std::to_string(frame) + " does not exist (the " +
                     criterion + " series has " + std::to_string(entries.size()) + " frames)");
  const auto vtp = io::readVtp(dir_ / entries[frame].relativeFile);
  const std::vector<float>* track = nullptr;
  for (const auto& s : vtp.pointScalars)
    if (s.name == "track") track = &s.values;
  return {entries.size(), entries[frame].time, surfacesByTrack(vtp.mesh, track)};
}

}  // namespace flowlens::pipeline
