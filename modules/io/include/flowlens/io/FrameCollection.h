#pragma once
// A time series of volumes as ParaView reads it: NAME.pvd listing FOLDER/frame_NNN.vti, one file
// per frame with its trigger time (ms).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/io/VtiFile.h"

namespace flowlens::io {

// "FOLDER/frame_NNN.vti": one frame's file, relative to the .pvd.
std::string frameFile(const std::string& folder, std::size_t frame);

// Writes the frames (a few in parallel; `arraysOf(f)` is called from worker threads) and then
// the .pvd into `directory`, each file atomically. Reports `stage` progress and honours
// cancellation between batches.
void writeFrameCollection(const std::filesystem::path& directory, const std::string& pvdName,
                          const std::string& folder, const VolumeGeometry& geometry,
                          const std::vector<double>& triggerTimesMs,
                          const std::function<std::vector<VolumeArray>(std::size_t)>& arraysOf,
                          const Progress& progress, const std::string& stage);

}  // namespace flowlens::io
