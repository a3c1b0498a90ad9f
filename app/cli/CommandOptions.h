#pragma once
// The options each flowlens-cli command accepts: the one list that the parser enforces and that
// a test compares with the usage text and docs/cli.md. process' parameters come from the
// parameter schema (pipeline/ParameterSchema.h).

#include <map>
#include <set>
#include <string>
#include <vector>

#include "flowlens/pipeline/ParameterSchema.h"

namespace flowlens::cli {

struct CommandOptions {
  std::set<std::string> values;  // --name VALUE
  std::set<std::string> flags;   // --name
};

inline const std::map<std::string, CommandOptions>& commandOptions() {
  static const std::set<std::string> importValues = {"venc", "flip", "permute", "study",
                                                     "magnitude-series"};
  auto with = [](std::set<std::string> base, const std::vector<std::string>& more) {
    base.insert(more.begin(), more.end());
    return base;
  };
  // process: the options the parameter schema makes, besides the run's own.
  const auto schemaValues = pipeline::cliValueOptions();
  const auto schemaFlags = pipeline::cliFlagOptions();
  static const std::map<std::string, CommandOptions> table = {
      {"phantom",
       {{"out", "style", "variant", "shape", "size", "spacing", "frames", "orientation", "tilt-deg",
         "venc", "peak-velocity", "snr", "eddy-order", "eddy-amplitude", "fold-over-rows", "seed",
         "rr-interval"},
        {"quiet", "no-air"}}},
      {"info", {importValues, {"json", "quiet", "strict-encoding"}}},
      {"import", {with(importValues, {"out"}), {"quiet", "strict-encoding"}}},
      {"process",
       {with(with(importValues, {"out", "params", "cache", "cache-max-gb"}), schemaValues),
        with({"quiet", "no-cache"}, schemaFlags)}},
      {"parameters", {{}, {"quiet"}}},
      {"cohort",
       {{"out", "jobs", "params", "cache", "emit"}, {"quiet", "no-cache", "tables-only"}}},
      {"report", {{"out", "pdf"}, {"anonymise", "no-renders", "quiet"}}},
      {"regress",
       {{"baseline", "params", "tolerances", "junit", "cache"}, {"update-baseline", "quiet"}}},
      {"render",
       {{"out",
         "style",
         "view",
         "azimuth",
         "elevation",
         "zoom",
         "size",
         "frame",
         "criterion",
         "context",
         "s",
         "iterations",
         "lambda-alpha",
         "lambda-beta",
         "lambda-gamma",
         "profile",
         "p",
         "alpha-init",
         "opacity",
         "spot-size",
         "lic-iterations",
         "contrast",
         "silhouette",
         "lic-colour",
         "colour-range",
         "distance-from",
         "wall-inset",
         "cutaway",
         "cutaway-shapes",
         "cutaway-grid",
         "cutaway-size",
         "seed",
         "cut-lines",
         "cutaway-wanted"},
        {"no-vortices", "annotate", "quiet"}}},
  };
  return table;
}

}  // namespace flowlens::cli
