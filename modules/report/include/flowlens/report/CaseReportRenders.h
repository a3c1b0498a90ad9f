#pragma once
// The case report's pictures (docs/reports.md): smart transparency, the flow texture and an
// automatic cutaway of the case, 640 x 480 with the image annotations, rendered in-process
// (review/CaseRender.h), so that `flowlens-cli report` and the workstation's report export show
// the same three.

#include <filesystem>

#include "flowlens/core/Progress.h"
#include "flowlens/render/GlContext.h"
#include "flowlens/report/CaseReport.h"

namespace flowlens::report {

// A picture that cannot be made (a case without vortex surfaces has nothing to cut away for) is
// listed with its reason as its caption and no image. Progress: one stage per picture, named by
// its title. Throws CancelledError, and render::RenderError when no OpenGL context can be made.
std::vector<ReportImage> caseReportRenders(const std::filesystem::path& caseDirectory,
                                           render::ContextKind context,
                                           const Progress& progress = {});

}  // namespace flowlens::report
