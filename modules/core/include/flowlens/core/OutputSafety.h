#pragma once
// Where a command may write its result: the one place that decides it (docs/cli.md, "Where
// results go"). A result directory is replaced as a whole, so it must never be, hold or lie inside
// the user's input or cache, and it may only replace a directory that FlowLens wrote itself.

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens {

// The file every result directory carries; an existing directory without it is not replaced.
inline constexpr const char* kResultMarkerFile = ".flowlens-output";

// A path that must not be written over, with the name the user knows it by ("input", "--cache").
struct ProtectedPath {
  std::filesystem::path path;
  std::string role;
};

// The absolute path with every symbolic link in its existing part resolved.
std::filesystem::path resolvedPath(const std::filesystem::path& path);

// True when a and b are the same place or one lies inside the other (after resolving links).
bool pathsOverlap(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws InputError, naming `out` and the reason, unless a result directory may be written at
// `out`: not a symbolic link, not an existing file, not overlapping any protected path, and,
// if it exists and is not empty, written by FlowLens (kResultMarkerFile) and removable as a whole.
void checkResultDirectory(const std::filesystem::path& out,
                          const std::vector<ProtectedPath>& protectedPaths);

// Throws InputError unless a result file may be written at `out`: not a directory, not one of the
// protected paths nor inside one that is a file, and, if it exists, a regular file whose first
// bytes are `signature` (so that only a file of the same kind is replaced).
void checkResultFile(const std::filesystem::path& out,
                     const std::vector<ProtectedPath>& protectedPaths,
                     const std::string& signature);

// Throws InputError when `first` and `second` overlap (see pathsOverlap).
void requireApart(const ProtectedPath& first, const ProtectedPath& second);

}  // namespace flowlens
