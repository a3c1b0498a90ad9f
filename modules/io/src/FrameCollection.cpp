#include "flowlens/io/FrameCollection.h"

#include <algorithm>
#include <cstdio>

#include "flowlens/core/ParallelFor.h"
#include "flowlens/io/PvdFile.h"

namespace fs = std::filesystem;

namespace flowlens::io {

std::string frameFile(const std::string& folder, std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%03zu.vti", frame);
  return folder + name;
}

void writeFrameCollection(const fs::path& directory, const std::string& pvdName,
                          const std::string& folder, const VolumeGeometry& geometry,
                          const std::vector<double>& times,
                          const std::function<std::vector<VolumeArray>(std::size_t)>& arraysOf,
                          const Progress& progress, const std::string& stage) {
  fs::create_directories(directory / folder);
  const std::size_t frames = times.size();
  std::vector<PvdEntry> entries(frames);
  for (std::size_t f = 0; f < frames; ++f) entries[f] = {times[f], frameFile(folder, f)};
  const std::size_t batch = 2 * defaultThreadCount();
  for (std::size_t begin = 0; begin < frames; begin += batch) {
    progress.throwIfCancelled();
    progress.report(stage, static_cast<double>(begin) / static_cast<double>(frames));
    parallelFor(begin, std::min(frames, begin + batch), [&](std::size_t f) {
      writeVti(directory / entries[f].relativeFile, geometry, arraysOf(f));
    });
  }
  writePvd(directory / pvdName, entries);
  progress.report(stage, 1.0);
}

}  // namespace flowlens::io
