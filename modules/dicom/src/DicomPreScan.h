#pragma once
// Internal: a check of a file's DICOM element structure before DCMTK parses it. DCMTK reads
// nested sequences by recursion and believes declared lengths, so a crafted file can overflow the
// stack, or make it parse billions of empty elements or read gigabytes of pixel data. This walk
// visits element headers only (values are skipped, the file is memory-mapped), keeps its own
// stack, and stops at the first problem.

#include <cstddef>
#include <filesystem>
#include <string>

namespace flowlens::dicom::detail {

struct PreScanLimits {
  int maxSequenceDepth = 32;            // real studies nest a handful of levels
  std::size_t maxElements = 2'000'000;  // an Enhanced MR file of 4,000 frames has ~300,000
};

struct PreScanResult {
  std::string problem;       // empty: the file may be given to DCMTK
  bool hasPreamble = false;  // "DICM" at byte 128: a DICOM Part 10 file
};

// Deflated files cannot be walked without inflating them; they pass unchecked.
PreScanResult preScanDicomFile(const std::filesystem::path& file, const PreScanLimits& limits = {});

}  // namespace flowlens::dicom::detail
