#include "TestSupport.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "flowlens/phantom/Phantoms.h"

namespace fs = std::filesystem;

namespace flowlens::test {

TempDir::TempDir(const std::string& tag) {
  static int counter = 0;
  path_ = fs::temp_directory_path() / ("flowlens-test-" + tag + "-" + std::to_string(::getpid()) +
                                       "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

phantom::SimulatedAcquisition simulateSmallStudy(const SmallStudySpec& spec) {
  const Eigen::Matrix3d direction =
      rotationFromLpsAnglesDeg(spec.tiltDeg[0], spec.tiltDeg[1], spec.tiltDeg[2]) *
      phantom::standardOrientation("sagittal");
  const Eigen::Vector3d centre(4.0, -12.0, 20.0);
  phantom::AcquisitionParams params;
  params.geometry = phantom::centredGrid(spec.size, spec.spacingMm, direction, centre);
  params.frames = spec.frames;
  params.snr = spec.snr;
  params.seed = spec.seed;
  params.foldOverRows = spec.foldOverRows;
  params.encoding = dicom::encodingAxesFor(spec.style, params.geometry, spec.vencCmS);
  if (spec.eddyOrder >= 0) {
    params.background = phantom::EddyCurrentField::random(spec.eddyOrder, spec.eddyAmplitudeCmS,
                                                          params.geometry, spec.seed);
  }
  auto flow = phantom::makePhantom(spec.shape, spec.peakCmS);
  flow->setCentre(centre);
  flow->setBodySemiAxes(phantom::bodySemiAxesFor(params.geometry));
  return phantom::simulateAcquisition(*flow, params);
}

phantom::SimulatedAcquisition writeSmallStudy(const SmallStudySpec& spec,
                                              const fs::path& directory) {
  auto acquisition = simulateSmallStudy(spec);
  dicom::StudyWriteOptions options;
  options.style = spec.style;
  options.variant = spec.variant;
  dicom::writePhantomStudy(acquisition, options, directory);
  return acquisition;
}

void copyShuffledRenamed(const fs::path& from, const fs::path& to, unsigned seed) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(from)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::mt19937 rng(seed);
  std::shuffle(files.begin(), files.end(), rng);
  fs::create_directories(to / "sub" / "deeper");
  for (std::size_t i = 0; i < files.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%08x", static_cast<unsigned>(rng()));
    // Spread the files over nested folders, as PACS exports do.
    const fs::path folder = i % 3 == 0 ? to : (i % 3 == 1 ? to / "sub" : to / "sub" / "deeper");
    fs::copy_file(files[i], folder / name);
  }
}

double largestVelocityDifference(const FlowSeries& a, const FlowSeries& b) {
  double worst = 0.0;
  for (std::size_t f = 0; f < a.frameCount(); ++f)
    for (int c = 0; c < 3; ++c)
      for (std::size_t v = 0; v < a.velocityCmS[f][c].size(); ++v)
        worst = std::max(worst, double(std::abs(a.velocityCmS[f][c][v] - b.velocityCmS[f][c][v])));
  return worst;
}

int runCommand(const std::string& command, std::string* output) {
  std::string captured;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) captured += buffer.data();
  const int status = ::pclose(pipe);
  if (output) *output = captured;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

WomersleyFlow womersleyFlowAt(const phantom::WomersleyTubePhantom& tube, double radiusMm,
                              double phase) {
  constexpr int kRings = 2000;
  WomersleyFlow out;
  double integral = 0.0;  // of u x dx, cm/s, u at the middle of each ring
  for (int r = 0; r < kRings; ++r) {
    const double x = (r + 0.5) / kRings;
    const double u = tube.velocityCmS({x * radiusMm, 0.0, 0.0}, phase).z();
    integral += u * x / kRings;
    out.peakVelocityCmS = std::max(out.peakVelocityCmS, u);
  }
  // 2 pi R^2 integral, cm/s x mm^2 = 0.01 ml/s.
  out.flowRateMlS = 2.0 * std::numbers::pi * radiusMm * radiusMm * integral * 0.01;
  return out;
}

VolumeGeometry obliqueTestGrid() {
  VolumeGeometry g;
  g.size = {40, 36, 30};
  g.spacingMm = {1.2, 1.5, 1.8};
  g.direction = rotationFromLpsAnglesDeg(15, -25, 40);
  g.originLps = Eigen::Vector3d(-20, 10, 5) -
                g.direction * g.spacingMm.cwiseProduct(Eigen::Vector3d(39, 35, 29)) / 2;
  return g;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::vector<std::vector<std::string>> readCsvRows(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(readFile(file));
  for (std::string line; std::getline(text, line);) {
    std::vector<std::string> cells;
    std::istringstream cellText(line);
    for (std::string cell; std::getline(cellText, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

Eigen::Vector3d writtenPhantomCentre(const std::filesystem::path& caseDir) {
  const auto written = nlohmann::json::parse(std::ifstream(caseDir / "phantom.json"));
  const auto c = written.at("centre_lps_mm");
  return {c[0].get<double>(), c[1].get<double>(), c[2].get<double>()};
}

int processWithParameters(const std::filesystem::path& caseDir, const std::filesystem::path& out,
                          const std::string& parametersJson, std::string* output) {
  const std::filesystem::path file = out.string() + "_parameters.json";
  std::ofstream(file) << parametersJson;
  return runCli("process " + (caseDir / "dicom").string() + " --out " + out.string() +
                    " --params " + file.string() + " --no-cache --quiet",
                output);
}

int runCli(const std::string& arguments, std::string* output) {
  return runCommand(std::string(FLOWLENS_CLI) + " " + arguments, output);
}

bool toolAvailable(const std::string& tool) {
  return runCommand("command -v " + tool + " >/dev/null") == 0;
}

std::string headlessChromium(const std::filesystem::path& profile, const std::string& arguments) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
         "--no-first-run --disable-background-networking --disable-component-update "
         "--disable-sync --user-data-dir=" +
         profile.string() + " " + arguments;
}

}  // namespace flowlens::test
