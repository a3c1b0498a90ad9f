// flowlens-cli report: one processed case as a self-contained HTML report
// (report/CaseReport.h, docs/reports.md) with the renders of report/CaseReportRenders.h, made
// in-process from the pieces `render` uses.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "Commands.h"
#include "ProgressLine.h"
#include "ScratchFolder.h"
#include "SelfProcess.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/report/CaseReport.h"
#include "flowlens/report/CaseReportRenders.h"

namespace fs = std::filesystem;

namespace flowlens::cli {
namespace {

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

int runReport(const CommandLine& line) {
  const OptionValues& args = line.options;
  const fs::path input = line.operands[0];
  const fs::path out = args.text("out");
  if (!pipeline::ProcessedCase::isCase(input))
    throw InputError(input.string() + " is not a processed case (flowlens-cli process writes one)");
  checkResultFile(out, {{input, "the case"}}, "<!DOCTYPE html>");
  std::vector<report::ReportImage> images;
  if (!args.has("no-renders")) {
    images = report::caseReportRenders(input, render::ContextKind::EglSurfaceless,
                                       makeProgressLine(args.has("quiet")));
    for (const auto& image : images)
      if (image.png.empty())
        std::cerr << "flowlens-cli: warning: the " << image.title << " render was not made ("
                  << image.caption << ")\n";
  }
  report::ReportOptions options;
  options.anonymise = args.has("anonymise");
  writeTextFileAtomically(out, report::caseReportHtml(input, images, options));
  const auto made = std::count_if(images.begin(), images.end(),
                                  [](const report::ReportImage& i) { return !i.png.empty(); });
  std::cout << "report: " << out.string() << " (" << made << " renders)\n";
  if (args.has("pdf")) {
    const fs::path pdf = args.text("pdf");
    printToPdf(fs::absolute(out), pdf, {{input, "the case"}, {out, "the HTML report"}});
    std::cout << "report: " << pdf.string() << "\n";
  }
  return 0;
}

}  // namespace flowlens::cli
