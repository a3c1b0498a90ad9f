#include "flowlens/core/NumberText.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace flowlens {

std::string shortestNumberText(double value) {
  char text[40];
  // Whole numbers in full ("150", not "1.5e+02"), as far as a double holds them exactly.
  if (value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    const double back = std::strtod(text, nullptr);
    if (back == value || static_cast<float>(back) == static_cast<float>(value)) break;
  }
  return text;
}

}  // namespace flowlens
