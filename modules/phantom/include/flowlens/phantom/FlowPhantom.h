#pragma once
// Analytic, time-periodic flow phantoms defined in patient coordinates (LPS, mm; cm/s).

#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace flowlens::phantom {

// What a voxel contains, for the magnitude image and for ground-truth masks.
enum class TissueClass : std::uint8_t { Air = 0, StaticTissue = 1, Blood = 2 };

// A flow phantom: a lumen with a known velocity field inside a static body, in air.
// `phase` is the cardiac phase in [0, 1) of one RR interval; the field is periodic in it.
// Positions are in mm, LPS, relative to the phantom's centre `centreLps()`.
class FlowPhantom {
 public:
  virtual ~FlowPhantom() = default;
  virtual std::string name() const = 0;
  // Blood velocity in cm/s along L, P, S; zero outside the lumen.
  virtual Eigen::Vector3d velocityCmS(const Eigen::Vector3d& lps, double phase) const = 0;
  virtual bool insideLumen(const Eigen::Vector3d& lps) const = 0;
  // Largest speed the field reaches over the cycle, cm/s (to choose VENC for a wrap ratio).
  virtual double peakSpeedCmS() const = 0;
  // For a phantom whose truth is per vortex (each judged against its own strength, not the
  // cycle's strongest: phantom/VortexTruth.h), one phantom per vortex, each with only that
  // vortex; empty: the truth is the cycle's.
  virtual std::vector<std::unique_ptr<FlowPhantom>> vortexComponents() const { return {}; }

  // The static body: an ellipsoid with semi-axes `bodySemiAxesMm` about the centre.
  TissueClass classify(const Eigen::Vector3d& lps) const;
  Eigen::Vector3d centreLps() const { return centre_; }
  void setCentre(const Eigen::Vector3d& c) { centre_ = c; }
  void setBodySemiAxes(const Eigen::Vector3d& semiAxesMm) { bodySemiAxes_ = semiAxesMm; }

 protected:
  Eigen::Vector3d local(const Eigen::Vector3d& lps) const { return lps - centre_; }

 private:
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d bodySemiAxes_{1e9, 1e9, 1e9};
};

// Pulsatile waveform in [0.05, 1]: a systolic peak of 1 at phase 0.2, diastolic floor 0.05.
double systolicWaveform(double phase);

}  // namespace flowlens::phantom
