// libFuzzer target: one input = one file scanned as DICOM, then planned and decoded as a study.

#include <dcmtk/oflog/oflog.h>

#include <cstdint>

#include "FuzzInput.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/Progress.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/dicom/StudyScanner.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  OFLog::configure(OFLogger::FATAL_LOG_LEVEL);  // DCMTK's warnings about malformed input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = flowlens::fuzz::writeInput(data, size, "input.dcm");
  try {
    flowlens::dicom::ScanResult scan = flowlens::dicom::scanDirectory(file, flowlens::Progress{});
    if (scan.images.empty()) return 0;
    const flowlens::dicom::ImportOptions options;
    const auto plan = flowlens::dicom::planImport(scan, options);
    const auto series = flowlens::dicom::decodeImport(scan, plan, options, flowlens::Progress{});
    (void)series;
  } catch (const flowlens::InputError&) {
    // Rejected input: the expected outcome. Any other exception escapes and aborts (a bug).
  }
  return 0;
}
