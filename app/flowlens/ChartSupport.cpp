#include "ChartSupport.h"

#include <QPen>
#include <cmath>

namespace flowlens::workstation {

int nearestFrame(const std::vector<double>& triggerTimesMs, double timeMs) {
  std::size_t best = 0;
  for (std::size_t f = 1; f < triggerTimesMs.size(); ++f)
    if (std::abs(triggerTimesMs[f] - timeMs) < std::abs(triggerTimesMs[best] - timeMs)) best = f;
  return static_cast<int>(best);
}

void placeTimeMarker(QLineSeries& marker, const std::vector<double>& triggerTimesMs, int frame,
                     double low, double high) {
  marker.clear();
  if (frame < 0 || frame >= static_cast<int>(triggerTimesMs.size())) return;
  const double t = triggerTimesMs[static_cast<std::size_t>(frame)];
  marker.append(t, low);
  marker.append(t, high);
}

void setRoundRange(QValueAxis& axis, double low, double high) {
  axis.setRange(low, high > low ? high : low + 1.0);
  axis.applyNiceNumbers();
  axis.setLabelFormat("%g");
}

QLineSeries* newTimeMarker() {
  auto* marker = new QLineSeries;
  marker->setName("now");
  marker->setPen(QPen(Qt::darkGray, 1, Qt::DashLine));
  return marker;
}

}  // namespace flowlens::workstation
