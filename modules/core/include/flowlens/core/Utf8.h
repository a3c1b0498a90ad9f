#pragma once
// UTF-8 validity (RFC 3629): the one place the project decides which bytes are UTF-8.

#include <cstddef>
#include <string>
#include <string_view>

namespace flowlens {

// The length of the UTF-8 sequence that starts at text[at] (1 for ASCII), or 0 when there is none
// there: a lone continuation byte, a truncated sequence, an overlong form, a surrogate, or a code
// point past U+10FFFF.
std::size_t utf8SequenceLength(std::string_view text, std::size_t at);

// `text` with every byte that starts no UTF-8 sequence replaced by U+FFFD; `replaced` says whether
// any was.
std::string validUtf8(std::string_view text, bool* replaced = nullptr);

inline constexpr const char* kUtf8Replacement = "\xEF\xBF\xBD";  // U+FFFD

}  // namespace flowlens
