#include <chrono>

#include "Stages.h"

namespace fs = std::filesystem;

namespace flowlens::pipeline::detail {

StageRun cachedStage(const std::string& stage, const std::string& key, const StageCache& cache,
                     const fs::path& out, const std::vector<std::string>& files,
                     const std::function<void()>& compute) {
  const auto start = std::chrono::steady_clock::now();
  StageRun run;
  run.key = key;
  std::vector<std::string> present;
  const CacheLookup lookup = cache.find(stage, key);
  run.cacheWarning = lookup.warning;
  if (lookup.entry) {
    for (const auto& f : files)
      if (fs::exists(*lookup.entry / f)) present.push_back(f);
    copyStageFiles(*lookup.entry, out, present);
    run.fromCache = true;
  } else {
    compute();
    for (const auto& f : files)
      if (fs::exists(out / f)) present.push_back(f);
    run.cacheStoreFailed = cache.enabled() && !cache.store(stage, key, out, present);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace flowlens::pipeline::detail
