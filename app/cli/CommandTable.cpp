// The commands of flowlens-cli: operands, required options, what each does and its options
// (CommandLine.h). Module options come from the modules that own their defaults.

#include "CommandLine.h"
#include "flowlens/dicom/ImportCommandOptions.h"
#include "flowlens/pacs/PacsCommandOptions.h"
#include "flowlens/pipeline/PhantomOptions.h"
#include "flowlens/render/RenderOptions.h"
#include "flowlens/review/CaseRenderOptions.h"

namespace flowlens::cli {
namespace {

// The default size limit of the stage cache (process --cache-max-gb).
constexpr double kDefaultCacheMaxGb = 8.0;

OptionSpec quiet() { return flagOption("quiet", "no progress line"); }

OptionSpec strictEncoding() {
  return flagOption("strict-encoding",
                    "refuses the study (exit 1) when another mapping of the encoding directions "
                    "fits the data clearly better");
}

std::vector<OptionSpec> joined(std::vector<std::vector<OptionSpec>> groups) {
  std::vector<OptionSpec> all;
  for (auto& g : groups)
    for (auto& o : g) all.push_back(std::move(o));
  return all;
}

std::vector<CommandSpec> makeCommands() {
  const auto importOptions = dicom::importCommandOptions();
  std::vector<CommandSpec> table;
  table.push_back(
      {"phantom",
       "",
       0,
       0,
       {"out"},
       "writes DIR/dicom (the study), DIR/truth (ground truth .vti) and DIR/phantom.json",
       joined(
           {{textOption("out", "DIR", "where the study, its truth and phantom.json are written")},
            pipeline::phantomOptions(),
            {quiet()}})});
  table.push_back(
      {"info",
       "DIR",
       1,
       1,
       {},
       "lists the series found below DIR and the 4D flow study they form, and checks the "
       "encoding directions on the data",
       joined({{flagOption("json", "prints the same as JSON"), strictEncoding()},
               importOptions,
               {quiet()}})});
  table.push_back(
      {"import",
       "DIR",
       1,
       1,
       {"out"},
       "writes OUT/study.pvd, OUT/frames/frame_NNN.vti (velocity cm/s along LPS, magnitude) and "
       "OUT/study.json",
       joined(
           {{textOption("out", "OUT", "the study's folder, written atomically"), strictEncoding()},
            importOptions,
            {quiet()}})});
  table.push_back(
      {"process",
       "INPUT",
       1,
       1,
       {"out"},
       "INPUT is a DICOM directory or an imported study: correction, segmentation, noise "
       "filter, lambda2 / residual vorticity, vortex regions and surfaces, kinetic energy, plane "
       "flow; writes OUT/parameters.json, OUT/metrics.json and the files in docs/outputs.md; "
       "the parameter options are those of docs/parameters.md",
       joined({{textOption("out", "OUT", "the case's folder, written atomically"),
                withoutDefault(textOption("params", "FILE",
                                          "parameters.json of an earlier run, or a preset; the "
                                          "options change it"),
                               "every parameter's default"),
                withoutDefault(textOption("cache", "DIR", "the stage cache"),
                               "$XDG_CACHE_HOME/flowlens, else ~/.cache/flowlens"),
                flagOption("no-cache", "computes every stage and keeps nothing"),
                numberOption("cache-max-gb", "GB", kDefaultCacheMaxGb, 0, 1e6, "GiB",
                             "the cache's size, beyond which the least recently used entries "
                             "go")},
               importOptions,
               {quiet()}}),
       true});
  table.push_back({"parameters",
                   "",
                   0,
                   0,
                   {},
                   "lists every process parameter: its key in parameters.json, type, unit, "
                   "default, valid values, the stage it reruns from and its option "
                   "(docs/parameters.md)",
                   {quiet()}});
  table.push_back(
      {"cohort",
       "MANIFEST.csv",
       1,
       1,
       {"out"},
       "processes every case of the manifest (columns case_id, path, group, and parameter keys "
       "for per-case overrides), --jobs at a time, reusing cases already done with the same "
       "input and parameters; writes DIR/cases.csv, DIR/comparison.csv (every pair of groups: "
       "Welch t-test and Mann-Whitney U, Holm-corrected) and DIR/failures.csv "
       "(docs/cohorts.md); exit 1 when a case failed (the others are still done and in the "
       "tables)",
       joined({{textOption("out", "DIR", "the cohort's folder"),
                integerOption("jobs", "N", 1, 1, 64, "", "cases processed at a time"),
                textOption("params", "FILE", "the parameters of every case (before its overrides)"),
                withoutDefault(textOption("cache", "DIR", "the stage cache the cases share"),
                               "process' default"),
                flagOption("no-cache", "the cases keep no stage cache"),
                flagOption("tables-only", "writes the tables of the cases already done"),
                withoutDefault(choiceOption("emit", {"snakemake"}, "",
                                            "writes DIR/Snakefile to run the cases with "
                                            "snakemake instead")),
                quiet()}})});
  table.push_back(
      {"report",
       "CASE",
       1,
       1,
       {"out"},
       "writes one self-contained HTML report of a processed case: study and acquisition, "
       "corrections, quality control, segmentation, flow, vortex burden, renders, parameters "
       "(docs/reports.md)",
       {textOption("out", "FILE.html", "the report"),
        textOption("pdf", "FILE.pdf", "prints it to PDF too (headless Chromium)"),
        flagOption("anonymise",
                   "leaves out the patient's name, ID and birth date, the study date and UID and "
                   "the input path"),
        flagOption("no-renders", "leaves out the renders (no OpenGL needed)"), quiet()}});
  table.push_back(
      {"regress",
       "CASE",
       1,
       1,
       {"baseline"},
       "processes CASE with the baseline's parameters (or --params) and compares it with the "
       "baseline: input files, parameters, every metric within its tolerance, the vessel mask, "
       "the velocity field and a render (docs/regression.md); exit 0 when all hold, 1 "
       "otherwise",
       {textOption("baseline", "DIR", "the baseline's folder"),
        flagOption("update-baseline", "writes the baseline instead of comparing"),
        withoutDefault(textOption("params", "FILE", "the parameters"), "the baseline's"),
        withoutDefault(textOption("tolerances", "FILE", "per-metric tolerances"),
                       "DIR/tolerances.json, else the defaults (docs/regression.md)"),
        textOption("junit", "FILE.xml", "also writes the checks as a JUnit report"),
        withoutDefault(textOption("cache", "DIR", "a stage cache"),
                       "none: a regression run tests all of the software"),
        quiet()}});
  table.push_back(
      {"pacs",
       "VERB",
       1,
       1,
       {},
       "the PACS client over DICOM networking (docs/pacs.md): `echo` (C-ECHO), `find` (C-FIND of "
       "studies by the query options, one line each with its Study Instance UID, or of a study's "
       "series with --level series), `get` (C-GET of --study into --out, which appears only "
       "when every image arrived) and `move` (the same by C-MOVE to our own storage SCP on "
       "--move-port); exit 4 when the PACS cannot be reached, refuses, or a "
       "retrieve is partial",
       joined({pacs::pacsCommandOptions(), {quiet()}})});
  table.push_back(
      {"render",
       "INPUT...",
       1,
       1000,
       {"out"},
       "INPUT is a processed case (its vessel surface and the vortex surfaces of frame N, "
       "default the frame with the largest vortex volume of the case's primary criterion) or "
       ".vtp files; writes a PNG; --style lic textures the surfaces along the case's corrected "
       "velocity; --cutaway auto cuts the vessel where it hides the vortices and writes "
       "FILE.cutaways.json next to the PNG (docs/cutaways.md)",
       joined({{textOption("out", "FILE.png", "the image, written atomically")},
               render::pictureOptions(),
               review::caseSceneOptions(),
               render::styleParameterOptions(),
               review::cutawayOptions(),
               {quiet()}})});
  table.push_back(
      {"help",
       "[COMMAND]",
       0,
       1,
       {},
       "prints the usage, or one command's options with their defaults and valid "
       "values",
       {flagOption("markdown", "prints the command's options as docs/cli.md's table")}});
  return table;
}

}  // namespace

const std::vector<CommandSpec>& commands() {
  static const std::vector<CommandSpec> table = makeCommands();
  return table;
}

}  // namespace flowlens::cli
