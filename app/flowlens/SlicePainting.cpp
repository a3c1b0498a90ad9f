#include "SlicePainting.h"

#include <algorithm>
#include <cmath>

namespace flowlens::workstation {

QRgb divergingColour(double t) {
  t = std::clamp(t, -1.0, 1.0);
  const int fade = static_cast<int>(std::lround(255.0 * (1.0 - std::abs(t))));
  return t < 0 ? qRgb(fade, fade, 255) : qRgb(255, fade, fade);
}

double scaleBarMm(double widthMm) {
  for (double mm : {100.0, 50.0, 20.0, 10.0, 5.0, 2.0})
    if (mm <= widthMm / 4.0) return mm;
  return 1.0;
}

QString oppositeDirection(const std::string& letters) {
  const std::string pairs = "SIAPLR";
  QString opposite;
  for (const char letter : letters) {
    const auto i = pairs.find(letter);
    if (i == std::string::npos) return {};
    opposite += pairs[i ^ 1];
  }
  return opposite;
}

}  // namespace flowlens::workstation
