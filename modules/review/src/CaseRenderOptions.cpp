#include "flowlens/review/CaseRenderOptions.h"

#include "flowlens/analysis/Criterion.h"
#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/core/Error.h"

namespace flowlens::review {
namespace {

// A value range LOW,HIGH in the flow texture's colour unit (cm/s, ms or mm).
OptionSpec scalarRange(const char* name, bool lowMayEqualHigh, const char* meaning,
                       const char* rule) {
  OptionSpec spec =
      withoutDefault(numberOption(name, "LOW,HIGH", 0, -1e6, 1e6, "cm/s, ms or mm", meaning), rule);
  spec.type = OptionType::NumberList;
  spec.count = 2;
  spec.check = [spec, lowMayEqualHigh](const std::string& text) {
    const auto range = parseNumberList(spec, text);
    if (lowMayEqualHigh ? range[1] < range[0] : range[1] <= range[0])
      throw InputError("--" + spec.name + ": LOW must " +
                       (lowMayEqualHigh ? "not be above HIGH" : "be below HIGH"));
  };
  return spec;
}

std::vector<std::string> colouringChoices() {
  std::vector<std::string> names;
  for (auto c : analysis::surfaceColourings()) names.push_back(analysis::surfaceColouringName(c));
  names.push_back(kMeshColours);
  return names;
}

}  // namespace

std::vector<OptionSpec> caseSceneOptions() {
  OptionSpec distanceFrom = withoutDefault(numberOption(
      "distance-from", "L,P,S", 0, -1e6, 1e6, "mm",
      "`--lic-colour distance`: the point (LPS) the distance along each surface starts from"));
  distanceFrom.type = OptionType::NumberList;
  distanceFrom.count = 3;
  return {
      withoutDefault(integerOption("frame", "N", 0, 0, 100000, "", "the frame drawn"),
                     "the frame with the largest vortex volume of the criterion"),
      withoutDefault(choiceOption("criterion",
                                  {analysis::criterionName(analysis::Criterion::Lambda2),
                                   analysis::criterionName(analysis::Criterion::ResidualVorticity)},
                                  "", "whose vortex surfaces are drawn"),
                     "the case's primary criterion"),
      flagOption("no-vortices", "draws the vessel only"),
      flagOption("pathlines",
                 "adds the case's pathlines (pathlines.vtp, from its measurement planes) as "
                 "tubes coloured by speed; not with `--style lic`"),
      choiceOption("pathlines-from", {"planes", "lumen"}, "planes",
                   "`--pathlines`: those from the measurement planes (pathlines.vtp) or from the "
                   "whole vessel (pathlines_lumen.vtp, "
                   "quantification.pathlines.lumen_seed_spacing_mm)"),
      withoutDefault(numberOption("particle-tail-ms", "MS", 0, 1, 1000, "ms",
                                  "`--pathlines`: each pathline's particle at the frame's time "
                                  "with a tail this long (the workstation's animation: 30), a "
                                  "still of the animation"),
                     "the whole pathlines"),
      flagOption(
          "annotate",
          "draws the orientation triad, scale bar, frame time and colour bar into the image"),
      choiceOption("lic-colour", colouringChoices(), "speed",
                   "`lic`: what the colour shows (surface speed, the time of peak speed, the "
                   "distance from `--distance-from`, the vessel wall's shear stress of the frame, "
                   "its time average or its oscillatory shear index) or the meshes' own colours"),
      scalarRange("colour-range", false, "`lic`: the colour scale from blue (LOW) to red (HIGH)",
                  "speed, wss, tawss: 0 to the 99th percentile; peak-time: the cycle; distance: 0 "
                  "to the farthest point; osi: 0 to 0.5"),
      distanceFrom,
      withoutDefault(numberOption("wall-inset", "MM", 0, 0, 50, "mm",
                                  "`lic`: how far inside the lumen the vessel's velocity is "
                                  "sampled"),
                     "one voxel (the smallest spacing)"),
  };
}

std::vector<OptionSpec> cutawayOptions() {
  const AutomaticCutaway d;
  OptionSpec cutaway = textOption("cutaway", std::string(kSearchCutaway) + "|FILE.json",
                                  "`auto` searches cutaways that reveal the vortices; a file "
                                  "draws the cutaways it lists");
  OptionSpec shapes = choiceOption("cutaway-shapes",
                                   {cutShapeName(CutShape::Cuboid), cutShapeName(CutShape::Sphere),
                                    cutShapeName(CutShape::Cylinder)},
                                   cutShapeName(d.shapes.front()),
                                   "`auto`: the primitives placed, comma-separated");
  shapes.type = OptionType::ChoiceList;
  shapes.valueName = "SHAPE[,SHAPE...]";
  shapes.count = static_cast<std::size_t>(render::kMaxCutaways);
  return {
      cutaway,
      shapes,
      integerOption("cutaway-grid", "N", d.gridCells, render::kMinCutawayGridCells,
                    render::kMaxCutawayGridCells, "cells per axis",
                    "`auto`: the grid the primitives' faces lie on (thesis Table 2: 10)"),
      integerOption("cutaway-size", "PIXELS", d.objectiveWidth, 16, 1024, "pixels",
                    "`auto`: the objective image's width (its height in the picture's aspect)"),
      integerOption("seed", "N", static_cast<long long>(d.seed), 0, 1000000000, "",
                    "`auto`: the annealing's random seed"),
      withoutDefault(numberOption("cut-lines", "MM", 0, 0, 20, "mm",
                                  "draws where each cut meets the vessel as an amber band this "
                                  "wide"),
                     "no band"),
      scalarRange("cutaway-wanted", true,
                  "`lic`: also reveals every surface point whose colour value lies in the range",
                  "the vortices only"),
  };
}

AutomaticCutaway automaticCutawayFromOptions(const OptionValues& values) {
  AutomaticCutaway search;
  search.gridCells = values.integer("cutaway-grid");
  search.objectiveWidth = values.integer("cutaway-size");
  search.shapes.clear();
  for (const auto& name : values.names("cutaway-shapes"))
    search.shapes.push_back(parseCutShape(name));
  search.seed = static_cast<std::uint64_t>(values.integer("seed"));
  return search;
}

}  // namespace flowlens::review
