#pragma once
// `render --cutaway auto|FILE.json` (docs/cutaways.md): the cutaways a picture is drawn with,
// found by annealing on the rendered objective or read back from an earlier run's file.

#include <filesystem>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/Renderer.h"

namespace flowlens::cli {

// The file `render --out IMAGE.png --cutaway auto` writes next to the image.
std::filesystem::path cutawayFileFor(const std::filesystem::path& image);

// Checks the --cutaway options and where their file goes, before any work (UsageError,
// InputError).
void checkCutawayOptions(const OptionValues& args, const std::vector<ProtectedPath>& inputs);

// With --cutaway: marks the vessel (the first surface) cuttable and in the way and the others
// (the vortices) wanted, then sets scene.cutaways, found or read. Returns a line for the user
// (empty without --cutaway).
std::string applyCutaways(const OptionValues& args, render::Renderer& renderer,
                          render::Scene& scene, const render::Camera& camera,
                          render::DisplayStyle style, const render::StyleParameters& parameters,
                          int width, int height);

}  // namespace flowlens::cli
