#include "flowlens/pipeline/StageCache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {
namespace {

// Bump when the files a stage stores change meaning.
constexpr int kCacheFormat = 1;

class Fnv1a {
 public:
  void add(const std::string& text) {
    for (unsigned char c : text) {
      hash_ ^= c;
      hash_ *= 1099511628211ull;
    }
    add0();
  }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(hash_));
    return out;
  }

 private:
  void add0() { hash_ = (hash_ ^ 0xffu) * 1099511628211ull; }  // separator between fields
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::string inputFingerprint(const fs::path& input) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError("no such input: " + input.string());
  std::vector<std::string> records;
  auto record = [&](const fs::path& file, const std::string& relative) {
    const auto size = fs::file_size(file, ec);
    const auto time = fs::last_write_time(file, ec).time_since_epoch().count();
    records.push_back(relative + "|" + std::to_string(size) + "|" + std::to_string(time));
  };
  if (fs::is_regular_file(input)) {
    record(input, input.filename().string());
  } else {
    for (auto it = fs::recursive_directory_iterator(
             input, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      if (it->is_regular_file(ec)) record(it->path(), fs::relative(it->path(), input).string());
    }
  }
  std::sort(records.begin(), records.end());
  Fnv1a hash;
  hash.add(fs::absolute(input).lexically_normal().string());
  for (const auto& r : records) hash.add(r);
  return hash.hex();
}

std::string stageKey(const std::string& stage, const std::string& previousKey,
                     const nlohmann::json& parameters) {
  Fnv1a hash;
  hash.add(std::to_string(kCacheFormat));
  hash.add(stage);
  hash.add(previousKey);
  hash.add(parameters.dump());
  return hash.hex();
}

StageCache::StageCache(std::optional<fs::path> directory, std::uintmax_t maxBytes)
    : directory_(std::move(directory)), maxBytes_(maxBytes) {}

fs::path StageCache::entry(const std::string& stage, const std::string& key) const {
  return *directory_ / (stage + "-" + key);
}

std::optional<fs::path> StageCache::find(const std::string& stage, const std::string& key) const {
  if (!directory_) return std::nullopt;
  const fs::path e = entry(stage, key);
  std::error_code ec;
  // Entries appear by rename of a complete staging directory, so existence means complete.
  if (!fs::is_directory(e, ec)) return std::nullopt;
  fs::last_write_time(e, fs::file_time_type::clock::now(), ec);  // recency for eviction
  return e;
}

void copyStageFiles(const fs::path& from, const fs::path& to,
                    const std::vector<std::string>& files) {
  for (const auto& f : files) {
    const fs::path target = to / f;
    fs::create_directories(target.parent_path());
    // Hard links where the file system allows (no copy of hundreds of MB): FlowLens never writes
    // a file in place (always a new file renamed over it), so sharing the inode is safe.
    std::error_code linkError;
    fs::copy(from / f, target,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing |
                 fs::copy_options::create_hard_links,
             linkError);
    if (linkError)
      fs::copy(from / f, target,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
}

bool StageCache::store(const std::string& stage, const std::string& key, const fs::path& from,
                       const std::vector<std::string>& files) const {
  if (!directory_) return false;
  try {
    fs::create_directories(*directory_);
    StagedDirectory staged(entry(stage, key));
    copyStageFiles(from, staged.path(), files);
    staged.commit();
    evict(entry(stage, key));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void StageCache::evict(const fs::path& keep) const {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uintmax_t bytes = 0;
  };
  std::vector<Entry> entries;
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(*directory_, ec)) {
    // Only complete entries ("stage-key"); staging directories carry a ".partial" suffix.
    if (!d.is_directory(ec) || d.path().filename().string().find(".partial") != std::string::npos)
      continue;
    Entry e{d.path(), fs::last_write_time(d.path(), ec)};
    for (const auto& f : fs::recursive_directory_iterator(d.path(), ec))
      if (f.is_regular_file(ec)) e.bytes += f.file_size(ec);
    total += e.bytes;
    entries.push_back(std::move(e));
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const auto& e : entries) {
    if (total <= maxBytes_) break;
    if (e.path == keep) continue;
    fs::remove_all(e.path, ec);
    if (!ec) total -= e.bytes;
  }
}

std::optional<fs::path> defaultCacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "flowlens";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "flowlens";
  return std::nullopt;
}

}  // namespace flowlens::pipeline
