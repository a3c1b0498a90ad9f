#pragma once
// Internal: a check of a file's DICOM element structure before DCMTK parses it. DCMTK reads
// nested sequences by recursion and believes declared lengths, so a crafted file can overflow the
// stack, or make it parse billions of empty elements or read gigabytes of pixel data. This walk
// visits element headers only (values are skipped, the file is memory-mapped; a deflated data set
// is inflated first), keeps its own stack, and stops at the first problem.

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

// A deflated data set is inflated (up to maxInflatedBytes) and walked the same way.
PreScanResult preScanDicomFile(const std::filesystem::path& file, const PreScanLimits& limits = {});

}  // namespace flowlens::dicom::detail
