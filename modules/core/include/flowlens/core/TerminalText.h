#pragma once
// Text for a terminal: what header text, file names and messages become before the CLI prints them.

#include <string>
#include <string_view>

namespace flowlens {

// `text` as valid UTF-8 without control characters a terminal would act on: each byte that does not
// belong to a valid UTF-8 sequence becomes U+FFFD, and each control character other than newline
// and tab (an ESC from an ISO 2022 name, a carriage return) is shown as \xNN (C1 controls,
// U+0080-U+009F, as \u00NN).
std::string terminalText(std::string_view text);

}  // namespace flowlens
