#pragma once
// A check of the velocity-encoding mapping on the data itself. Blood is nearly incompressible,
// so in the lumen the divergence of the time-averaged velocity is small for the right mapping of
// stored components to patient axes and large for a swapped or negated one. The imported
// mapping is scored against every signed permutation of the components. What it cannot decide:
// the global sign (v and -v have the same divergence), which physiology settles (systolic flow
// in the descending aorta points to I).

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>

#include "flowlens/core/FlowSeries.h"

namespace flowlens::analysis {

// v' = mapping * v, mapping a signed permutation matrix.
struct EncodingMapping {
  Eigen::Matrix3i matrix = Eigen::Matrix3i::Identity();
  // The import options that give it from the current import: "--permute S,P,L --flip P", or ""
  // for the identity.
  std::string options() const;
};

struct EncodingCheck {
  std::size_t lumenVoxels = 0;  // voxels the scores are taken over
  // Median |div v| over median |J| (Frobenius) in the lumen: dimensionless, 0 for a perfectly
  // divergence-free field, of order 0.5 for a wrong mapping.
  double importedScore = 0.0;
  EncodingMapping best;  // the best-scoring mapping other than the import and its negation
  double bestScore = 0.0;
  bool decidable = false;        // enough lumen voxels to judge
  bool anotherIsBetter = false;  // bestScore < kClearlyBetter * importedScore: warn
  bool importConfirmed = false;  // importedScore < kClearlyBetter * bestScore
  // Neither: the data cannot tell the mappings apart (a vessel that runs straight along an axis
  // has no divergence signature for that axis' component).
  std::string verdict() const;  // "another mapping is better", "consistent", "inconclusive", ...
  std::string summary() const;  // one line for the CLI
  nlohmann::json toJson() const;
};

// One mapping counts as clearly better than another when it scores below this fraction of the
// other's score (chosen on the aorta phantom, where every single flip scores 1.9 to 4 times the
// true mapping).
inline constexpr double kClearlyBetter = 0.6;

EncodingCheck checkEncoding(const FlowSeries& series);

}  // namespace flowlens::analysis
