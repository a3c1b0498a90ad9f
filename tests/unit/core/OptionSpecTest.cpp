// Option descriptions (core/OptionSpec.h): how values are checked, read back and shown.

#include <gtest/gtest.h>

#include <cmath>

#include "flowlens/core/Error.h"
#include "flowlens/core/OptionSpec.h"

using namespace flowlens;

namespace {

// The InputError's message for `text`, "" when the value is accepted.
std::string refusal(const OptionSpec& spec, const std::string& text) {
  try {
    checkOptionValue(spec, text);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace

TEST(OptionSpec, NumbersAreFiniteAndWithinTheirRange) {
  const OptionSpec s = numberOption("zoom", "F", 1, 0.01, 100, "", "");
  EXPECT_EQ(refusal(s, "2.5"), "");
  EXPECT_EQ(refusal(s, "0.01"), "");
  EXPECT_EQ(refusal(s, "100"), "");
  EXPECT_EQ(refusal(s, "0"), "--zoom must be from 0.01 to 100, got 0");
  EXPECT_EQ(refusal(s, "nan"), "--zoom expects a finite number, got 'nan'");
  EXPECT_EQ(refusal(s, "inf"), "--zoom expects a finite number, got 'inf'");
  EXPECT_EQ(refusal(s, "1e999"), "--zoom expects a finite number, got '1e999'");
  EXPECT_EQ(refusal(s, "2x"), "--zoom expects a finite number, got '2x'");
  EXPECT_EQ(refusal(s, ""), "--zoom expects a finite number, got ''");
}

TEST(OptionSpec, IntegersAreWhole) {
  const OptionSpec s = integerOption("eddy-order", "N", -1, -1, 3, "", "");
  EXPECT_EQ(s.defaultValue, "-1");
  EXPECT_EQ(refusal(s, "-1"), "");
  EXPECT_EQ(refusal(s, "1.5"), "--eddy-order expects a whole number, got '1.5'");
  EXPECT_EQ(refusal(s, "4"), "--eddy-order must be from -1 to 3, got 4");
}

TEST(OptionSpec, ChoicesAndChoiceLists) {
  const OptionSpec c = choiceOption("profile", {"none", "exponential", "power"}, "none", "");
  EXPECT_EQ(refusal(c, "power"), "");
  EXPECT_EQ(refusal(c, "Power"), "--profile must be none, exponential or power, got 'Power'");
  OptionSpec list = c;
  list.type = OptionType::ChoiceList;
  list.count = 2;
  EXPECT_EQ(refusal(list, "none,power"), "");
  EXPECT_NE(refusal(list, "none,power,none"), "");  // three, at most two
  EXPECT_EQ(refusal(list, "none,cube"), "--profile: 'cube' is not none, exponential or power");
  EXPECT_EQ(parseChoiceList(list, "power,none"), (std::vector<std::string>{"power", "none"}));
}

TEST(OptionSpec, NumberListsTakeCommasOrXAndOneForAll) {
  OptionSpec s = numberOption("venc", "V", 0, 0.1, 10000, "cm/s", "");
  s.type = OptionType::NumberList;
  s.count = 3;
  EXPECT_EQ(parseNumberList(s, "150,100,80"), (std::vector<double>{150, 100, 80}));
  EXPECT_EQ(parseNumberList(s, "150x100x80"), (std::vector<double>{150, 100, 80}));
  EXPECT_EQ(refusal(s, "150"), "--venc expects 3 values, got '150'");
  s.oneForAll = true;
  EXPECT_EQ(parseNumberList(s, "150"), (std::vector<double>{150, 150, 150}));
  EXPECT_EQ(refusal(s, "150,0,80"), "--venc must be from 0.1 to 10000, got 0");
  EXPECT_EQ(refusal(s, "150,nan,80"), "--venc: 'nan' is not a finite number");
}

TEST(OptionSpec, ShortestNumberTextReadsBackAsTheSameFloat) {
  EXPECT_EQ(shortestNumberText(0.05f), "0.05");
  EXPECT_EQ(shortestNumberText(0.4f), "0.4");
  EXPECT_EQ(shortestNumberText(150.0), "150");
  EXPECT_EQ(shortestNumberText(1e6), "1000000");
  EXPECT_EQ(shortestNumberText(1e20), "1e+20");
  EXPECT_EQ(shortestNumberText(-360), "-360");
  for (double v : {0.1, 1.7, 2.2, 1234.5678, 1e-7, 3.0e8})
    EXPECT_EQ(std::strtod(shortestNumberText(v).c_str(), nullptr), v) << v;
}

TEST(OptionSpec, ValuesFallBackToTheDefaultAndChecksRunOnSet) {
  OptionSpec text = textOption("flip", "L,P,S", "");
  text.check = [](const std::string& v) {
    if (v.find_first_not_of("LPS,") != std::string::npos) throw InputError("--flip: bad");
  };
  OptionValues values({numberOption("s", "S", 0.5, 0, 1, "", ""), text,
                       withoutDefault(integerOption("frame", "N", 0, 0, 10, "", "")),
                       flagOption("quiet", "")});
  EXPECT_DOUBLE_EQ(values.number("s"), 0.5);
  EXPECT_FALSE(values.has("s"));
  values.set("s", "0.25");
  EXPECT_TRUE(values.has("s"));
  EXPECT_DOUBLE_EQ(values.number("s"), 0.25);
  EXPECT_THROW(values.set("s", "2"), InputError);
  EXPECT_DOUBLE_EQ(values.number("s"), 0.25);  // a refused value changes nothing
  EXPECT_THROW(values.set("flip", "X"), InputError);
  EXPECT_NO_THROW(values.set("flip", "L,S"));
  EXPECT_THROW(values.integer("frame"), std::logic_error);  // no default: ask has() first
  EXPECT_THROW(values.spec("zoom"), std::logic_error);
  EXPECT_FALSE(values.has("quiet"));
}

TEST(OptionSpec, MarkdownRowsShowDefaultUnitAndValidValues) {
  const std::string table =
      optionTableMarkdown({numberOption("venc", "V", 150, 0.1, 10000, "cm/s", "VENC on every axis"),
                           flagOption("no-air", "no air"),
                           withoutDefault(integerOption("frame", "N", 0, 0, 9, "", "x"))});
  EXPECT_NE(table.find("| `--venc V` | `150` | cm/s | 0.1 to 10000 | VENC on every axis |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| `--no-air` | off |  |  | no air |"), std::string::npos) << table;
  EXPECT_NE(table.find("| `--frame N` | none |  | whole, 0 to 9 | x |"), std::string::npos)
      << table;
}
