#pragma once
// A progress line on stderr: rewritten in place on a terminal, one line per 10 % otherwise.

#include "flowlens/core/Progress.h"

namespace flowlens::cli {

Progress makeProgressLine(bool quiet);

}  // namespace flowlens::cli
