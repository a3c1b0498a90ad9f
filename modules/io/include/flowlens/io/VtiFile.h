#pragma once
// VTK XML image data (.vti) files with FlowLens geometry: origin, spacing and direction in LPS mm.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "flowlens/core/Geometry.h"

namespace flowlens::io {

// One point-data array: 1 or 3 components given as separate planes (structure of arrays);
// written interleaved as VTK expects. Only one of the two spans kinds is used per array.
struct VolumeArray {
  std::string name;
  std::vector<std::span<const float>> floatComponents;
  std::span<const std::uint8_t> byteValues;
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
