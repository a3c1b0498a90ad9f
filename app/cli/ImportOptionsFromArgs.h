#pragma once
// The import options shared by `info` and `import`: --venc, --flip, --study.

#include "CliArgs.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::cli {

inline const std::set<std::string> kImportValueOptions = {"venc", "flip", "study"};

dicom::ImportOptions importOptionsFromArgs(const CliArgs& args);

}  // namespace flowlens::cli
