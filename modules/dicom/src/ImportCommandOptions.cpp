#include "flowlens/dicom/ImportCommandOptions.h"

#include <algorithm>
#include <cctype>

#include "flowlens/core/Error.h"

namespace flowlens::dicom {
namespace {

const std::string kAxes = "LPS";

// "L,S" or "LS" as upper-case letters without the commas.
std::string axisLetters(const std::string& text) {
  std::string letters;
  for (char c : text)
    if (c != ',') letters += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return letters;
}

std::array<bool, 3> parseFlip(const std::string& text) {
  std::array<bool, 3> flip{false, false, false};
  for (char c : axisLetters(text)) {
    const auto axis = kAxes.find(c);
    if (axis == std::string::npos) throw InputError("--flip takes L, P and/or S, e.g. --flip L,S");
    flip[axis] = true;
  }
  return flip;
}

std::array<int, 3> parsePermute(const std::string& text) {
  const std::string letters = axisLetters(text);
  if (letters.size() != 3 || !std::is_permutation(letters.begin(), letters.end(), kAxes.begin()))
    throw InputError("--permute takes L, P and S in a new order, e.g. --permute S,P,L");
  std::array<int, 3> permute{};
  for (int a = 0; a < 3; ++a) permute[a] = static_cast<int>(kAxes.find(letters[a]));
  return permute;
}

}  // namespace

std::vector<OptionSpec> importCommandOptions() {
  OptionSpec venc = withoutDefault(
      numberOption("venc", "V|VL,VP,VS", 0, kMinVencCmS, kMaxVencCmS, "cm/s",
                   "replaces the headers' VENC (which anonymisers may have removed): one for "
                   "every axis or one per axis in L, P, S order"),
      "the headers' VENC");
  venc.type = OptionType::NumberList;
  venc.count = 3;
  venc.oneForAll = true;
  OptionSpec permute = textOption("permute", "S,P,L",
                                  "reorders the velocity components after conversion to LPS: "
                                  "new L, P, S are the converted components named");
  permute.check = [](const std::string& text) { parsePermute(text); };
  OptionSpec flip =
      textOption("flip", "L,P,S", "negates the named LPS velocity components (after --permute)");
  flip.check = [](const std::string& text) { parseFlip(text); };
  return {
      venc,
      permute,
      flip,
      withoutDefault(textOption("study", "UID",
                                "the Study Instance UID to use when the input holds several "
                                "PC-MRI studies"),
                     "the only one"),
      integerOption("magnitude-series", "N", ImportOptions{}.magnitudeSeriesNumber, 0, 1000000, "",
                    "the magnitude series (its Series Number) when several fit; 0: chosen "
                    "by rule"),
  };
}

ImportOptions importOptionsFrom(const OptionValues& values) {
  ImportOptions options;
  if (values.has("venc")) options.vencOverrideCmS = values.numbers("venc");
  if (values.has("permute")) options.permute = parsePermute(values.text("permute"));
  if (values.has("flip")) options.flip = parseFlip(values.text("flip"));
  if (values.has("study")) options.studyInstanceUid = values.text("study");
  options.magnitudeSeriesNumber = values.integer("magnitude-series");
  return options;
}

}  // namespace flowlens::dicom
