#pragma once
// Running this program again, as a child process: the cohort's case jobs and the report's
// renders go through the same commands a user types.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::cli {

// Runs flowlens-cli with `arguments`, its output and errors into `logFile`: "" when it exits
// with 0, else its exit status (or the signal that ended it).
std::string runSelf(const std::vector<std::string>& arguments,
                    const std::filesystem::path& logFile);

}  // namespace flowlens::cli
