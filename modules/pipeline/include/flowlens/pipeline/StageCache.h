#pragma once
// A cache of stage results on disk, so that changing a late parameter does not redo the early
// stages. An entry is a directory named after a key that hashes everything the stage's result
// depends on: the input files (path, size, modification time), the parameters of the stage and
// of every stage before it, and the cache format version. Each entry carries a manifest of its
// files' sizes and content hashes, checked whenever the entry is used.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace flowlens::pipeline {

// A 64-bit hash (ContentHash) of the input's regular files (relative path, size, modification
// time), in path order, as 16 hex digits. Throws InputError when the input does not exist.
std::string inputFingerprint(const std::filesystem::path& input);

// The key of a stage: a hash of its name, the previous stage's key and its parameters.
std::string stageKey(const std::string& stage, const std::string& previousKey,
                     const nlohmann::json& parameters);

struct CacheLookup {
  std::optional<std::filesystem::path> entry;  // an intact entry
  std::string warning;                         // set when a damaged entry was discarded
};

class StageCache {
 public:
  static constexpr std::uintmax_t kDefaultMaxBytes = 8ull << 30;  // 8 GiB

  // No directory: a disabled cache (lookups miss, stores do nothing). After each store the
  // least recently used entries are removed until the cache holds at most `maxBytes`.
  explicit StageCache(std::optional<std::filesystem::path> directory,
                      std::uintmax_t maxBytes = kDefaultMaxBytes);
  bool enabled() const { return directory_.has_value(); }

  // The entry's directory when it exists, is complete and every file matches its manifest; marks
  // it as just used. A damaged entry is removed and reported in `warning`.
  CacheLookup find(const std::string& stage, const std::string& key) const;
  const std::optional<std::filesystem::path>& directory() const { return directory_; }
  // Copies `files` (paths relative to `from`, directories copied recursively) into a new entry,
  // atomically (a staged directory). A failure to store is not an error of the run: it returns
  // false and the caller warns.
  bool store(const std::string& stage, const std::string& key, const std::filesystem::path& from,
             const std::vector<std::string>& files) const;

 private:
  std::filesystem::path entry(const std::string& stage, const std::string& key) const;
  void evict(const std::filesystem::path& keep) const;
  std::optional<std::filesystem::path> directory_;
  std::uintmax_t maxBytes_;
};

// The default cache directory: $XDG_CACHE_HOME/flowlens, else $HOME/.cache/flowlens; nullopt
// when neither is set.
std::optional<std::filesystem::path> defaultCacheDirectory();

// Copies the listed files (relative to `from`) into `to`, creating directories: as hard links
// where the file system allows, else as copies.
void copyStageFiles(const std::filesystem::path& from, const std::filesystem::path& to,
                    const std::vector<std::string>& files);

}  // namespace flowlens::pipeline
