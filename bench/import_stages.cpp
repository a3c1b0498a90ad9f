// Times each stage of a DICOM import (scan headers, plan, decode pixels, encoding-direction
// check, export .vti) on a study directory, as flowlens-cli import runs them. Used by
// bench/import_vs_dcm2niix.sh; prints one line per stage, in seconds.

#include <chrono>
#include <filesystem>
#include <iostream>

#include "flowlens/analysis/EncodingCheck.h"
#include "flowlens/dicom/FlowImporter.h"
#include "flowlens/io/StudyExport.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: import_stages DICOM_DIR [EXPORT_DIR]\n";
    return 2;
  }
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto t0 = Clock::now();
  flowlens::dicom::ScanResult scan = flowlens::dicom::scanDirectory(argv[1]);
  const auto t1 = Clock::now();
  const auto plan = flowlens::dicom::planImport(scan, {});
  const auto t2 = Clock::now();
  const auto series = flowlens::dicom::decodeImport(scan, plan, {});
  const auto t3 = Clock::now();
  flowlens::analysis::checkEncoding(series);
  const auto t4 = Clock::now();
  std::cout << "files            " << scan.filesSeen << "\n"
            << "scan headers  s  " << seconds(t0, t1) << "\n"
            << "plan          s  " << seconds(t1, t2) << "\n"
            << "decode pixels s  " << seconds(t2, t3) << "\n"
            << "encoding check s " << seconds(t3, t4) << "\n";
  if (argc > 2) {
    flowlens::io::exportStudy(series, argv[2]);
    std::cout << "export .vti    s  " << seconds(t4, Clock::now()) << "\n";
  }
  std::cout << "total         s  " << seconds(t0, Clock::now()) << "\n";
  return 0;
}
