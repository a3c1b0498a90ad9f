#pragma once
// Eddy-current (background phase) correction: a polynomial in patient coordinates fitted to
// the time-averaged velocity of static tissue, subtracted from every frame. Unwrap first: a
// wrapped voxel in the static mask ruins the fit.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flowlens/core/Error.h"
#include "flowlens/core/FlowSeries.h"
#include "flowlens/core/Polynomial3.h"
#include "flowlens/core/Progress.h"

namespace flowlens::preprocess {

// Gatehouse et al. (JCMR 2005): background offsets up to 0.6 cm/s are acceptable for flow
// quantification, the accuracy a correction aims at.
constexpr double kAcceptableBackgroundOffsetCmS = 0.6;

struct StaticMaskOptions {
  // Signal: time-averaged magnitude above this fraction of its 99th percentile and above three
  // times the noise floor (excludes air).
  double magnitudeFraction = 0.1;
  // Quiet: the temporal standard deviation of every velocity component below this many times
  // the phase noise the voxel's own SNR predicts, sqrt(2) VENC / (pi SNR_voxel).
  double noiseFactor = 2.0;
  // Quiet, when the field of view holds too little air to measure the noise: deviation below
  // this fraction of the smallest VENC.
  double stdFraction = 0.06;
  // Flowing as well: PCMRA (thesis Eq. 5) at or above this fraction of its 99th percentile.
  // Off (0) by default: at clinical SNR the phase noise of static tissue gives it a PCMRA as
  // high as slow blood's, and the noise test above already finds the flow.
  double pcmraFraction = 0.0;
  // Voxels this close (6-neighbour steps) to anything flowing are not static.
  int flowMarginVoxels = 2;
};

// The static-tissue mask (1 = static) per the options.
std::vector<std::uint8_t> staticTissueMask(const FlowSeries& series,
                                           const StaticMaskOptions& options);

struct EddyOptions {
  int order = 1;  // 0 to 3
  // Bands at the faces of the field of view left out (src/EdgeBands.h), then a robust fit of
  // block means (MSAC search, Tukey bisquare reweighting; src/RobustFit.h) and a voxel outlier
  // pass: static voxels that follow another background get weight 0. false: least squares.
  bool robust = true;
  StaticMaskOptions mask;
};

// A band of static voxels along a face of the field of view whose offset steps at its inner edge
// (fold-over or wrap-around: tissue from beyond the field of view); the robust fit leaves it out.
struct EdgeBand {
  int axis = 0;             // voxel index axis: 0 = i (columns), 1 = j (rows), 2 = k (slices)
  bool highEnd = false;     // at the last layer of the axis rather than the first
  int layers = 0;           // width, from the face to the step
  double stepSigmas = 0.0;  // the largest step, in noise sigmas of the layers' median difference
  std::size_t voxels = 0;   // static voxels in it
};

// The fitted background: v_b(x) = sum_n c_n m_n(x) per L, P, S component, cm/s, with monomials
// m_n in coordinates normalised to [-1, 1] over the grid's LPS bounding box.
struct EddyFit {
  int order = 0;
  NormalisedFrame frame;
  std::vector<std::array<int, 3>> exponents;
  std::array<std::vector<double>, 3> coefficientsCmS;
  std::vector<std::uint8_t> staticMask;    // the static voxels the fit used
  std::size_t staticVoxels = 0;            // in staticMask
  std::size_t rejectedVoxels = 0;          // static-tissue voxels the robust fit left out
  std::vector<EdgeBand> edgeBands;         // found by the robust fit (their voxels are rejected)
  bool robustFitFellBack = false;          // what the robust fit kept could not carry the order,
                                           // so every static voxel was fitted
  double staticFraction = 0.0;             // of all voxels of the field of view
  std::array<double, 3> residualRmsCmS{};  // time-averaged static velocity minus the fit, over
                                           // the voxels used
  Eigen::Vector3d backgroundAt(const Eigen::Vector3d& lps) const;
};

// The fit cannot be made on this study (too little static tissue, or too badly spread).
class EddyFitRefused : public InputError {
 public:
  using InputError::InputError;
};

// Fits the background. Throws EddyFitRefused when the static mask is too small or too badly spread
// for the order (fewer than 50 voxels per coefficient, or an ill-conditioned fit), saying how
// much of the field of view is static and suggesting a lower order.
EddyFit fitEddyCurrents(const FlowSeries& series, const EddyOptions& options,
                        const Progress& progress = {});
// Subtracts the fitted background from every frame.
void subtractEddyCurrents(FlowSeries& series, const EddyFit& fit);

}  // namespace flowlens::preprocess
