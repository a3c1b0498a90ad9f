#pragma once
// Numbers for people: option defaults, ranges and messages.

#include <string>

namespace flowlens {

// The shortest text that reads back as the same number, or as the same float for a value that
// came from one ("0.05", not "0.0500000007"); whole numbers in full ("150", "1000000").
std::string shortestNumberText(double value);

}  // namespace flowlens
