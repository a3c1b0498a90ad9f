#include "DicomAttributes.h"

#include <strings.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "flowlens/core/Error.h"

namespace flowlens::dicom::detail {

std::string formatDs(double value) {
  if (value == 0.0) return "0";
  for (int digits = 12; digits > 0; --digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (std::strlen(buf) <= 16) return buf;
  }
  return "0";
}

std::string formatDs(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += '\\';
    out += formatDs(values[i]);
  }
  return out;
}

void putString(DcmItem& item, const DcmTagKey& key, const std::string& value) {
  const OFCondition status = item.putAndInsertString(key, value.c_str());
  if (status.bad()) {
    throw InputError("DICOM writer: cannot set " + std::string(DcmTag(key).getTagName()) + ": " +
                     status.text());
  }
}

void putUint16(DcmItem& item, const DcmTagKey& key, Uint16 value) {
  const OFCondition status = item.putAndInsertUint16(key, value);
  if (status.bad()) {
    throw InputError("DICOM writer: cannot set " + std::string(DcmTag(key).getTagName()) + ": " +
                     status.text());
  }
}

DcmTag reservePrivateTag(DcmItem& item, Uint16 group, const char* creator, Uint8 elementLow,
                         DcmEVR vr) {
  for (Uint16 block = 0x10; block <= 0xFF; ++block) {
    const DcmTagKey creatorKey(group, block);
    OFString existing;
    if (item.findAndGetOFString(creatorKey, existing).good()) {
      if (strcasecmp(existing.c_str(), creator) != 0) continue;
    } else {
      putString(item, creatorKey, creator);
    }
    DcmTag tag(group, static_cast<Uint16>((block << 8) | elementLow), creator);
    tag.setVR(DcmVR(vr));
    return tag;
  }
  throw InputError("DICOM writer: no free private block in group " + std::to_string(group));
}

DcmElement* findPrivate(DcmItem& item, Uint16 group, const char* creator, Uint8 elementLow) {
  // Elements are kept sorted by tag: walk the creator slots (group, 0010-00FF) once instead of
  // looking up all 240 possible ones (each lookup is a linear search).
  for (DcmObject* object = item.nextInContainer(nullptr); object != nullptr;
       object = item.nextInContainer(object)) {
    const DcmTagKey key = object->getTag();
    if (key.getGroup() < group) continue;
    if (key.getGroup() > group || key.getElement() > 0x00FF) break;
    if (key.getElement() < 0x0010) continue;
    const auto existing = stringValue(dynamic_cast<DcmElement*>(object), 0);
    if (!existing || strncasecmp(existing->c_str(), creator, std::strlen(creator)) != 0) continue;
    DcmElement* value = nullptr;
    const Uint16 block = key.getElement();
    if (item.findAndGetElement(DcmTagKey(group, static_cast<Uint16>((block << 8) | elementLow)),
                               value)
            .good()) {
      return value;
    }
  }
  return nullptr;
}

namespace {

std::optional<double> anyNumberOf(DcmElement* element, unsigned long pos) {
  if (element == nullptr || element->getLength() == 0) return std::nullopt;
  switch (element->ident()) {
    case EVR_DS:
    case EVR_IS:
    case EVR_LO:
    case EVR_SH:
    case EVR_ST:
    case EVR_LT: {
      const auto s = stringValue(element, static_cast<long>(pos));
      if (!s) return std::nullopt;
      try {
        return std::stod(*s);
      } catch (...) {
        return std::nullopt;
      }
    }
    case EVR_FD: {
      Float64 v;
      if (element->getFloat64(v, pos).good()) return v;
      break;
    }
    case EVR_FL: {
      Float32 v;
      if (element->getFloat32(v, pos).good()) return v;
      break;
    }
    case EVR_SS: {
      Sint16 v;
      if (element->getSint16(v, pos).good()) return v;
      break;
    }
    case EVR_US: {
      Uint16 v;
      if (element->getUint16(v, pos).good()) return v;
      break;
    }
    case EVR_SL: {
      Sint32 v;
      if (element->getSint32(v, pos).good()) return v;
      break;
    }
    case EVR_UL: {
      Uint32 v;
      if (element->getUint32(v, pos).good()) return v;
      break;
    }
    default:
      break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> numberOf(DcmElement* element, unsigned long pos) {
  // "NaN" and "Inf" parse as numbers, but no header value of ours may be one.
  const auto v = anyNumberOf(element, pos);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

std::optional<double> number(DcmItem& item, const DcmTagKey& key, unsigned long pos) {
  DcmElement* element = nullptr;
  if (item.findAndGetElement(key, element).bad()) return std::nullopt;
  return numberOf(element, pos);
}

std::string elementName(const DcmTagKey& key) {
  return std::string(DcmTag(key).getTagName()) + " " + key.toString().c_str();
}

std::optional<double> presentNumber(DcmElement* element, const std::filesystem::path& file,
                                    const std::string& name, unsigned long pos) {
  if (element == nullptr || element->getLength() == 0) return std::nullopt;
  if (const auto v = numberOf(element, pos)) return v;
  std::string shown = "(binary)";
  if (element->isaString()) {
    shown = stringValue(element, static_cast<long>(pos)).value_or("(too long)");
  } else if (OFString binary; element->ident() != EVR_OB && element->ident() != EVR_OW &&
                              element->ident() != EVR_UN &&
                              element->getOFString(binary, pos).good()) {
    shown = binary.c_str();  // one FD, FL, SS, US, SL or UL value
  }
  if (shown.size() > 40) shown = shown.substr(0, 40) + "...";
  throw InputError(file.string() + ": " + name + " is '" + shown + "', not a number");
}

std::optional<double> presentNumber(DcmItem& item, const DcmTagKey& key,
                                    const std::filesystem::path& file, unsigned long pos) {
  DcmElement* element = nullptr;
  if (item.findAndGetElement(key, element).bad()) return std::nullopt;
  return presentNumber(element, file, elementName(key), pos);
}

std::optional<std::string> stringValue(DcmElement* element, long pos) {
  if (element == nullptr || !element->isaString() || element->getLength() > kMaxTextBytes)
    return std::nullopt;
  if (pos >= 0) {
    OFString value;
    if (element->getOFString(value, static_cast<unsigned long>(pos)).bad()) return std::nullopt;
    return std::string(value.c_str());
  }
  // The whole value as stored: DCMTK's getOFStringArray assembles it value by value, each found
  // by a scan from the start.
  char* raw = nullptr;
  if (element->getString(raw).bad() || raw == nullptr) return std::string();
  // Each value without its padding (spaces, and the NUL of UIDs), as DCMTK normalises them.
  const std::string stored(raw, strnlen(raw, element->getLength()));
  std::string value;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(stored.find('\\', start), stored.size());
    const std::size_t first = stored.find_first_not_of(' ', start);
    const std::size_t last = stored.find_last_not_of(' ', end == 0 ? 0 : end - 1);
    if (first < end && last != std::string::npos && last >= first)
      value.append(stored, first, last - first + 1);
    if (end == stored.size()) break;
    value += '\\';
    start = end + 1;
  }
  return value;
}

std::string text(DcmItem& item, const DcmTagKey& key, long pos) {
  DcmElement* element = nullptr;
  if (item.findAndGetElement(key, element).bad()) return std::string();
  return stringValue(element, pos).value_or(std::string());
}

std::optional<Eigen::Vector3d> vector3(DcmItem& item, const DcmTagKey& key, unsigned long first) {
  Eigen::Vector3d v;
  for (unsigned long i = 0; i < 3; ++i) {
    const auto x = number(item, key, first + i);
    if (!x) return std::nullopt;
    v[static_cast<int>(i)] = *x;
  }
  return v;
}

DcmItem* firstItem(DcmItem& item, const DcmTagKey& sequence) {
  DcmItem* out = nullptr;
  return item.findAndGetSequenceItem(sequence, out, 0).good() ? out : nullptr;
}

}  // namespace flowlens::dicom::detail
