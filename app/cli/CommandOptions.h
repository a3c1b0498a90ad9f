#pragma once
// The options each flowlens-cli command accepts: the one list that the parser enforces and that
// a test compares with the usage text and docs/cli.md.

#include <map>
#include <set>
#include <string>

namespace flowlens::cli {

struct CommandOptions {
  std::set<std::string> values;  // --name VALUE
  std::set<std::string> flags;   // --name
};

inline const std::map<std::string, CommandOptions>& commandOptions() {
  static const std::set<std::string> importValues = {"venc", "flip", "permute", "study",
                                                     "magnitude-series"};
  auto with = [](std::set<std::string> base, std::initializer_list<std::string> more) {
    base.insert(more);
    return base;
  };
  static const std::map<std::string, CommandOptions> table = {
      {"phantom",
       {{"out", "style", "variant", "shape", "size", "spacing", "frames", "orientation", "tilt-deg",
         "venc", "peak-velocity", "snr", "eddy-order", "eddy-amplitude", "fold-over-rows", "seed",
         "rr-interval"},
        {"quiet", "no-air"}}},
      {"info", {importValues, {"json", "quiet", "strict-encoding"}}},
      {"import", {with(importValues, {"out"}), {"quiet", "strict-encoding"}}},
      {"process",
       {with(importValues, {"out",
                            "params",
                            "cache",
                            "cache-max-gb",
                            "unwrap",
                            "eddy-order",
                            "temporal-weight",
                            "signal-fraction",
                            "threshold",
                            "threshold-parameter",
                            "filter",
                            "pod-modes",
                            "pod-energy",
                            "gaussian-sigma",
                            "derivatives",
                            "derivative-sigma",
                            "lambda2-level",
                            "false-alarm-rate",
                            "seed-fraction",
                            "extent-fraction",
                            "rr-interval",
                            "plane",
                            "last-stage"}),
        {"quiet", "no-robust", "no-cache", "no-residual-vorticity", "core-lines",
         "strict-encoding"}}},
      {"render",
       {{"out", "style", "view", "azimuth", "elevation", "zoom", "size", "frame", "criterion",
         "context", "s", "iterations", "lambda-alpha", "lambda-beta", "lambda-gamma", "profile",
         "p", "alpha-init", "opacity"},
        {"no-vortices", "quiet"}}},
  };
  return table;
}

}  // namespace flowlens::cli
