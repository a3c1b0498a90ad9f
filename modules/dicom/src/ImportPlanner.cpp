// Lays scanned PC-MRI images out on the 4D grid and reports everything that does not fit.

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "flowlens/core/Error.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::dicom {
namespace {

// Two decimals, or the exponent form for values no real image has (1e308 would be 300 digits).
std::string mm(double v) {
  std::ostringstream s;
  if (std::abs(v) < 1e7) {
    s.setf(std::ios::fixed);
    s.precision(2);
  }
  s << v;
  return s.str();
}

std::string vecText(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

// Collects every problem so one run reports them all; throws at the end.
class Problems {
 public:
  void add(std::string line) {
    if (seen_.insert(line).second) lines_.push_back(std::move(line));
  }
  void throwIfAny(const std::string& heading) const {
    if (lines_.empty()) return;
    std::string message = heading;
    constexpr std::size_t kMaxLines = 25;
    for (std::size_t i = 0; i < lines_.size() && i < kMaxLines; ++i)
      message += "\n  - " + lines_[i];
    if (lines_.size() > kMaxLines) {
      message += "\n  ... and " + std::to_string(lines_.size() - kMaxLines) + " more";
    }
    throw InputError(message);
  }

 private:
  std::vector<std::string> lines_;
  std::set<std::string> seen_;
};

// No MR pixel is a decimetre wide, and no scanner bore puts a slice a kilometre from isocentre.
constexpr double kMaxPixelSpacingMm = 100.0;
constexpr double kMaxPositionMm = 1e6;

// Why an image's geometry cannot be that of a real acquisition ("" when it can).
std::string implausibleGeometry(const ImageRecord& r) {
  if (!(r.rowSpacingMm > 0 && r.columnSpacingMm > 0 && r.rowSpacingMm <= kMaxPixelSpacingMm &&
        r.columnSpacingMm <= kMaxPixelSpacingMm))
    return "PixelSpacing (0028,0030) " + mm(r.rowSpacingMm) + "\\" + mm(r.columnSpacingMm) +
           " mm is not a plausible spacing (above 0, at most " + mm(kMaxPixelSpacingMm) + " mm)";
  if (!r.positionLps.allFinite() || r.positionLps.cwiseAbs().maxCoeff() > kMaxPositionMm)
    return "ImagePositionPatient (0020,0032) " + vecText(r.positionLps) +
           " is not a plausible position";
  if (!r.rowDirection.allFinite() || !r.columnDirection.allFinite() ||
      std::abs(r.rowDirection.dot(r.columnDirection)) > 1e-3)
    return "ImageOrientationPatient " + vecText(r.rowDirection) + vecText(r.columnDirection) +
           " does not give two perpendicular unit directions";
  return "";
}

// Refuses the study when any of the images has an implausible geometry, naming the files.
void requirePlausibleGeometry(const ScanResult& scan, const std::vector<std::size_t>& images) {
  Problems problems;
  for (std::size_t i : images)
    if (const std::string bad = implausibleGeometry(scan.images[i]); !bad.empty())
      problems.add(scan.images[i].file.string() + ": " + bad);
  problems.throwIfAny("implausible image geometry in " + scan.root.string() + ":");
}

// What differs between the in-plane geometry of two images ("" when they agree).
std::string geometryDifference(const ImageRecord& a, const ImageRecord& b) {
  if (a.rows != b.rows || a.columns != b.columns) {
    return "matrix " + std::to_string(a.columns) + "x" + std::to_string(a.rows) + " vs " +
           std::to_string(b.columns) + "x" + std::to_string(b.rows);
  }
  if (std::abs(a.rowSpacingMm - b.rowSpacingMm) > 1e-4 ||
      std::abs(a.columnSpacingMm - b.columnSpacingMm) > 1e-4) {
    return "PixelSpacing " + mm(a.rowSpacingMm) + "\\" + mm(a.columnSpacingMm) + " vs " +
           mm(b.rowSpacingMm) + "\\" + mm(b.columnSpacingMm) + " mm";
  }
  if ((a.rowDirection - b.rowDirection).norm() > 1e-4 ||
      (a.columnDirection - b.columnDirection).norm() > 1e-4) {
    return "ImageOrientationPatient " + vecText(a.rowDirection) + vecText(a.columnDirection) +
           " vs " + vecText(b.rowDirection) + vecText(b.columnDirection);
  }
  return "";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Orders three encoding directions so that the first is closest to L, the second to P, the
// third to S (greedy on the largest component).
std::vector<std::size_t> orderLikeLps(const std::vector<Eigen::Vector3d>& dirs) {
  std::vector<std::size_t> order;
  std::vector<bool> used(dirs.size(), false);
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t best = 0;
    double bestValue = -1.0;
    for (std::size_t d = 0; d < dirs.size(); ++d) {
      if (!used[d] && std::abs(dirs[d][axis]) > bestValue) {
        bestValue = std::abs(dirs[d][axis]);
        best = d;
      }
    }
    used[best] = true;
    order.push_back(best);
  }
  return order;
}

struct Component {
  std::vector<std::size_t> images;
  std::set<std::size_t> series;
};

// The magnitude series among `candidates` (all match the velocity geometry): the one the user
// named, else the only one, else the one of the velocity series' own acquisition (the velocity
// series itself, then the same AcquisitionNumber and SeriesTime, then either), else the one with
// as many images as a velocity component. Refuses, listing the candidates, when that leaves
// more than one. The choice is noted when there was one to make.
std::size_t chooseMagnitudeSeries(const ScanResult& scan,
                                  const std::vector<std::size_t>& candidates,
                                  std::map<std::size_t, std::vector<std::size_t>>& imagesBySeries,
                                  const Component& velocity, const ImportOptions& options,
                                  std::vector<std::string>& notes) {
  auto label = [&](std::size_t s) {
    const auto& x = scan.series[s];
    return x.label() + " (AcquisitionNumber '" + x.acquisitionNumber + "', SeriesTime '" +
           x.seriesTime + "', " + std::to_string(imagesBySeries[s].size()) + " images)";
  };
  if (options.magnitudeSeriesNumber != 0) {
    for (std::size_t s : candidates)
      if (scan.series[s].seriesNumber == options.magnitudeSeriesNumber) {
        notes.push_back("magnitude from " + scan.series[s].label() +
                        ", as asked (--magnitude-series)");
        return s;
      }
    std::string message = "--magnitude-series " + std::to_string(options.magnitudeSeriesNumber) +
                          " is not a magnitude series that fits the velocity series; candidates:";
    for (std::size_t s : candidates) message += "\n  - " + label(s);
    throw InputError(message);
  }
  if (candidates.size() <= 1) return candidates.empty() ? 0 : candidates[0];
  const SeriesSummary& v = scan.series[*velocity.series.begin()];
  using Rule = std::pair<const char*, std::function<bool(std::size_t)>>;
  const std::vector<Rule> rules = {
      {"it is the velocity series itself",
       [&](std::size_t m) { return scan.series[m].seriesInstanceUid == v.seriesInstanceUid; }},
      {"same AcquisitionNumber and SeriesTime as the velocity series",
       [&](std::size_t m) {
         return scan.series[m].acquisitionNumber == v.acquisitionNumber &&
                scan.series[m].seriesTime == v.seriesTime;
       }},
      {"same SeriesTime as the velocity series",
       [&](std::size_t m) {
         return !v.seriesTime.empty() && scan.series[m].seriesTime == v.seriesTime;
       }},
      {"same AcquisitionNumber as the velocity series",
       [&](std::size_t m) {
         return !v.acquisitionNumber.empty() &&
                scan.series[m].acquisitionNumber == v.acquisitionNumber;
       }},
      {"as many images as one velocity component",
       [&](std::size_t m) { return imagesBySeries[m].size() == velocity.images.size(); }},
  };
  for (const auto& [why, fits] : rules) {
    std::vector<std::size_t> chosen;
    for (std::size_t c : candidates)
      if (fits(c)) chosen.push_back(c);
    if (chosen.size() != 1) continue;
    std::string note = "magnitude from " + scan.series[chosen[0]].label() + " (" + why +
                       "); also fitting, not used:";
    for (std::size_t c : candidates)
      if (c != chosen[0]) note += " " + scan.series[c].label() + ";";
    note.pop_back();
    notes.push_back(note + " (choose another with --magnitude-series N)");
    return chosen[0];
  }
  std::string message =
      "several magnitude series fit the velocity series and nothing tells which belongs to it; "
      "choose one with --magnitude-series N (its series number):";
  for (std::size_t s : candidates) message += "\n  - " + label(s);
  throw InputError(message);
}

// The plan; InputError with every problem found when the study cannot be assembled.
ImportPlan assemblePlan(ScanResult& scan, const ImportOptions& options) {
  const auto seriesLabel = [&](std::size_t image) {
    return scan.series[scan.images[image].seriesIndex].label();
  };
  // 1. The study: the one holding velocity images (or the one asked for).
  std::set<std::string> studies;
  for (const auto& r : scan.images) {
    const auto& study = scan.series[r.seriesIndex].studyInstanceUid;
    if (r.role == ImageRole::Velocity &&
        (options.studyInstanceUid.empty() || study == options.studyInstanceUid)) {
      studies.insert(study);
    }
  }
  if (studies.empty()) {
    std::string message = "no phase-contrast velocity images found in " + scan.root.string();
    if (!options.studyInstanceUid.empty()) message += " for study " + options.studyInstanceUid;
    for (const auto& s : scan.series) {
      if (!s.ignoredReason.empty())
        message += "\n  - ignored " + s.label() + ": " + s.ignoredReason;
    }
    for (const auto& w : scan.warnings) message += "\n  - " + w;
    throw InputError(message);
  }
  if (studies.size() > 1) {
    std::string message =
        "several PC-MRI studies in " + scan.root.string() + "; choose one with --study:";
    for (const auto& s : studies) message += "\n  - " + s;
    throw InputError(message);
  }
  const std::string studyUid = *studies.begin();

  // 2. Velocity images by encoding direction.
  Problems problems;
  std::vector<Eigen::Vector3d> directions;
  std::vector<Component> velocity;
  std::map<std::size_t, std::vector<std::size_t>> magnitudeBySeries;
  for (std::size_t i = 0; i < scan.images.size(); ++i) {
    const ImageRecord& r = scan.images[i];
    if (scan.series[r.seriesIndex].studyInstanceUid != studyUid) continue;
    if (r.role == ImageRole::Magnitude) {
      magnitudeBySeries[r.seriesIndex].push_back(i);
      continue;
    }
    std::size_t d = 0;
    while (d < directions.size() && (directions[d] - r.encodingDirectionLps).norm() > 1e-3) ++d;
    if (d == directions.size()) {
      directions.push_back(r.encodingDirectionLps);
      velocity.emplace_back();
    }
    velocity[d].images.push_back(i);
    velocity[d].series.insert(r.seriesIndex);
  }
  if (directions.size() != 3) {
    std::string message = "expected 3 velocity-encoding directions in study " + studyUid +
                          ", found " + std::to_string(directions.size()) + ":";
    bool collision = false;
    for (std::size_t d = 0; d < directions.size(); ++d) {
      // Every series on the direction, with the code its headers name it by.
      std::map<std::size_t, std::set<std::string>> codes;
      for (const std::size_t i : velocity[d].images)
        codes[scan.images[i].seriesIndex].insert(scan.images[i].encodingLabel);
      message += "\n  - " + vecText(directions[d]) + " in " +
                 (codes.size() > 1 ? std::to_string(codes.size()) + " series: " : "");
      bool first = true;
      for (const auto& [series, labels] : codes) {
        std::string named;
        for (const auto& l : labels) named += (named.empty() ? "" : ", ") + l;
        message += (first ? "" : "; ") + scan.series[series].label() + " (code " +
                   (named.empty() ? std::string("none") : named) + ")";
        first = false;
      }
      collision = collision || codes.size() > 1;
    }
    if (collision)
      message +=
          "\n  series that share a direction collide: move the series that does not belong out "
          "of the folder, or correct the axis mapping with --permute / --flip";
    // The series that would have been the missing component are usually among these.
    for (const auto& series : scan.series)
      if (series.studyInstanceUid == studyUid && series.imageCount == 0 &&
          !series.ignoredReason.empty())
        message += "\n  - not used: " + series.label() + ": " + series.ignoredReason;
    throw InputError(message);
  }
  const Eigen::Matrix3d encodingMatrix = [&] {
    Eigen::Matrix3d m;
    for (int d = 0; d < 3; ++d) m.row(d) = directions[d].transpose();
    return m;
  }();
  if (std::abs(encodingMatrix.determinant()) < 0.1) {
    throw InputError("the three velocity-encoding directions are not independent");
  }
  const auto order = orderLikeLps(directions);

  // 3. In-plane geometry must be plausible and agree across the velocity series.
  for (const auto& component : velocity) requirePlausibleGeometry(scan, component.images);
  const std::size_t referenceImage = velocity[order[0]].images[0];
  const ImageRecord& ref = scan.images[referenceImage];
  for (const auto& component : velocity) {
    for (std::size_t i : component.images) {
      const std::string diff = geometryDifference(ref, scan.images[i]);
      if (!diff.empty()) {
        problems.add("inconsistent geometry between " + seriesLabel(referenceImage) + " and " +
                     seriesLabel(i) + ": " + diff + " (e.g. " + scan.images[i].file.string() + ")");
      }
    }
  }
  problems.throwIfAny("cannot assemble the 4D flow study from " + scan.root.string() + ":");

  // 4. The magnitude series: one whose geometry matches the velocity series.
  ImportPlan plan;
  std::vector<std::size_t> matching;
  for (const auto& [series, images] : magnitudeBySeries) {
    const std::string diff = geometryDifference(ref, scan.images[images[0]]);
    if (diff.empty()) {
      matching.push_back(series);
    } else {
      scan.series[series].ignoredReason =
          "magnitude images whose geometry differs from the "
          "velocity series (" +
          diff + ")";
      plan.notes.push_back("not used: " + scan.series[series].label() + ": " +
                           scan.series[series].ignoredReason);
    }
  }
  const std::size_t chosen = chooseMagnitudeSeries(scan, matching, magnitudeBySeries,
                                                   velocity[order[0]], options, plan.notes);
  if (matching.empty()) {
    throw InputError("no magnitude series matches the geometry of " + seriesLabel(referenceImage) +
                     " in " + scan.root.string());
  }
  matching = {chosen};
  std::array<Component, 4> components;
  components[0].images = magnitudeBySeries[matching[0]];
  requirePlausibleGeometry(scan, components[0].images);
  components[0].series = {matching[0]};
  for (int e = 0; e < 3; ++e) components[e + 1] = velocity[order[e]];

  // 5. Slices: positions along the slice normal, uniformly spaced, aligned in-plane.
  const Eigen::Vector3d normal = ref.rowDirection.cross(ref.columnDirection).normalized();
  std::vector<double> positions;
  for (const auto& c : components) {
    for (std::size_t i : c.images) positions.push_back(scan.images[i].positionLps.dot(normal));
  }
  std::sort(positions.begin(), positions.end());
  std::vector<double> slices;
  const double clusterTolerance = 0.01 * std::min(ref.rowSpacingMm, ref.columnSpacingMm);
  for (double p : positions) {
    if (slices.empty() || p - slices.back() > clusterTolerance) slices.push_back(p);
  }
  std::vector<double> gaps;
  for (std::size_t k = 1; k < slices.size(); ++k) gaps.push_back(slices[k] - slices[k - 1]);
  const double sliceSpacing = gaps.empty() ? ref.rowSpacingMm : median(gaps);
  if (ref.spacingBetweenSlicesMm && !gaps.empty() &&
      !(std::abs(*ref.spacingBetweenSlicesMm - sliceSpacing) <= 0.05 * sliceSpacing))
    plan.notes.push_back("SpacingBetweenSlices " + mm(*ref.spacingBetweenSlicesMm) + " mm in " +
                         ref.file.string() + " disagrees with the " + mm(sliceSpacing) +
                         " mm between the ImagePositionPatient of adjacent slices: the "
                         "positions are used");
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    const double ratio = gaps[k] / sliceSpacing;
    if (std::abs(ratio - 1.0) <= 0.05) continue;
    const long missing = std::lround(ratio) - 1;
    if (missing >= 1 && std::abs(ratio - std::round(ratio)) < 0.05) {
      problems.add("missing slice: " + std::to_string(missing) +
                   " slice(s) absent in every series "
                   "between positions " +
                   mm(slices[k]) + " and " + mm(slices[k + 1]) + " mm along the slice normal " +
                   vecText(normal));
    } else {
      problems.add("irregular slice spacing: " + mm(gaps[k]) + " mm between positions " +
                   mm(slices[k]) + " and " + mm(slices[k + 1]) + " mm (expected " +
                   mm(sliceSpacing) + " mm)");
    }
  }
  const auto sliceIndex = [&](double p) {
    return static_cast<std::size_t>(
        std::lower_bound(slices.begin(), slices.end(), p - clusterTolerance) - slices.begin());
  };
  const Eigen::Vector3d inPlaneRef = ref.positionLps - ref.positionLps.dot(normal) * normal;
  for (const auto& c : components) {
    for (std::size_t i : c.images) {
      const ImageRecord& r = scan.images[i];
      const Eigen::Vector3d inPlane = r.positionLps - r.positionLps.dot(normal) * normal;
      if ((inPlane - inPlaneRef).norm() > clusterTolerance * 10) {
        problems.add("slice at " + mm(r.positionLps.dot(normal)) + " mm in " + seriesLabel(i) +
                     " is shifted in-plane by " + mm((inPlane - inPlaneRef).norm()) + " mm (" +
                     r.file.string() + ")");
      }
    }
  }
  problems.throwIfAny("cannot assemble the 4D flow study from " + scan.root.string() + ":");

  // 6. Frames: per component and slice, images ordered by trigger time and matched to the
  // reference trigger times; duplicates and gaps are reported precisely.
  const std::size_t nz = slices.size();
  std::array<std::vector<std::vector<std::size_t>>, 4> bySlice;
  std::map<std::size_t, int> countFrequency;
  for (int c = 0; c < 4; ++c) {
    bySlice[c].assign(nz, {});
    for (std::size_t i : components[c].images) {
      bySlice[c][sliceIndex(scan.images[i].positionLps.dot(normal))].push_back(i);
    }
    for (auto& list : bySlice[c]) {
      std::stable_sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) {
        return scan.images[a].triggerTimeMs.value_or(0.0) <
               scan.images[b].triggerTimeMs.value_or(0.0);
      });
      ++countFrequency[list.size()];
      for (std::size_t i : list) {
        if (list.size() > 1 && !scan.images[i].triggerTimeMs) {
          problems.add("no TriggerTime (0018,1060) in " + seriesLabel(i) + " (" +
                       scan.images[i].file.string() + "): frames cannot be ordered");
        }
      }
    }
  }
  problems.throwIfAny("cannot assemble the 4D flow study from " + scan.root.string() + ":");
  const std::size_t frames =
      std::max_element(countFrequency.begin(), countFrequency.end(),
                       [](const auto& a, const auto& b) {
                         return a.second < b.second || (a.second == b.second && a.first < b.first);
                       })
          ->first;
  std::vector<double> reference(frames, 0.0);
  for (std::size_t f = 0; f < frames; ++f) {
    std::vector<double> times;
    for (int c = 0; c < 4; ++c) {
      for (const auto& list : bySlice[c]) {
        if (list.size() == frames)
          times.push_back(scan.images[list[f]].triggerTimeMs.value_or(0.0));
      }
    }
    reference[f] = median(times);
  }
  double tolerance = 1e300;
  for (std::size_t f = 1; f < frames; ++f)
    tolerance = std::min(tolerance, 0.5 * (reference[f] - reference[f - 1]));
  static const char* kComponentName[4] = {"magnitude", "velocity 1", "velocity 2", "velocity 3"};
  for (int c = 0; c < 4; ++c) {
    plan.placement[c].assign(frames * nz, SIZE_MAX);
    for (std::size_t k = 0; k < nz; ++k) {
      const std::string where =
          "slice " + std::to_string(k) + " (position " + mm(slices[k]) + " mm)";
      for (std::size_t i : bySlice[c][k]) {
        const double t = scan.images[i].triggerTimeMs.value_or(0.0);
        std::size_t best = 0;
        for (std::size_t f = 1; f < frames; ++f) {
          if (std::abs(t - reference[f]) < std::abs(t - reference[best])) best = f;
        }
        if (frames > 1 && std::abs(t - reference[best]) >= tolerance) {
          problems.add("unexpected frame in " + seriesLabel(i) + ", " + where + ": trigger time " +
                       mm(t) + " ms matches no cardiac phase (" + scan.images[i].file.string() +
                       ")");
          continue;
        }
        std::size_t& slot = plan.placement[c][best * nz + k];
        if (slot != SIZE_MAX) {
          problems.add("duplicated frame in " + seriesLabel(i) + ", " + where + ", frame " +
                       std::to_string(best) + " (trigger time " + mm(t) + " ms): " +
                       scan.images[slot].file.string() + " and " + scan.images[i].file.string());
          continue;
        }
        slot = i;
      }
      for (std::size_t f = 0; f < frames; ++f) {
        if (plan.placement[c][f * nz + k] == SIZE_MAX) {
          const std::size_t anyImage = components[c].images[0];
          problems.add("missing frame in " + seriesLabel(anyImage) + " (" + kComponentName[c] +
                       "), " + where + ", frame " + std::to_string(f) + " (trigger time about " +
                       mm(reference[f]) + " ms)");
        }
      }
    }
  }

  // 7. VENC per axis: header value or the override.
  for (int e = 0; e < 3; ++e) {
    EncodingAxis& axis = plan.encoding[e];
    axis.directionLps = directions[order[e]];
    const ImageRecord& first = scan.images[components[e + 1].images[0]];
    if (!options.vencOverrideCmS.empty()) {
      const double v = options.vencOverrideCmS.size() == 1 ? options.vencOverrideCmS[0]
                                                           : options.vencOverrideCmS.at(e);
      if (first.vencCmS && std::abs(*first.vencCmS - v) > 1e-6) {
        plan.notes.push_back("VENC of axis " + std::to_string(e + 1) + " overridden: headers say " +
                             mm(*first.vencCmS) + " cm/s, using " + mm(v) + " cm/s");
      } else if (!first.vencProblem.empty()) {
        plan.notes.push_back("VENC of axis " + std::to_string(e + 1) + ": " + first.vencProblem +
                             "; using " + mm(v) + " cm/s as given");
      }
      axis.vencCmS = v;
    } else if (first.vencCmS) {
      axis.vencCmS = *first.vencCmS;
    } else {
      problems.add("VENC unknown for " + seriesLabel(components[e + 1].images[0]) + " (" +
                   (first.vencProblem.empty()
                        ? "no vendor VENC tag found; anonymisers often strip them"
                        : first.vencProblem) +
                   "): give it with --venc <cm/s>");
    }
  }
  problems.throwIfAny("cannot assemble the 4D flow study from " + scan.root.string() + ":");

  // 8. Geometry and time.
  plan.geometry.size = {ref.columns, ref.rows, static_cast<int>(nz)};
  plan.geometry.spacingMm = Eigen::Vector3d(ref.columnSpacingMm, ref.rowSpacingMm, sliceSpacing);
  plan.geometry.direction.col(0) = ref.rowDirection;
  plan.geometry.direction.col(1) = ref.columnDirection;
  plan.geometry.direction.col(2) = normal;
  plan.geometry.originLps = scan.images[plan.placement[0][0]].positionLps;
  plan.triggerTimesMs.assign(frames, 0.0);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < nz; ++k) {
      plan.triggerTimesMs[f] +=
          scan.images[plan.placement[0][f * nz + k]].triggerTimeMs.value_or(0.0);
    }
    plan.triggerTimesMs[f] /= static_cast<double>(nz);
  }
  plan.magnitudeSeries = matching[0];
  for (int e = 0; e < 3; ++e) plan.velocitySeries[e] = *components[e + 1].series.begin();
  plan.vendorStyle = scan.series[plan.velocitySeries[0]].vendorStyle;
  for (std::size_t s : std::set<std::size_t>{plan.magnitudeSeries, plan.velocitySeries[0],
                                             plan.velocitySeries[1], plan.velocitySeries[2]})
    for (const auto& n : scan.series[s].notes)
      plan.notes.push_back(scan.series[s].label() + ": " + n);
  for (std::size_t s = 0; s < scan.series.size(); ++s) {
    const auto& summary = scan.series[s];
    if (summary.imageCount == 0 && !summary.ignoredReason.empty()) {
      plan.notes.push_back("ignored " + summary.label() + ": " + summary.ignoredReason);
    }
  }
  return plan;
}

}  // namespace

ImportPlan planImport(ScanResult& scan, const ImportOptions& options) {
  try {
    return assemblePlan(scan, options);
  } catch (const InputError& e) {
    // A file the scan skipped (damaged, truncated) often is the missing frame the error names.
    if (scan.warnings.empty()) throw;
    constexpr std::size_t kListed = 10;
    std::string message = std::string(e.what()) + "\nfiles the scan skipped:";
    for (std::size_t i = 0; i < std::min(kListed, scan.warnings.size()); ++i)
      message += "\n  - " + scan.warnings[i];
    if (scan.warnings.size() > kListed)
      message += "\n  - and " + std::to_string(scan.warnings.size() - kListed) + " more";
    throw InputError(message);
  }
}

std::vector<std::size_t> seriesUsedBy(const ScanResult& scan, const ImportPlan& plan) {
  std::set<std::size_t> used;
  for (const auto& component : plan.placement)
    for (std::size_t image : component) used.insert(scan.images[image].seriesIndex);
  return {used.begin(), used.end()};
}

}  // namespace flowlens::dicom
