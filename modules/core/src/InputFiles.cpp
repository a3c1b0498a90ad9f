#include "flowlens/core/InputFiles.h"

#include <algorithm>

#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens {
namespace {

const char* kindName(fs::file_type type) {
  switch (type) {
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    case fs::file_type::not_found:
      return "a broken link";
    default:
      return "not a regular file";
  }
}

}  // namespace

InputFileList listInputFiles(const fs::path& root) {
  std::error_code ec;
  const auto rootStatus = fs::status(root, ec);
  if (!fs::exists(rootStatus)) throw InputError("input not found: " + root.string());
  InputFileList out;
  if (fs::is_regular_file(rootStatus)) {
    out.files.push_back(root);
    return out;
  }
  if (!fs::is_directory(rootStatus))
    throw InputError("input " + root.string() + " is " + kindName(rootStatus.type()) +
                     ", not a file or directory");
  // Our own walk (not recursive_directory_iterator): an unreadable directory costs a warning,
  // not the rest of the walk.
  struct Pending {
    fs::path dir;
    int depth;
  };
  std::vector<Pending> pending{{root, 0}};
  while (!pending.empty()) {
    const Pending current = pending.back();
    pending.pop_back();
    fs::directory_iterator it(current.dir, ec);
    if (ec) {
      out.warnings.push_back("cannot read directory " + current.dir.string() + " (" + ec.message() +
                             "): skipped");
      continue;
    }
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path& p = it->path();
      if (it->is_symlink(ec) && fs::is_directory(p, ec)) continue;
      const auto status = it->status(ec);
      if (fs::is_directory(status)) {
        if (current.depth + 1 > kMaxInputDirectoryDepth) {
          out.warnings.push_back("directory " + p.string() + " is nested more than " +
                                 std::to_string(kMaxInputDirectoryDepth) +
                                 " levels below the input: not read");
        } else {
          pending.push_back({p, current.depth + 1});
        }
      } else if (fs::is_regular_file(status)) {
        out.files.push_back(p);
      } else {
        out.warnings.push_back(p.string() + " is " + kindName(status.type()) + ": skipped");
      }
    }
    if (ec)
      out.warnings.push_back("cannot read directory " + current.dir.string() + " (" + ec.message() +
                             "): partly skipped");
  }
  std::sort(out.files.begin(), out.files.end());
  std::sort(out.warnings.begin(), out.warnings.end());
  return out;
}

}  // namespace flowlens
