#pragma once
// Shared helpers for FlowLens tests: temporary directories, small phantom studies, commands.

#include <filesystem>
#include <string>

#include "flowlens/core/FlowSeries.h"
#include "flowlens/dicom/PhantomStudyWriter.h"
#include "flowlens/phantom/MrForwardModel.h"
#include "flowlens/phantom/Phantoms.h"

namespace flowlens::test {

// A fresh directory under the system temp dir, removed when the object goes away.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct SmallStudySpec {
  dicom::VendorStyle style = dicom::VendorStyle::Siemens;
  dicom::StudyVariant variant = dicom::StudyVariant::Usual;  // for the writer
  std::string shape = "aorta";
  std::array<int, 3> size{36, 30, 8};
  Eigen::Vector3d spacingMm{4.2, 3.8, 5.5};  // anisotropic on purpose
  Eigen::Vector3d tiltDeg{0.0, 0.0, 0.0};    // about L, P, S, applied to a sagittal grid
  int frames = 4;
  double vencCmS = 150.0;
  double peakCmS = 120.0;
  double snr = 0.0;  // noiseless: the round trip then only loses quantisation
  int eddyOrder = -1;
  double eddyAmplitudeCmS = 2.0;
  int foldOverRows = 0;  // AcquisitionParams::foldOverRows
  std::uint64_t seed = 7;
};

// The acquisition (with ground truth) for a spec; the encoding axes follow the style.
phantom::SimulatedAcquisition simulateSmallStudy(const SmallStudySpec& spec);
// Simulates and writes the DICOM files into `directory`; returns the acquisition.
phantom::SimulatedAcquisition writeSmallStudy(const SmallStudySpec& spec,
                                              const std::filesystem::path& directory);

// Copies every file of `from` into `to` under meaningless names in a shuffled order of creation.
void copyShuffledRenamed(const std::filesystem::path& from, const std::filesystem::path& to,
                         unsigned seed);

// The Womersley tube's analytic flow at `phase`, from its own profile (a midpoint sum of
// u(x) x dx over 2000 rings, not our plane integration): the flow rate through its section (ml/s)
// and the largest axial speed across it (cm/s).
struct WomersleyFlow {
  double flowRateMlS = 0.0, peakVelocityCmS = 0.0;
};
WomersleyFlow womersleyFlowAt(const phantom::WomersleyTubePhantom& tube, double radiusMm,
                              double phase);

// An oblique, anisotropic grid of 40 x 36 x 30 voxels (1.2 x 1.5 x 1.8 mm) centred at LPS
// (-20, 10, 5) mm, for tests of geometry-aware algorithms.
VolumeGeometry obliqueTestGrid();

// The largest |difference| of any velocity component at any voxel and frame, cm/s (same grid).
double largestVelocityDifference(const FlowSeries& a, const FlowSeries& b);

// The whole content of a file (empty when it cannot be read).
std::string readFile(const std::filesystem::path& file);
// A CSV file without quoted cells as rows of cells, the header first (empty when unreadable).
std::vector<std::vector<std::string>> readCsvRows(const std::filesystem::path& file);
// Runs flowlens-cli (FLOWLENS_CLI) with the arguments; exit status, and its output in `output`.
int runCli(const std::string& arguments, std::string* output = nullptr);

// The centre (LPS mm) a `flowlens-cli phantom --out DIR` case was written about (DIR's
// phantom.json), which the phantoms' geometry is relative to (phantom/Phantoms.h).
Eigen::Vector3d writtenPhantomCentre(const std::filesystem::path& caseDir);

// `process CASE/dicom --out CASE/../OUT --params FILE --no-cache --quiet` of a phantom case
// written by `flowlens-cli phantom --out CASE`, with `parameters` written to FILE (beside OUT):
// the exit status, and its output in `output`.
int processWithParameters(const std::filesystem::path& caseDir, const std::filesystem::path& out,
                          const std::string& parametersJson, std::string* output = nullptr);

// Runs a shell command; returns its exit status and puts stdout+stderr into `output`.
int runCommand(const std::string& command, std::string* output = nullptr);
bool toolAvailable(const std::string& tool);
// The command line of Debian's Chromium, headless, as this environment runs it: no sandbox
// (root), no GPU, no network, a fresh profile in `profile`; `arguments` follow.
std::string headlessChromium(const std::filesystem::path& profile, const std::string& arguments);

}  // namespace flowlens::test
