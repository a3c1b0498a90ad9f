#include "ImageComparison.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "flowlens/io/PngFile.h"

namespace fs = std::filesystem;

namespace flowlens::render::test {

ImageDifference compareImages(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference out;
  if (a.width != b.width || a.height != b.height) return {1.0, 255.0};
  const std::size_t pixels = std::size_t(a.width) * a.height;
  std::size_t over = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.pixels[4 * i + c]) - int(b.pixels[4 * i + c])));
    over += d > 24;
    sum += d;
  }
  out.fractionOver = double(over) / double(pixels);
  out.meanDifference = sum / double(pixels);
  return out;
}

std::string checkAgainstBaseline(const std::string& name, const RgbaImage& produced) {
  const fs::path baseline = fs::path(FLOWLENS_RENDER_BASELINES) / (name + ".png");
  const io::PngImage png{produced.width, produced.height, produced.pixels};
  if (const char* update = std::getenv("FLOWLENS_UPDATE_BASELINES");
      update && std::string(update) == "1") {
    io::writePng(baseline, png);
    return "";
  }
  if (!fs::exists(baseline)) return "no baseline " + baseline.string();
  const auto stored = io::readPng(baseline);
  const RgbaImage expected{stored.width, stored.height, stored.rgba};
  const auto d = compareImages(produced, expected);
  if (d.matches()) return "";
  const fs::path failures(FLOWLENS_RENDER_FAILURES);
  fs::create_directories(failures);
  io::writePng(failures / (name + ".png"), png);
  io::PngImage diff{produced.width, produced.height, produced.pixels};
  if (stored.width == produced.width && stored.height == produced.height) {
    for (std::size_t i = 0; i < diff.rgba.size(); i += 4) {
      for (int c = 0; c < 3; ++c)
        diff.rgba[i + c] = static_cast<std::uint8_t>(
            std::min(255, 4 * std::abs(int(produced.pixels[i + c]) - int(stored.rgba[i + c]))));
      diff.rgba[i + 3] = 255;
    }
  }
  io::writePng(failures / (name + ".diff.png"), diff);
  std::ostringstream why;
  why << name << ": " << 100.0 * d.fractionOver
      << " % of pixels differ by more than 24 (limit 0.5 %),"
      << " mean difference " << d.meanDifference << " (limit 2); produced "
      << (failures / (name + ".png")).string() << ", difference "
      << (failures / (name + ".diff.png")).string();
  return why.str();
}

}  // namespace flowlens::render::test
