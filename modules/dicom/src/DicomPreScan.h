#pragma once
// Internal: a check of a file's DICOM element structure before DCMTK parses it. DCMTK reads
// nested sequences by recursion and believes declared lengths, so a crafted file can overflow the
// stack, or make it parse billions of empty elements or read gigabytes of pixel data. This walk
// visits element headers only (values are skipped; a deflated data set is inflated first), keeps
// its own stack, and stops at the first problem.

#include <cstddef>
#include <filesystem>
#include <string>

namespace flowlens::dicom::detail {

struct PreScanLimits {
  int maxSequenceDepth = 32;            // real studies nest a handful of levels
  std::size_t maxElements = 2'000'000;  // an Enhanced MR file of 4,000 frames has ~300,000
  std::size_t maxInflatedBytes = std::size_t{1} << 30;  // a deflated data set, inflated
  std::size_t maxInflationRatio = 200;  // deflated images shrink 2-10 times; zeros 1,000 times
};

struct PreScanResult {
  std::string problem;       // empty: the file may be given to DCMTK
  bool hasPreamble = false;  // "DICM" at byte 128: a DICOM Part 10 file
};

// A whole file's bytes, read only: files up to 8 MiB are read into a buffer of the calling thread
// (so one FileBytes at a time per thread), larger ones (multi-frame objects) memory-mapped.
class FileBytes {
 public:
  explicit FileBytes(const std::filesystem::path& file);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  const unsigned char* data() const { return data_; }  // nullptr when unreadable or empty
  std::size_t size() const { return size_; }
  bool opened() const { return fd_ >= 0; }
  bool mapped() const { return mapped_; }

 private:
  static constexpr std::size_t kReadLimit = std::size_t{8} << 20;
  bool readAll(unsigned char* to) const;
  int fd_ = -1;
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

// A deflated data set is inflated (up to maxInflatedBytes) and walked the same way.
PreScanResult preScanDicomBytes(const FileBytes& bytes, const PreScanLimits& limits = {});

}  // namespace flowlens::dicom::detail
