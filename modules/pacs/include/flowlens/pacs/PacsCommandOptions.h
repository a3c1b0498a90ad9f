#pragma once
// The options of `flowlens-cli pacs` (the PACS, the query keys, the retrieve), described once
// (core/OptionSpec.h), and the structs they give (docs/pacs.md).

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/pacs/DimseClient.h"
#include "flowlens/pacs/PacsPeer.h"

namespace flowlens::pacs {

std::vector<OptionSpec> pacsCommandOptions();
// InputError naming the option for a bad AE title, host or port.
PacsPeer peerFrom(const OptionValues& values);
// `move`'s storage SCP.
ReceiverOptions receiverFrom(const OptionValues& values);
// InputError naming the option for a malformed date or UID.
StudyQuery studyQueryFrom(const OptionValues& values);

}  // namespace flowlens::pacs
