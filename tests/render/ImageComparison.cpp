#include "ImageComparison.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "flowlens/io/ImageDifference.h"
#include "flowlens/io/PngFile.h"

namespace fs = std::filesystem;

namespace flowlens::render::test {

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
  const auto d = io::imageDifference(png, stored);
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
