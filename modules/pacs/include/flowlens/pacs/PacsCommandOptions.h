#pragma once
// The options of `flowlens-cli pacs` (the PACS, the query keys, the retrieve), described once
// (core/OptionSpec.h), and the structs they give (docs/pacs.md).

#include <vector>

#include "flowlens/core/OptionSpec.h"
#include "flowlens/pacs/DimseClient.h"
#include "flowlens/pacs/PacsPeer.h"

namespace flowlens::pacs {

std::vector<OptionSpec> pacsCommandOptions();

// The PACS and our storage SCP: a --profile's from the settings file (--pacs-settings, default
// $XDG_CONFIG_HOME/flowlens/pacs.json, else ~/.config/flowlens/pacs.json; docs/pacs.md), then
// each option given on the command line over it. InputError naming the file for one that cannot
// be read or parsed, a profile it does not hold (listing those it does) or a bad value in it;
// the peer is not checked here (checkPeer).
struct PacsSettings {
  PacsPeer peer;
  ReceiverOptions receiver;
};
PacsSettings pacsSettingsFrom(const OptionValues& values);
// Where the settings file is looked for when --pacs-settings is not given.
std::filesystem::path defaultPacsSettingsFile();
// InputError naming the option for a malformed date or UID.
StudyQuery studyQueryFrom(const OptionValues& values);

}  // namespace flowlens::pacs
