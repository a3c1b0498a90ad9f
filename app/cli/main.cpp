// flowlens-cli: the headless FlowLens product. Exit codes: 0 success, 1 bad or incomplete input
// (or an output location that cannot be used), 2 bad command line, 3 internal error or no
// OpenGL 4.5 context, 130 cancelled.

#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "CliArgs.h"
#include "Commands.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/TerminalText.h"
#include "flowlens/pipeline/ParameterSchema.h"
#include "flowlens/render/GlContext.h"

namespace {

// %PARAMETERS%: process' parameter options, from the parameter schema.
const char* kUsageTemplate = R"(usage: flowlens-cli <command> [options]

commands:
  phantom --out DIR [--style siemens|ge|philips|enhanced] [--variant usual|NAME]
          [--shape aorta|aorta-plug|aorta-jet|aorta-vein|aneurysm|aneurysm-transient|torus|
                   tube-womersley|stenosis|tube-swirl|
                   tube-swirl-pair|tube-swirl-weak|tube-swirl-small]
          [--size 192x144x26] [--spacing 1.7x1.7x2.2 (mm)] [--frames 20]
          [--orientation sagittal|coronal|axial] [--tilt-deg 0,0,0 (about L,P,S)]
          [--venc 150 (cm/s)] [--peak-velocity 120 (cm/s)] [--snr 15 (0: noiseless)]
          [--eddy-order -1..3] [--eddy-amplitude 2 (cm/s)] [--fold-over-rows 0] [--seed 1]
          [--rr-interval 1000 (ms)] [--no-air]
          [--quiet]
      writes DIR/dicom (the study), DIR/truth (ground truth .vti) and DIR/phantom.json
  info DIR [--json] [--quiet] [--venc V | VL,VP,VS (cm/s)] [--permute S,P,L] [--flip L,P,S]
          [--study UID] [--magnitude-series N] [--strict-encoding]
      lists the series found below DIR and the 4D flow study they form, and checks the
      encoding directions on the data
  import DIR --out OUT [--quiet] [--venc ...] [--permute ...] [--flip ...] [--study UID]
          [--magnitude-series N] [--strict-encoding]
      writes OUT/study.pvd, OUT/frames/frame_NNN.vti (velocity cm/s along LPS, magnitude) and
      OUT/study.json
  process INPUT --out OUT [--quiet] [--params FILE] [--cache DIR | --no-cache] [--cache-max-gb 8]
          %PARAMETERS%
          [--venc ...] [--permute ...] [--flip ...]
          [--study UID] [--magnitude-series N]
      INPUT is a DICOM directory or an imported study: correction, segmentation, noise filter,
      lambda2 / residual vorticity, vortex regions and surfaces, kinetic energy, plane flow;
      writes OUT/parameters.json, OUT/metrics.json and the files in docs/outputs.md
  parameters [--quiet]
      lists every process parameter: its key in parameters.json, type, unit, default, valid
      values, the stage it reruns from and its option (docs/parameters.md)
  cohort MANIFEST.csv --out DIR [--jobs 1] [--params FILE] [--cache DIR | --no-cache]
          [--tables-only] [--emit snakemake] [--quiet]
      processes every case of the manifest (columns case_id, path, group, and parameter keys
      for per-case overrides), --jobs at a time, reusing cases already done with the same
      input and parameters; writes DIR/cases.csv, DIR/comparison.csv (every pair of groups:
      Welch t-test and Mann-Whitney U, Holm-corrected), DIR/failures.csv (docs/cohorts.md);
      exit 1 when a case failed (the others are still done and in the tables);
      --emit snakemake writes DIR/Snakefile to run the same with snakemake instead
  report CASE --out FILE.html [--pdf FILE.pdf] [--anonymise] [--no-renders] [--quiet]
      writes one self-contained HTML report of a processed case: study and acquisition,
      corrections, quality control, segmentation, flow, vortex burden, renders, parameters
      (docs/reports.md); --pdf prints it to PDF too (headless Chromium)
  regress CASE --baseline DIR [--update-baseline] [--params FILE] [--tolerances FILE]
          [--junit FILE.xml] [--cache DIR] [--quiet]
      processes CASE with the baseline's parameters (or --params) and compares it with the
      baseline: input files, parameters, every metric within its tolerance, the vessel mask,
      the velocity field and a render (docs/regression.md); exit 0 when all hold, 1 otherwise;
      --update-baseline writes the baseline instead
  render INPUT... --out FILE.png
          [--style smart|constant|angle|normal-variation|blended|phong|gooch|lic]
          [--view anterior|posterior|left|right|superior|inferior] [--azimuth 0] [--elevation 0]
          (degrees) [--zoom 1] [--size 800x600] [--frame N]
          [--criterion residual_vorticity|lambda2] [--no-vortices] [--annotate]
          [--context egl|osmesa]
          [--s 0.5] [--iterations 20] [--lambda-alpha 1] [--lambda-beta 0.05] [--lambda-gamma 0.1]
          [--profile none|exponential|power] [--p 1] [--alpha-init adaptive|constant]
          [--opacity 0.4 (blended)]
          [--spot-size 4 (pixels)] [--lic-iterations 200] [--contrast 3] [--silhouette 1]
          [--lic-colour speed|peak-time|distance|mesh] [--colour-range LOW,HIGH (cm/s, ms, mm)]
          [--distance-from L,P,S (mm)] [--wall-inset MM (lic)]
          [--cutaway auto|FILE.json] [--cutaway-shapes cuboid[,sphere,cylinder...]]
          [--cutaway-grid 10 (cells per axis)] [--cutaway-size 128 (pixels)] [--seed 1]
          [--cut-lines MM (width; default none)] [--cutaway-wanted LOW,HIGH (lic colour values)]
          [--quiet]
      INPUT is a processed case (its vessel surface and the vortex surfaces of frame N, default
      the frame with the largest vortex volume, of the case's primary criterion, lambda2
      confirmed by residual vorticity, unless --criterion says) or .vtp files; writes a PNG.
      lic (one processed case) textures each surface along the corrected velocity of that
      frame, the vessel's sampled --wall-inset inside the lumen (default one voxel)
      --cutaway auto cuts the vessel where it hides the vortices: --cutaway-shapes placed by
      simulated annealing on a --cutaway-grid over the scene, written to FILE.cutaways.json next
      to the PNG; --cutaway FILE.json draws those again (docs/cutaways.md)
)";

std::string usage() {
  std::string text = kUsageTemplate;
  const std::string mark = "%PARAMETERS%";
  text.replace(text.find(mark), mark.size(), flowlens::pipeline::cliUsage(10, 98));
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "phantom") return flowlens::cli::runPhantom(args);
    if (command == "info") return flowlens::cli::runInfo(args);
    if (command == "import") return flowlens::cli::runImport(args);
    if (command == "process") return flowlens::cli::runProcess(args);
    if (command == "render") return flowlens::cli::runRender(args);
    if (command == "parameters") return flowlens::cli::runParameters(args);
    if (command == "cohort") return flowlens::cli::runCohort(args);
    if (command == "regress") return flowlens::cli::runRegress(args);
    if (command == "report") return flowlens::cli::runReport(args);
    throw flowlens::cli::UsageError("unknown command '" + command + "'");
  } catch (const flowlens::cli::UsageError& e) {
    std::cerr << "flowlens-cli: " << flowlens::terminalText(e.what()) << "\n\n" << usage();
    return 2;
  } catch (const flowlens::InputError& e) {
    std::cerr << "flowlens-cli: error: " << flowlens::terminalText(e.what()) << "\n";
    return 1;
  } catch (const flowlens::CancelledError& e) {
    std::cerr << "flowlens-cli: " << e.what() << "\n";
    return 130;
  } catch (const std::filesystem::filesystem_error& e) {
    // A file or directory the run needed could not be read or written; what() names it.
    std::cerr << "flowlens-cli: error: " << flowlens::terminalText(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "flowlens-cli: error: the input needs more memory than this machine has\n";
    return 1;
  } catch (const flowlens::render::RenderError& e) {
    std::cerr << "flowlens-cli: rendering failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "flowlens-cli: internal error: " << flowlens::terminalText(e.what()) << "\n";
    return 3;
  }
}
