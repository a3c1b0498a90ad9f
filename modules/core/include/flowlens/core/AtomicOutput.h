#pragma once
// Outputs that appear complete or not at all: write to a temporary name, then rename.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "flowlens/core/OutputSafety.h"

namespace flowlens {

// Calls write(tempPath) with a temporary path next to `target`, then renames it onto `target`.
// If write throws, the temporary file is removed and the exception propagates; `target` is left
// as it was.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path&)>& write);

// Writes text to `target` atomically.
void writeTextFileAtomically(const std::filesystem::path& target, const std::string& text);

// A directory that is filled under a temporary name and renamed onto its final name by commit().
// If the object is destroyed without commit() (a failed run), the staging directory is deleted,
// so no half-written result ever carries the final name. The constructor checks the target with
// checkResultDirectory (InputError when it may not be written), removes the staging directories
// of earlier runs whose process is gone (restoring a previous result that such a run had moved
// aside but not replaced), and writes kResultMarkerFile into the new directory. commit()
// replaces an existing target, which the constructor has checked to be an earlier result.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target,
                           const std::vector<ProtectedPath>& protectedPaths = {});
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // where to write now
  const std::filesystem::path& target() const { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace flowlens
