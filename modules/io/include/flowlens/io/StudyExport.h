#pragma once
// Writes a FlowSeries as a ParaView-readable study: study.pvd listing frames/frame_NNN.vti (point
// arrays `velocity`, cm/s along LPS, and `magnitude`), and study.json with metadata and
// provenance. The directory appears complete or not at all (StagedDirectory).

#include <filesystem>
#include <functional>
#include <vector>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/core/Progress.h"
#include "flowlens/io/VtiFile.h"

namespace flowlens::io {

// The folder of an exported study's frames, beside study.pvd (frameFile names each).
inline constexpr const char* kStudyFramesFolder = "frames";
inline constexpr const char* kStudySeriesFile = "study.pvd";  // the frames, for ParaView
inline constexpr const char* kStudyJsonFile = "study.json";   // the metadata (StudyJson.h)

// What a stage adds to an exported study: more point arrays per frame, and more files written
// into the (staging) directory before it is committed.
struct ExportExtras {
  std::function<std::vector<VolumeArray>(std::size_t frame)> frameArrays;
  std::function<void(const std::filesystem::path& directory)> writeFiles;
};

// `protectedPaths` (the input, ...) must not overlap the output (checkResultDirectory).
void exportStudy(const FlowSeries& series, const std::filesystem::path& outputDirectory,
                 const Progress& progress = {}, const ExportExtras& extras = {},
                 const std::vector<ProtectedPath>& protectedPaths = {});
// The same files written into an existing directory (the caller stages it).
void writeStudyFiles(const FlowSeries& series, const std::filesystem::path& directory,
                     const Progress& progress = {}, const ExportExtras& extras = {});

// Reads a study written by exportStudy back into memory (pixel data and geometry; metadata is
// in study.json). Throws InputError naming the file at fault.
FlowSeries importExportedStudy(const std::filesystem::path& directory);

}  // namespace flowlens::io
