#pragma once
// Small helpers over DCMTK items shared by the writer and the reader (internal to the module).

#include <dcmtk/dcmdata/dctk.h>

#include <Eigen/Dense>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace flowlens::dicom::detail {

// A DS value of at most 16 characters with as many significant digits as fit.
std::string formatDs(double value);
std::string formatDs(const std::vector<double>& values);  // backslash-separated

// Throws InputError when DCMTK refuses to store a value (an internal writer bug, not bad input).
void putString(DcmItem& item, const DcmTagKey& key, const std::string& value);
void putUint16(DcmItem& item, const DcmTagKey& key, Uint16 value);

// Private tags: reserves a block for `creator` in `group` (0x10 first) and returns the full tag
// (group, block << 8 | elementLow) with the given VR.
DcmTag reservePrivateTag(DcmItem& item, Uint16 group, const char* creator, Uint8 elementLow,
                         DcmEVR vr);
// The element of a private tag whose block belongs to a creator that starts with `creator`
// (case-insensitive: "SIEMENS MR SD" finds both "SIEMENS MR SDS 01" and "SIEMENS MR SDI 02"),
// or nullptr.
DcmElement* findPrivate(DcmItem& item, Uint16 group, const char* creator, Uint8 elementLow);

// Numeric value `pos` of an element whatever its VR (DS, IS, FL, FD, SS, US, SL, UL; UN read as
// the VR the caller expects is not guessed: returns nullopt). Text numbers are read as stringValue
// reads them.
std::optional<double> numberOf(DcmElement* element, unsigned long pos = 0);
std::optional<double> number(DcmItem& item, const DcmTagKey& key, unsigned long pos = 0);
// A number that may be absent (nullopt) but, when its element is present and not empty, must be a
// finite number: else an InputError "FILE: NAME is 'VALUE', not a number". Where a present value
// that does not read must not pass for a missing one (a NaN Rescale Slope read as 1).
std::optional<double> presentNumber(DcmElement* element, const std::filesystem::path& file,
                                    const std::string& name, unsigned long pos = 0);
std::optional<double> presentNumber(DcmItem& item, const DcmTagKey& key,
                                    const std::filesystem::path& file, unsigned long pos = 0);
// "RescaleSlope (0028,1053)": an element's name for messages.
std::string elementName(const DcmTagKey& key);
// Header text is read only from elements with a string VR and a value of at most kMaxTextBytes
// (no field FlowLens reads is longer): anything else, such as an element whose VR a damaged file
// turned into OB, reads as absent, so a crafted value never costs more than that to read.
constexpr Uint32 kMaxTextBytes = 4096;
// Value `pos` of a string element (-1: the whole value, each value without its padding), or
// nullopt when the element is missing, not a string or too long.
std::optional<std::string> stringValue(DcmElement* element, long pos = -1);
std::string text(DcmItem& item, const DcmTagKey& key, long pos = -1);  // "" when stringValue is not
std::optional<Eigen::Vector3d> vector3(DcmItem& item, const DcmTagKey& key,
                                       unsigned long first = 0);

// The first item of a sequence attribute, or nullptr.
DcmItem* firstItem(DcmItem& item, const DcmTagKey& sequence);

}  // namespace flowlens::dicom::detail
