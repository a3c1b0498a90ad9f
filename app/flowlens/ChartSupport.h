#pragma once
// What the workstation's charts share: the frame a hovered time stands for, and the dashed
// marker at the current time.

#include <QLineSeries>
#include <QValueAxis>
#include <vector>

namespace flowlens::workstation {

// The frame whose trigger time is nearest to `timeMs` (0 for no frames).
int nearestFrame(const std::vector<double>& triggerTimesMs, double timeMs);

// A vertical dashed line from `low` to `high` at frame `frame`'s time (cleared when out of range).
void placeTimeMarker(QLineSeries& marker, const std::vector<double>& triggerTimesMs, int frame,
                     double low, double high);

QLineSeries* newTimeMarker();

// The axis over at least [low, high], widened to round ends with round ticks (1, 2 or 5 times a
// power of ten apart) that read without needless decimals (125, not 125.0).
void setRoundRange(QValueAxis& axis, double low, double high);

}  // namespace flowlens::workstation
