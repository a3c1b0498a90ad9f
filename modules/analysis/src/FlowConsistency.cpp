#include "flowlens/analysis/FlowConsistency.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace flowlens::analysis {
namespace {

double volumeOf(const std::vector<PlaneVolume>& planes, const std::vector<std::string>& names,
                const std::string& check) {
  double sum = 0.0;
  for (const auto& name : names) {
    const auto it = std::find_if(planes.begin(), planes.end(),
                                 [&](const PlaneVolume& p) { return p.first == name; });
    if (it == planes.end())
      throw std::invalid_argument("consistency check '" + check + "' names plane '" + name +
                                  "', which is not among the measurement planes");
    sum += it->second;
  }
  return sum;
}

// Lower case without spaces: "Main pulmonary artery" -> "mainpulmonaryartery".
std::string folded(const std::string& name) {
  std::string out;
  for (unsigned char c : name)
    if (!std::isspace(c)) out += static_cast<char>(std::tolower(c));
  return out;
}

std::optional<double> volumeNamed(const std::vector<PlaneVolume>& planes,
                                  const std::vector<std::string>& exactly,
                                  const std::string& holding) {
  std::optional<double> found;
  for (const auto& [name, volume] : planes) {
    const std::string f = folded(name);
    if (std::find(exactly.begin(), exactly.end(), f) != exactly.end() ||
        f.find(holding) != std::string::npos) {
      if (found) return std::nullopt;  // two candidates: which one is meant is not said
      found = volume;
    }
  }
  return found;
}

}  // namespace

std::vector<ConsistencyResult> checkConsistency(const std::vector<PlaneVolume>& planes,
                                                const std::vector<ConsistencyCheck>& checks,
                                                double warningFraction) {
  std::vector<ConsistencyCheck> used = checks;
  if (used.empty() && planes.size() >= 2) {
    ConsistencyCheck first{"the first plane against the others", {planes.front().first}, {}};
    for (std::size_t i = 1; i < planes.size(); ++i) first.outlets.push_back(planes[i].first);
    used.push_back(first);
  }
  std::vector<ConsistencyResult> results;
  for (const auto& check : used) {
    ConsistencyResult r;
    r.check = check;
    r.inletMl = volumeOf(planes, check.inlets, check.name);
    r.outletsMl = volumeOf(planes, check.outlets, check.name);
    r.relativeBias = r.inletMl != 0.0 ? (r.outletsMl - r.inletMl) / std::abs(r.inletMl) : 0.0;
    r.flagged = std::abs(r.relativeBias) > warningFraction;
    results.push_back(r);
  }
  return results;
}

std::optional<double> qpQs(const std::vector<PlaneVolume>& planes) {
  const auto qp = volumeNamed(planes, {"qp", "mpa"}, "pulmonary");
  const auto qs = volumeNamed(planes, {"qs", "aao"}, "ascending");
  if (!qp || !qs || *qs == 0.0) return std::nullopt;
  return *qp / *qs;
}

}  // namespace flowlens::analysis
