#pragma once
// The import options of `info`, `import` and `process` (--venc, --permute, --flip, --study,
// --magnitude-series), described once (core/OptionSpec.h), and the ImportOptions they give.

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/dicom/FlowImporter.h"

namespace flowlens::dicom {

std::vector<OptionSpec> importCommandOptions();
ImportOptions importOptionsFrom(const OptionValues& values);

}  // namespace flowlens::dicom
