#pragma once
// Internal: header text for people (names, descriptions) in UTF-8, decoded by the dataset's
// Specific Character Set (0008,0005), single- and multi-byte, with ISO 2022 code extensions
// (DCMTK's character set conversion). Whatever cannot be decoded is replaced by U+FFFD and
// said, so that no output (JSON, CSV, HTML) ever holds invalid UTF-8.

#include <dcmtk/dcmdata/dcspchrs.h>

#include <string>

class DcmItem;
class DcmTagKey;

namespace flowlens::dicom::detail {

class TextDecoder {
 public:
  explicit TextDecoder(DcmItem& dataset);
  // The element's whole value (values joined by '\') in UTF-8; person names keep their
  // component and group delimiters (^ and =), across which ISO 2022 switches reset.
  std::string operator()(DcmItem& item, const DcmTagKey& key, bool personName = false);
  // Empty, or what could not be decoded (the declared set, what was done instead).
  const std::string& problem() const { return problem_; }

 private:
  std::string declared_;
  DcmSpecificCharacterSet converter_;
  bool ready_ = false;
  // When DCMTK's converter cannot take the declared set (with the C library's iconv it knows
  // no ISO 2022 code extension for Japanese or Korean): the C library's own stateful ISO 2022
  // decoder for it, or empty.
  std::string iso2022Encoding_;
  std::string problem_;
};

}  // namespace flowlens::dicom::detail
