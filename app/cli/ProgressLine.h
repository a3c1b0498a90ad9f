#pragma once
// A progress line on stderr (rewritten in place on a terminal, one line per 10 % otherwise) and
// cancellation on SIGINT / SIGTERM: the signal raises the Progress cancel flag, the running
// operation stops at its next check, staged outputs are removed, and the CLI exits with 130.

#include "flowlens/core/Progress.h"

namespace flowlens::cli {

Progress makeProgressLine(bool quiet);

}  // namespace flowlens::cli
