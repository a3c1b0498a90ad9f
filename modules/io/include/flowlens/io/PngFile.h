#pragma once
// 8-bit RGBA PNG images (row 0 at the top), through VTK's PNG reader and writer.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::io {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top
};

// The first 8 bytes of every PNG file.
inline const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

// The PNG file's bytes; std::logic_error on a size mismatch.
std::string encodePng(const PngImage& image);
// Writes atomically; throws InputError when it cannot, std::logic_error on a size mismatch.
void writePng(const std::filesystem::path& file, const PngImage& image);
// Reads any 8-bit PNG as RGBA (grey and RGB expanded, alpha 255 when absent); throws InputError.
PngImage readPng(const std::filesystem::path& file);

}  // namespace flowlens::io
