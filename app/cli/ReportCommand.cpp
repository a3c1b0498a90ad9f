// flowlens-cli report: one processed case as a self-contained HTML report
// (pipeline/CaseReport.h, docs/reports.md). The renders are made by this program's own `render`
// command, so that they are exactly what a user would get from it.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "CliArgs.h"
#include "Commands.h"
#include "RenderCutaways.h"
#include "ScratchFolder.h"
#include "SelfProcess.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/cutaway/CutawayFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/pipeline/CaseReport.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

struct RenderSpec {
  const char* title;
  const char* caption;
  std::vector<std::string> options;
};

// The report's renders: smart transparency, the flow texture, and an automatic cutaway (on a
// small grid, so that the report takes seconds).
const std::vector<RenderSpec>& reportRenders() {
  static const std::vector<RenderSpec> renders{
      {"Smart transparency",
       "The vessel wall and the vortex surfaces of the frame with the largest vortex, seen from "
       "the patient's left (thesis chapter 8).",
       {"--style", "smart", "--view", "left"}},
      {"Flow texture",
       "Line integral convolution of the corrected velocity on the vessel wall and the vortex "
       "surfaces, coloured by speed (thesis chapter 9).",
       {"--style", "lic", "--view", "left", "--lic-iterations", "300"}},
      {"Automatic cutaway",
       "Opaque shading with a cuboid placed by simulated annealing where cutting the wall "
       "uncovers enough of the vortices to pay for its volume, its edge drawn in amber; no cut "
       "where none pays (thesis chapter 3).",
       {"--style", "phong", "--view", "left", "--cutaway", "auto", "--cutaway-grid", "4",
        "--cutaway-size", "64", "--cut-lines", "1.5"}},
  };
  return renders;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// file:///... with every byte but unreserved characters and '/' percent-encoded (a '#', '?' or
// '%' in a path would otherwise change the URL).
std::string fileUrl(const fs::path& file) {
  std::string url = "file://";
  for (unsigned char c : file.string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      url += static_cast<char>(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      url += escaped;
    }
  }
  return url;
}

// The page printed to PDF by headless Chromium (Debian's chromium): a browser engine draws the
// SVG plots and the styles as a reader's browser would. Written atomically; InputError when
// Chromium is missing or fails.
void printToPdf(const fs::path& html, const fs::path& pdf,
                const std::vector<ProtectedPath>& inputs) {
  checkResultFile(pdf, inputs, "%PDF");
  const ScratchFolder scratchFolder("report-pdf");
  const fs::path& scratch = scratchFolder.path();
  const fs::path printed = scratch / "report.pdf";
  const std::string error =
      runProgram("chromium",
                 {"--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--user-data-dir=" + (scratch / "profile").string(), "--no-pdf-header-footer",
                  "--print-to-pdf=" + printed.string(), fileUrl(html)},
                 scratch / "chromium.log");
  const bool ok = error.empty() && fs::exists(printed);
  if (ok)
    writeFileAtomically(pdf, [&](const fs::path& temporary) { fs::copy_file(printed, temporary); });
  else
    throw InputError("the PDF needs headless Chromium (the Debian package chromium), which " +
                     (error.empty() ? std::string("wrote no PDF") : "failed: " + error));
}

}  // namespace

int runReport(const std::vector<std::string>& argv) {
  const CliArgs args(argv, commandOptions().at("report"));
  if (args.positional().size() != 1) throw UsageError("report needs one processed case");
  if (!args.has("out")) throw UsageError("report needs --out FILE.html");
  const fs::path input = args.positional()[0];
  const fs::path out = args.text("out", "");
  if (!pipeline::ProcessedCase::isCase(input))
    throw InputError(input.string() + " is not a processed case (flowlens-cli process writes one)");
  checkResultFile(out, {{input, "the case"}}, "<!DOCTYPE html>");
  std::vector<pipeline::ReportImage> images;
  if (!args.has("no-renders")) {
    const ScratchFolder scratchFolder("report");
    const fs::path& scratch = scratchFolder.path();
    for (std::size_t i = 0; i < reportRenders().size(); ++i) {
      const auto& r = reportRenders()[i];
      const fs::path png = scratch / ("render" + std::to_string(i) + ".png");
      std::vector<std::string> call{"render", input.string(), "--out",      png.string(),
                                    "--size", "640x480",      "--annotate", "--quiet"};
      call.insert(call.end(), r.options.begin(), r.options.end());
      if (!args.has("quiet")) std::cerr << "report: rendering " << r.title << "\n";
      const std::string error = runSelf(call, scratch / "render.log");
      if (error.empty()) {
        std::string caption = r.caption;
        // An automatic cutaway that found no cut worth its volume leaves the wall whole: said.
        if (const fs::path cuts = cutawayFileFor(png); fs::exists(cuts)) try {
            if (cutaway::readCutawayFile(cuts).primitives.empty())
              caption += " Here no cut paid for itself: the wall is drawn whole.";
          } catch (const InputError&) {
            // The picture stands; only its caption cannot say whether a cut was made.
          }
        images.push_back({r.title, caption, readBytes(png)});
      } else {
        // Said in the page too (e.g. a case without vortex surfaces has nothing to cut away for).
        images.push_back({r.title, "Not made: " + error + ".", ""});
        std::cerr << "flowlens-cli: warning: the " << r.title << " render was not made (" << error
                  << ")\n";
      }
    }
  }
  pipeline::ReportOptions options;
  options.anonymise = args.has("anonymise");
  writeTextFileAtomically(out, pipeline::caseReportHtml(input, images, options));
  const auto made = std::count_if(images.begin(), images.end(),
                                  [](const pipeline::ReportImage& i) { return !i.png.empty(); });
  std::cout << "report: " << out.string() << " (" << made << " renders)\n";
  if (args.has("pdf")) {
    const fs::path pdf = args.text("pdf", "");
    printToPdf(fs::absolute(out), pdf, {{input, "the case"}, {out, "the HTML report"}});
    std::cout << "report: " << pdf.string() << "\n";
  }
  return 0;
}

}  // namespace flowlens::cli
