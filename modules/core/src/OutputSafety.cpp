#include "flowlens/core/OutputSafety.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens {
namespace {

bool isInside(const fs::path& inner, const fs::path& outer) {
  auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

// The first directory below (and including) `dir` whose entries cannot be removed by this
// process, or an empty path. Symbolic links are not followed: removing a link removes only it.
fs::path firstUnremovable(const fs::path& dir) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return dir;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec) && !it->is_symlink(ec) &&
        ::access(it->path().c_str(), W_OK | X_OK) != 0)
      return it->path();
  }
  if (ec) return dir;
  return {};
}

}  // namespace

fs::path resolvedPath(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) throw InputError("cannot resolve the path '" + path.string() + "': " + ec.message());
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  if (ec) throw InputError("cannot resolve the path '" + path.string() + "': " + ec.message());
  return resolved;
}

bool pathsOverlap(const fs::path& a, const fs::path& b) {
  const fs::path ra = resolvedPath(a), rb = resolvedPath(b);
  return isInside(ra, rb) || isInside(rb, ra);
}

void requireApart(const ProtectedPath& first, const ProtectedPath& second) {
  const fs::path a = resolvedPath(first.path), b = resolvedPath(second.path);
  if (a == b)
    throw InputError(first.role + " " + first.path.string() + " is the same place as the " +
                     second.role + " " + second.path.string());
  if (isInside(a, b))
    throw InputError(first.role + " " + first.path.string() + " lies inside the " + second.role +
                     " " + second.path.string());
  if (isInside(b, a))
    throw InputError(first.role + " " + first.path.string() + " contains the " + second.role + " " +
                     second.path.string());
}

void checkResultDirectory(const fs::path& out, const std::vector<ProtectedPath>& protectedPaths) {
  const std::string name = "output directory " + out.string();
  std::error_code ec;
  const auto status = fs::symlink_status(out, ec);
  if (fs::is_symlink(status))
    throw InputError(name + " is a symbolic link; name the directory itself");
  if (fs::exists(status) && !fs::is_directory(status))
    throw InputError(name + " exists and is not a directory; it is never replaced");
  for (const auto& p : protectedPaths) requireApart({out, "output directory"}, p);
  if (!fs::is_directory(status) || fs::is_empty(out, ec)) return;
  if (!fs::exists(out / kResultMarkerFile))
    throw InputError(name + " exists and was not written by FlowLens (it has no " +
                     std::string(kResultMarkerFile) +
                     "); FlowLens replaces a result directory as a whole, so choose a new or "
                     "empty directory");
  if (const fs::path blocked = firstUnremovable(out); !blocked.empty())
    throw InputError(name + " holds an earlier result that cannot be replaced: " +
                     blocked.string() + " is not writable");
}

void checkResultFile(const fs::path& out, const std::vector<ProtectedPath>& protectedPaths,
                     const std::string& signature) {
  const std::string name = "output file " + out.string();
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw InputError(name + " is a directory; name a file");
  for (const auto& p : protectedPaths)
    if (resolvedPath(out) == resolvedPath(p.path))
      throw InputError(name + " is the " + p.role + " " + p.path.string());
  if (!fs::exists(out, ec)) return;
  if (!fs::is_regular_file(out, ec))
    throw InputError(name + " exists and is not a regular file; it is never replaced");
  std::ifstream in(out, std::ios::binary);
  std::string head(signature.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!in || head != signature)
    throw InputError(name +
                     " exists and is not a file of the kind this command writes; it is "
                     "never replaced");
}

}  // namespace flowlens
