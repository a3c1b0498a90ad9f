#pragma once
// VTK XML image data (.vti) files with FlowLens geometry: origin, spacing and direction in LPS mm.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "flowlens/core/Geometry.h"

namespace flowlens::io {

// One point-data array, given as separate planes per component (structure of arrays) and
// written interleaved as VTK expects. Exactly one of the three kinds is filled per array.
struct VolumeArray {
  std::string name;
  std::vector<std::span<const float>> floatComponents = {};
  std::span<const std::uint8_t> byteValues = {};                  // one component
  std::vector<std::span<const std::int8_t>> int8Components = {};  // small signed counts
  std::shared_ptr<const void> owner = {};  // keeps the spans' data alive, when they own it
};

// Writes a .vti atomically (temporary name, then rename). Throws InputError when it cannot.
void writeVti(const std::filesystem::path& file, const VolumeGeometry& geometry,
              const std::vector<VolumeArray>& arrays);

// A .vti read back: geometry and every point-data array as float planes.
struct VtiContents {
  VolumeGeometry geometry;
  std::vector<std::string> names;
  std::vector<std::vector<std::vector<float>>> arrays;  // [array][component][voxel]
  const std::vector<std::vector<float>>& array(const std::string& name) const;
};

// Reads a .vti; throws InputError naming the file when it cannot.
VtiContents readVti(const std::filesystem::path& file);

}  // namespace flowlens::io
