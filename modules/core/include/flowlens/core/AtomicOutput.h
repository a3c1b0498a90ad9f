#pragma once
// Outputs that appear complete or not at all: write to a temporary name, then rename.

#include <filesystem>
#include <functional>
#include <string>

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
// so no half-written result ever carries the final name. commit() replaces an existing target.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path target);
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
