#include "flowlens/io/StudyExport.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/io/FrameCollection.h"
#include "flowlens/io/PvdFile.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"

namespace fs = std::filesystem;

namespace flowlens::io {

void writeStudyFiles(const FlowSeries& series, const fs::path& directory, const Progress& progress,
                     const ExportExtras& extras) {
  series.checkConsistent();
  writeFrameCollection(
      directory, kStudySeriesFile, kStudyFramesFolder, series.geometry, series.triggerTimesMs,
      [&](std::size_t f) {
        const auto& v = series.velocityCmS[f];
        std::vector<VolumeArray> arrays = {{"velocity", {v[0], v[1], v[2]}, {}, {}},
                                           {"magnitude", {series.magnitude[f]}, {}, {}}};
        if (extras.frameArrays) {
          for (auto& a : extras.frameArrays(f)) arrays.push_back(std::move(a));
        }
        return arrays;
      },
      progress, "writing frames");
  writeTextFileAtomically(directory / kStudyJsonFile, jsonText(studyToJson(series)) + "\n");
  if (extras.writeFiles) extras.writeFiles(directory);
}

void exportStudy(const FlowSeries& series, const fs::path& outputDirectory,
                 const Progress& progress, const ExportExtras& extras,
                 const std::vector<ProtectedPath>& protectedPaths) {
  series.checkConsistent();
  StagedDirectory out(outputDirectory, protectedPaths);
  writeStudyFiles(series, out.path(), progress, extras);
  out.commit();
}

FlowSeries importExportedStudy(const fs::path& directory) {
  const auto entries = readPvd(directory / kStudySeriesFile);
  if (entries.empty()) {
    throw InputError("no frames listed in " + (directory / kStudySeriesFile).string());
  }
  FlowSeries s;
  {
    const VtiContents first = readVti(directory / entries[0].relativeFile);
    s.allocate(first.geometry, entries.size(), false);
  }
  // Frames are independent files: read them in parallel (one VTK reader per frame).
  parallelFor(0, entries.size(), [&](std::size_t f) {
    VtiContents vti = readVti(directory / entries[f].relativeFile);
    const auto& velocity = vti.array("velocity");
    if (vti.geometry.size != s.geometry.size || velocity.size() != 3 ||
        velocity[0].size() != s.geometry.voxelCount()) {
      throw InputError("velocity in " + entries[f].relativeFile + " does not match frame 0");
    }
    for (int c = 0; c < 3; ++c)
      std::copy(velocity[c].begin(), velocity[c].end(), s.velocityCmS[f][c].begin());
    const auto& magnitude = vti.array("magnitude").at(0);
    if (magnitude.size() != s.geometry.voxelCount())
      throw InputError("magnitude in " + entries[f].relativeFile + " does not match frame 0");
    std::copy(magnitude.begin(), magnitude.end(), s.magnitude[f].begin());
    s.triggerTimesMs[f] = entries[f].time;
  });
  std::ifstream json(directory / kStudyJsonFile);
  if (json) {
    const auto j = nlohmann::json::parse(json);
    for (int e = 0; e < 3; ++e) {
      const auto& axis = j.at("encoding").at(e);
      s.encoding[e].vencCmS = axis.at("venc_cm_per_s").get<double>();
      for (int c = 0; c < 3; ++c) s.encoding[e].directionLps[c] = axis.at("direction_lps").at(c);
    }
  }
  return s;
}

}  // namespace flowlens::io
