#pragma once
// What the slice and cross-section views draw alike: the diverging colour map, the scale bar's
// length and the patient direction opposite a letter.

#include <QColor>
#include <QString>
#include <string>

namespace flowlens::workstation {

// Blue (negative) - white - red (positive), t in [-1, 1] (clamped).
QRgb divergingColour(double t);
// A round length for the scale bar, about a fifth of `widthMm`.
double scaleBarMm(double widthMm);
// The patient direction opposite a letter's ("S" -> "I"; "AS" -> "PI").
QString oppositeDirection(const std::string& letters);

}  // namespace flowlens::workstation
