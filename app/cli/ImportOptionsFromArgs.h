#pragma once
// The import options shared by `info`, `import` and `process`: --venc, --flip, --study.

#include "CliArgs.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::cli {

dicom::ImportOptions importOptionsFromArgs(const CliArgs& args);

}  // namespace flowlens::cli
