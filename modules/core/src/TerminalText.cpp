#include "flowlens/core/TerminalText.h"

#include <cstdio>

#include "flowlens/core/Utf8.h"

namespace flowlens {

std::string terminalText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7F) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
        out += escaped;
      } else {
        out += static_cast<char>(c);
      }
      ++i;
    } else if (const std::size_t n = utf8SequenceLength(text, i); n > 1) {
      const auto second = static_cast<unsigned char>(text[i + 1]);
      if (c == 0xC2 && second < 0xA0) {  // U+0080-U+009F: C1 controls (0x9B starts a CSI)
        char escaped[10];
        std::snprintf(escaped, sizeof escaped, "\\u%04X", second);
        out += escaped;
      } else {
        out.append(text.substr(i, n));
      }
      i += n;
    } else {
      out += kUtf8Replacement;
      ++i;
    }
  }
  return out;
}

}  // namespace flowlens
