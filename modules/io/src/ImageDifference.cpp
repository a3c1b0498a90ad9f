#include "flowlens/io/ImageDifference.h"

#include <algorithm>
#include <cstdlib>

namespace flowlens::io {

ImageDifference imageDifference(const PngImage& a, const PngImage& b) {
  if (a.width != b.width || a.height != b.height) return {1.0, 255.0};
  const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
  std::size_t over = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c])));
    over += d > ImageDifference::kPixelThreshold;
    sum += d;
  }
  return {pixels ? double(over) / double(pixels) : 0.0, pixels ? sum / double(pixels) : 0.0};
}

}  // namespace flowlens::io
