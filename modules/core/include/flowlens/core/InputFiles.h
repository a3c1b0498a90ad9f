#pragma once
// The files an input path stands for: one walk of a study directory for every reader (the DICOM
// scanner, the cache fingerprint), with the same limits and the same warnings everywhere.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens {

// Directories nested deeper than this below an input are not read (a warning says where).
inline constexpr int kMaxInputDirectoryDepth = 64;

struct InputFileList {
  std::vector<std::filesystem::path> files;  // regular files (or links to them), sorted
  std::vector<std::string> warnings;         // what was passed over, with its path
};

// A regular file stands for itself; a directory for the regular files below it. Not followed:
// links to directories (no cycles). Passed over with a warning: FIFOs, sockets and devices (a
// read would block or never end), directories that cannot be read, and anything deeper than
// kMaxInputDirectoryDepth. Throws InputError when `root` does not exist or is neither.
InputFileList listInputFiles(const std::filesystem::path& root);

}  // namespace flowlens
