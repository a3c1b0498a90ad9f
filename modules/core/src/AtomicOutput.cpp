#include "flowlens/core/AtomicOutput.h"

#include <unistd.h>

#include <atomic>
#include <fstream>

#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens {
namespace {

// A name unique within this process and among processes: pid plus a counter.
std::string temporarySuffix() {
  static std::atomic<unsigned> counter{0};
  return ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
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

StagedDirectory::StagedDirectory(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) {
    fs::create_directories(target_.parent_path());
  }
  staging_ = target_.string() + temporarySuffix();
  fs::create_directories(staging_);
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagedDirectory::commit() {
  // rename() cannot replace a non-empty directory: move the old one aside first, and delete it
  // only once the new one carries the name.
  fs::path previous;
  if (fs::exists(target_)) {
    previous = target_.string() + temporarySuffix() + ".old";
    fs::rename(target_, previous);
  }
  fs::rename(staging_, target_);
  committed_ = true;
  if (!previous.empty()) {
    fs::remove_all(previous);
  }
}

}  // namespace flowlens
