#pragma once
// Child processes: this program again (the cohort's case jobs and the report's renders go
// through the same commands a user types), or another program found on PATH.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::cli {

// Runs flowlens-cli with `arguments`, its output and errors into `logFile`: "" when it exits
// with 0, else its exit status (or the signal that ended it) and its first message.
std::string runSelf(const std::vector<std::string>& arguments,
                    const std::filesystem::path& logFile);
// The same for `program` (looked up on PATH; its arguments[0] is `program`).
std::string runProgram(const std::string& program, const std::vector<std::string>& arguments,
                       const std::filesystem::path& logFile);

}  // namespace flowlens::cli
