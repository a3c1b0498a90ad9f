#include "flowlens/pipeline/StageCache.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/ContentHash.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/InputFiles.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline {
namespace {

// Bump when the files a stage stores change meaning. 2: entries carry a manifest.
constexpr int kCacheFormat =
    3;  // 3: the eddy report says whether it was applied; the mask clean-up
constexpr const char* kManifestFile = "manifest.json";

// Entry names are "<stage>-<16 hex digits>"; nothing else in the cache directory is touched.
bool isEntryName(const std::string& name) {
  const auto dash = name.rfind('-');
  return dash != std::string::npos && dash > 0 && name.size() == dash + 17 &&
         name.find_first_not_of("0123456789abcdef", dash + 1) == std::string::npos;
}

// Every regular file of an entry except its bookkeeping, relative to the entry.
std::vector<std::string> entryFiles(const fs::path& entry) {
  std::vector<std::string> files;
  for (const auto& f : listInputFiles(entry).files) {
    const std::string relative = fs::relative(f, entry).string();
    if (relative != kManifestFile && relative != kResultMarkerFile) files.push_back(relative);
  }
  return files;
}

nlohmann::json manifestOf(const fs::path& entry) {
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : entryFiles(entry))
    files.push_back({{"path", f},
                     {"bytes", fs::file_size(entry / f)},
                     {"content_hash", fileContentHash(entry / f)}});
  return {{"format", kCacheFormat}, {"files", files}};
}

// Why the entry cannot be trusted, or an empty string when every file is as it was stored.
std::string entryDamage(const fs::path& entry) {
  std::ifstream in(entry / kManifestFile);
  const auto manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object() ||
      manifest.value("format", 0) != kCacheFormat)
    return "its manifest is missing or unreadable";
  try {
    std::vector<std::string> listed;
    for (const auto& f : manifest.at("files")) {
      const fs::path file = entry / f.at("path").get<std::string>();
      listed.push_back(f.at("path").get<std::string>());
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) return file.string() + " is missing";
      if (fs::file_size(file, ec) != f.at("bytes").get<std::uintmax_t>())
        return file.string() + " changed size";
      if (fileContentHash(file) != f.at("content_hash").get<std::string>())
        return file.string() + " changed content";
    }
    std::sort(listed.begin(), listed.end());
    if (listed != entryFiles(entry)) return "it holds files its manifest does not list";
  } catch (const std::exception& e) {
    return std::string("its manifest cannot be checked (") + e.what() + ")";
  }
  return {};
}

}  // namespace

std::string inputFingerprint(const fs::path& input) {
  std::vector<std::string> records;
  std::error_code ec;
  const auto list = listInputFiles(input);
  for (const auto& file : list.files) {
    const auto size = fs::file_size(file, ec);
    const auto time = fs::last_write_time(file, ec).time_since_epoch().count();
    const std::string relative =
        file == input ? input.filename().string() : fs::relative(file, input).string();
    records.push_back(relative + "|" + std::to_string(size) + "|" + std::to_string(time));
  }
  std::sort(records.begin(), records.end());
  ContentHash hash;
  hash.addField(fs::absolute(input).lexically_normal().string());
  for (const auto& r : records) hash.addField(r);
  return hash.hex();
}

std::string stageKey(const std::string& stage, const std::string& previousKey,
                     const nlohmann::json& parameters) {
  ContentHash hash;
  hash.addField(std::to_string(kCacheFormat));
  hash.addField(FLOWLENS_VERSION);  // another version may compute another result
  hash.addField(stage);
  hash.addField(previousKey);
  hash.addField(parameters.dump());
  return hash.hex();
}

StageCache::StageCache(std::optional<fs::path> directory, std::uintmax_t maxBytes)
    : directory_(std::move(directory)), maxBytes_(maxBytes) {}

fs::path StageCache::entry(const std::string& stage, const std::string& key) const {
  return *directory_ / (stage + "-" + key);
}

CacheLookup StageCache::find(const std::string& stage, const std::string& key) const {
  CacheLookup lookup;
  if (!directory_) return lookup;
  const fs::path e = entry(stage, key);
  std::error_code ec;
  // Entries appear by rename of a complete staging directory, so existence means complete; the
  // manifest says whether anything changed since.
  if (!fs::is_directory(e, ec)) return lookup;
  if (const std::string damage = entryDamage(e); !damage.empty()) {
    fs::remove_all(e, ec);
    lookup.warning = "the cached " + stage + " result " + e.string() + " was damaged (" + damage +
                     "): discarded and computed again";
    return lookup;
  }
  fs::last_write_time(e, fs::file_time_type::clock::now(), ec);  // recency for eviction
  lookup.entry = e;
  return lookup;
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
    writeTextFileAtomically(staged.path() / kManifestFile, manifestOf(staged.path()).dump(1));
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
    // Only complete entries ("stage-key"); staging directories carry a ".partial" suffix, and
    // anything else a user put here is not ours to remove.
    if (!d.is_directory(ec) || d.is_symlink(ec) || !isEntryName(d.path().filename().string()))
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
