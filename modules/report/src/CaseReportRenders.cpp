#include "flowlens/report/CaseReportRenders.h"

#include "flowlens/core/Error.h"
#include "flowlens/io/PngFile.h"
#include "flowlens/review/CaseRender.h"

namespace flowlens::report {
namespace {

struct ReportRender {
  const char* title;
  const char* caption;
  review::CaseView view;
};

review::CaseView reportView(render::DisplayStyle style) {
  review::CaseView v;
  v.style = style;
  v.view = render::ViewPreset::Left;
  v.width = 640;
  v.height = 480;
  v.annotate = true;
  v.parameters.lic.colouring = render::LicColouring::Scalar;  // by speed
  return v;
}

// Smart transparency, the flow texture, and an automatic cutaway on a small grid, so that the
// report takes seconds.
std::vector<ReportRender> reportRenders() {
  ReportRender smart{
      "Smart transparency",
      "The vessel wall and the vortex surfaces of the frame with the largest vortex, seen from "
      "the patient's left (thesis chapter 8).",
      reportView(render::DisplayStyle::Smart)};
  ReportRender lic{"Flow texture",
                   "Line integral convolution of the corrected velocity on the vessel wall and the "
                   "vortex surfaces, coloured by speed (thesis chapter 9).",
                   reportView(render::DisplayStyle::Lic)};
  lic.view.parameters.lic.iterations = 300;
  ReportRender cut{
      "Automatic cutaway",
      "Opaque shading with a cuboid placed by simulated annealing where cutting the wall "
      "uncovers enough of the vortices to pay for its volume, its edge drawn in amber; no cut "
      "where none pays (thesis chapter 3).",
      reportView(render::DisplayStyle::Phong)};
  review::AutomaticCutaway search;
  search.gridCells = 4;
  search.objectiveWidth = 64;
  cut.view.cutaway = search;
  cut.view.cutLineWidthMm = 1.5f;
  return {smart, lic, cut};
}

}  // namespace

std::vector<ReportImage> caseReportRenders(const std::filesystem::path& caseDirectory,
                                           render::ContextKind context, const Progress& progress) {
  const pipeline::ProcessedCase processed(caseDirectory);
  auto gl = render::createHeadlessContext(context);
  render::Renderer renderer(*gl);
  std::vector<ReportImage> images;
  const auto renders = reportRenders();
  for (std::size_t i = 0; i < renders.size(); ++i) {
    const auto& r = renders[i];
    progress.report(r.title, static_cast<double>(i) / static_cast<double>(renders.size()));
    const auto part =
        progress.part(static_cast<double>(i) / static_cast<double>(renders.size()),
                      static_cast<double>(i + 1) / static_cast<double>(renders.size()));
    try {
      const auto made = review::renderCase(renderer, processed, r.view, part);
      std::string caption = r.caption;
      // An automatic cutaway that found no cut worth its volume leaves the wall whole: said.
      if (made.cutaway && made.cutaway->file.primitives.empty())
        caption += " Here no cut paid for itself: the wall is drawn whole.";
      images.push_back({r.title, caption,
                        io::encodePng({made.image.width, made.image.height, made.image.pixels})});
    } catch (const CancelledError&) {
      throw;
    } catch (const Error& e) {
      // Said in the page too (e.g. a case without vortex surfaces has nothing to cut away for).
      images.push_back({r.title, std::string("Not made: ") + e.what() + ".", ""});
    }
  }
  progress.report("renders", 1.0);
  return images;
}

}  // namespace flowlens::report
