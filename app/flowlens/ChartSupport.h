#pragma once
// What the workstation's charts share: the frame a hovered time stands for, and the dashed
// marker at the current time.

#include <QLineSeries>
#include <vector>

namespace flowlens::workstation {

// The frame whose trigger time is nearest to `timeMs` (0 for no frames).
int nearestFrame(const std::vector<double>& triggerTimesMs, double timeMs);

// A vertical dashed line from `low` to `high` at frame `frame`'s time (cleared when out of range).
void placeTimeMarker(QLineSeries& marker, const std::vector<double>& triggerTimesMs, int frame,
                     double low, double high);

QLineSeries* newTimeMarker();

}  // namespace flowlens::workstation
