// What the CLI prints is valid UTF-8 and holds no control character a terminal would act on,
// whatever bytes a header or file name brought (issue 34: raw Latin-1 and ISO 2022 escapes
// reached the terminal from `info`).

#include <gtest/gtest.h>

#include "flowlens/core/TerminalText.h"

using flowlens::terminalText;

TEST(TerminalText, ValidUtf8PassesAndEverythingElseIsReplacedOrShown) {
  EXPECT_EQ(terminalText("M\xC3\xBCller \xE5\xBF\x83\xE8\x87\x93 \xF0\x9F\x98\x80\n\tok"),
            "M\xC3\xBCller \xE5\xBF\x83\xE8\x87\x93 \xF0\x9F\x98\x80\n\tok");
  // Latin-1 bytes, a lone continuation byte, a truncated sequence, an overlong '/', a surrogate.
  const std::string replacement = "\xEF\xBF\xBD";
  EXPECT_EQ(terminalText("M\xFCller"), "M" + replacement + "ller");
  EXPECT_EQ(terminalText("a\x80z"), "a" + replacement + "z");
  EXPECT_EQ(terminalText("a\xE5\xBF"), "a" + replacement + replacement);
  EXPECT_EQ(terminalText("\xC0\xAF"), replacement + replacement);
  EXPECT_EQ(terminalText("\xED\xA0\x80"), replacement + replacement + replacement);
  EXPECT_EQ(terminalText("\xF4\x90\x80\x80"),
            replacement + replacement + replacement + replacement);
  // Controls: ESC of an ISO 2022 escape sequence, carriage return, DEL, and C1's CSI.
  EXPECT_EQ(terminalText("Y\x1B$B;3\x1B(B"), "Y\\x1B$B;3\\x1B(B");
  EXPECT_EQ(terminalText("a\rb\x7F"), "a\\x0Db\\x7F");
  EXPECT_EQ(terminalText("a\xC2\x9B"
                         "31m"),
            "a\\u009B31m");
  EXPECT_EQ(terminalText(std::string("a\0b", 3)), "a\\x00b");
}
