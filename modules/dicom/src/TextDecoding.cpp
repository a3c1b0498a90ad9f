#include "TextDecoding.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcitem.h>
#include <iconv.h>

#include <optional>

#include "DicomAttributes.h"
#include "flowlens/core/Utf8.h"

namespace flowlens::dicom::detail {
namespace {

// `bytes` decoded by the C library's iconv from `encoding` into UTF-8; nullopt when it fails.
std::optional<std::string> iconvToUtf8(const std::string& bytes, const char* encoding) {
  iconv_t cd = iconv_open("UTF-8", encoding);
  if (cd == reinterpret_cast<iconv_t>(-1)) return std::nullopt;
  std::string in = bytes, out(4 * bytes.size() + 16, '\0');
  char* inPointer = in.data();
  char* outPointer = out.data();
  std::size_t inLeft = in.size(), outLeft = out.size();
  const std::size_t done = iconv(cd, &inPointer, &inLeft, &outPointer, &outLeft);
  iconv_close(cd);
  if (done == static_cast<std::size_t>(-1)) return std::nullopt;
  out.resize(out.size() - outLeft);
  return out;
}

// The C library's ISO 2022 decoder for a declared set with code extensions it names, or "".
std::string iso2022EncodingFor(const std::string& declared) {
  if (declared.find("ISO 2022") == std::string::npos) return "";
  if (declared.find("IR 149") != std::string::npos) return "ISO-2022-KR";
  if (declared.find("IR 58") != std::string::npos) return "ISO-2022-CN";
  // Japanese: JIS X 0208 (IR 87), JIS X 0212 (IR 159), katakana (IR 13) and ASCII.
  if (declared.find("IR 87") != std::string::npos || declared.find("IR 159") != std::string::npos ||
      declared.find("IR 13") != std::string::npos)
    return "ISO-2022-JP-3";
  return "";
}

}  // namespace

TextDecoder::TextDecoder(DcmItem& dataset) : declared_(text(dataset, DCM_SpecificCharacterSet)) {
  // No declared set is the default repertoire (ASCII); text that is not ASCII is then checked
  // as UTF-8 below, as many exports write it.
  if (!declared_.empty()) ready_ = converter_.selectCharacterSet(declared_.c_str()).good();
  if (!ready_) iso2022Encoding_ = iso2022EncodingFor(declared_);
  if (!declared_.empty() && !ready_ && iso2022Encoding_.empty())
    problem_ = "Specific Character Set '" + declared_ + "' is not known: text read as UTF-8";
}

std::string TextDecoder::operator()(DcmItem& item, const DcmTagKey& key, bool personName) {
  const std::string raw = text(item, key);
  bool ascii = true;
  for (const char c : raw) ascii = ascii && static_cast<unsigned char>(c) < 0x80 && c != 0x1B;
  if (ascii) return raw;
  std::string decoded = raw;
  if (ready_) {
    OFString converted;
    if (converter_.convertString(raw.c_str(), raw.size(), converted, personName ? "\\^=" : "\\")
            .good())
      decoded = converted.c_str();
    else if (problem_.empty())
      problem_ =
          "text that is not valid in Specific Character Set '" + declared_ + "' was read as UTF-8";
  } else if (!iso2022Encoding_.empty()) {
    if (const auto converted = iconvToUtf8(raw, iso2022Encoding_.c_str()))
      decoded = *converted;
    else if (problem_.empty())
      problem_ =
          "text that is not valid in Specific Character Set '" + declared_ + "' was read as UTF-8";
  }
  bool replaced = false;
  std::string out = validUtf8(decoded, &replaced);
  if (replaced && problem_.empty())
    problem_ = "text that is neither valid in its Specific Character Set ('" +
               (declared_.empty() ? std::string("none declared") : declared_) +
               "') nor UTF-8: the bytes it cannot decode are shown as U+FFFD";
  return out;
}

}  // namespace flowlens::dicom::detail
