#include "flowlens/core/AtomicOutput.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>

#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens {
namespace {

constexpr const char* kPartial = ".partial-";

// A name unique within this process and among processes: pid plus a counter.
std::string temporarySuffix() {
  static std::atomic<unsigned> counter{0};
  return kPartial + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

bool processAlive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// Staging directories "<target>.partial-<pid>-<n>[.old]" left by runs that were killed. Only
// names of exactly this form, next to this target, are touched. A ".old" one holds the previous
// result that a killed commit had moved aside: it is put back when the target is missing (and it
// carries the result marker).
void removeStaleStaging(const fs::path& target) {
  const std::string prefix = target.filename().string() + kPartial;
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(ec) || entry.is_symlink(ec)) continue;
    const std::string rest = name.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash)
      continue;
    const long pid = std::stol(rest.substr(0, dash));
    if (pid != ::getpid() && !processAlive(pid)) stale.push_back(entry.path());
  }
  for (const auto& p : stale) {
    const std::string name = p.filename().string();
    if (name.ends_with(".old") && fs::exists(p / kResultMarkerFile, ec) &&
        !fs::exists(target, ec)) {
      fs::rename(p, target, ec);
      if (!ec) continue;
    }
    fs::remove_all(p, ec);
  }
}

// Filesystem failures while setting up an output are the location's fault, not a bug.
template <typename F>
void atOutputLocation(const fs::path& path, F&& action) {
  try {
    action();
  } catch (const fs::filesystem_error& e) {
    throw InputError("cannot write the output " + path.string() + ": " + e.code().message());
  }
}

}  // namespace

void writeFileAtomically(const fs::path& target,
                         const std::function<void(const fs::path&)>& write) {
  const fs::path temp = target.string() + temporarySuffix();
  try {
    write(temp);
    fs::rename(temp, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void writeTextFileAtomically(const fs::path& target, const std::string& text) {
  writeFileAtomically(target, [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      throw InputError("cannot write " + target.string());
    }
  });
}

StagedDirectory::StagedDirectory(fs::path target, const std::vector<ProtectedPath>& protectedPaths)
    : target_(std::move(target)) {
  checkResultDirectory(target_, protectedPaths);
  atOutputLocation(target_, [&] {
    if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
    removeStaleStaging(target_);
    staging_ = target_.string() + temporarySuffix();
    fs::create_directory(staging_);
  });
  std::ofstream marker(staging_ / kResultMarkerFile);
  marker << "Written by FlowLens. FlowLens replaces this directory as a whole when it writes a "
            "new result here.\n";
  if (!marker) throw InputError("cannot write the output " + target_.string());
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedDirectory::commit() {
  // The target may have changed during the run: check again before touching it.
  checkResultDirectory(target_, {});
  // rename() cannot replace a non-empty directory: move the old one aside first, and delete it
  // only once the new one carries the name. Should that deletion fail after all, the next run
  // into this target removes the leftover (its process is gone).
  fs::path previous;
  atOutputLocation(target_, [&] {
    if (fs::exists(target_)) {
      previous = target_.string() + temporarySuffix() + ".old";
      fs::rename(target_, previous);
    }
    try {
      fs::rename(staging_, target_);
    } catch (...) {
      std::error_code ignored;
      if (!previous.empty()) fs::rename(previous, target_, ignored);
      throw;
    }
  });
  committed_ = true;
  std::error_code ignored;
  if (!previous.empty()) fs::remove_all(previous, ignored);
}

}  // namespace flowlens
