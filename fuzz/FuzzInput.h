#pragma once
// Shared by the file fuzzers: writes each input to one reused file in a per-process temp folder.

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace flowlens::fuzz {

// Removes the folders of fuzzer processes that have ended without cleaning up (a crash, a kill,
// libFuzzer's _Exit).
inline void removeStaleFolders(const std::filesystem::path& parent) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("flowlens-fuzz-", 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + 14, &end, 10);
    if (pid <= 0 || *end != '\0' || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
      continue;
    std::filesystem::remove_all(entry.path(), ec);
  }
}

// The folder /tmp/flowlens-fuzz-<pid>/ (created once, removed at normal exit). The path is never
// destroyed, so that the exit handler can still use it after static destructors have run.
inline const std::filesystem::path& tempFolder() {
  static const std::filesystem::path* const folder = [] {
    const auto parent = std::filesystem::temp_directory_path();
    removeStaleFolders(parent);
    auto* dir = new std::filesystem::path(
        parent / ("flowlens-fuzz-" + std::to_string(static_cast<long>(::getpid()))));
    std::filesystem::create_directories(*dir);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(tempFolder(), ignored);
    });
    return dir;
  }();
  return *folder;
}

// Replaces the file `name` in tempFolder() with the input bytes and returns its path.
inline std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size,
                                        const std::string& name) {
  const auto file = tempFolder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness cannot write its input (disk full?)
  return file;
}

}  // namespace flowlens::fuzz
