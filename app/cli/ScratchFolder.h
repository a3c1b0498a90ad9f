#pragma once
// A private scratch folder in the temporary directory (mkdtemp: a new name, mode 0700, never
// one that someone else made), removed with everything in it whatever happens.

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "flowlens/core/Error.h"

namespace flowlens::cli {

class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& purpose) {
    std::string name =
        (std::filesystem::temp_directory_path() / ("flowlens-" + purpose + "-XXXXXX")).string();
    if (!::mkdtemp(name.data()))
      throw InputError("cannot make a scratch folder in " +
                       std::filesystem::temp_directory_path().string());
    path_ = name;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace flowlens::cli
