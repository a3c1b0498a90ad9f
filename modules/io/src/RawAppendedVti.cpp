#include "RawAppendedVti.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flowlens/core/Error.h"

namespace flowlens::io::detail {
namespace {

// The value of attribute `name` in an element's text, or nullopt.
std::optional<std::string> attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = element.find(key);
  if (at == std::string::npos) return std::nullopt;
  const auto begin = at + key.size();
  const auto end = element.find('"', begin);
  if (end == std::string::npos) return std::nullopt;
  return element.substr(begin, end - begin);
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double x; in >> x;) out.push_back(x);
  return out;
}

template <typename T>
void toPlanes(const char* data, std::size_t tuples, int components,
              std::vector<std::vector<float>>& planes) {
  planes.assign(static_cast<std::size_t>(components), std::vector<float>(tuples));
  for (std::size_t t = 0; t < tuples; ++t) {
    for (int c = 0; c < components; ++c) {
      T value;
      std::memcpy(&value, data + (t * components + c) * sizeof(T), sizeof(T));
      planes[static_cast<std::size_t>(c)][t] = static_cast<float>(value);
    }
  }
}

}  // namespace

std::optional<VtiContents> readRawAppendedVti(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const auto size = static_cast<std::size_t>(in.tellg());
  std::vector<char> bytes(size);
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) return std::nullopt;
  const std::string_view all(bytes.data(), size);
  const auto appended = all.find("<AppendedData encoding=\"raw\">");
  if (appended == std::string_view::npos) return std::nullopt;
  const auto underscore = all.find('_', appended);
  if (underscore == std::string_view::npos) return std::nullopt;
  const std::string header(all.substr(0, appended));
  const std::size_t dataStart = underscore + 1;
  if (header.find("byte_order=\"LittleEndian\"") == std::string::npos ||
      header.find("compressor=") != std::string::npos)
    return std::nullopt;
  const bool header64 = header.find("header_type=\"UInt64\"") != std::string::npos;
  if (!header64 && header.find("header_type=\"UInt32\"") == std::string::npos) return std::nullopt;

  const auto imageAt = header.find("<ImageData");
  if (imageAt == std::string::npos) return std::nullopt;
  const std::string image = header.substr(imageAt, header.find('>', imageAt) - imageAt);
  const auto extent = numbers(attribute(image, "WholeExtent").value_or(""));
  const auto origin = numbers(attribute(image, "Origin").value_or(""));
  const auto spacing = numbers(attribute(image, "Spacing").value_or(""));
  const auto direction = numbers(attribute(image, "Direction").value_or("1 0 0 0 1 0 0 0 1"));
  if (extent.size() != 6 || origin.size() != 3 || spacing.size() != 3 || direction.size() != 9 ||
      extent[0] != 0 || extent[2] != 0 || extent[4] != 0)
    return std::nullopt;
  VtiContents out;
  for (int a = 0; a < 3; ++a) {
    out.geometry.size[a] = static_cast<int>(extent[2 * a + 1]) + 1;
    out.geometry.originLps[a] = origin[a];
    out.geometry.spacingMm[a] = spacing[a];
    for (int c = 0; c < 3; ++c) out.geometry.direction(a, c) = direction[3 * a + c];
  }
  const std::size_t tuples = out.geometry.voxelCount();

  const auto pointData = header.find("<PointData");
  const auto pointDataEnd = header.find("</PointData>");
  if (pointData == std::string::npos || pointDataEnd == std::string::npos) return std::nullopt;
  for (auto at = header.find("<DataArray", pointData); at < pointDataEnd;
       at = header.find("<DataArray", at + 1)) {
    const std::string element = header.substr(at, header.find('>', at) - at);
    const auto type = attribute(element, "type");
    const auto name = attribute(element, "Name");
    const auto offset = attribute(element, "offset");
    if (!type || !name || !offset || attribute(element, "format") != std::string("appended"))
      return std::nullopt;
    const int components =
        std::atoi(attribute(element, "NumberOfComponents").value_or("1").c_str());
    const std::size_t valueSize = *type == "Float32"                      ? 4
                                  : (*type == "Int8" || *type == "UInt8") ? 1
                                                                          : 0;
    if (valueSize == 0 || components < 1) return std::nullopt;
    const std::size_t block = dataStart + std::strtoull(offset->c_str(), nullptr, 10);
    const std::size_t headerBytes = header64 ? 8 : 4;
    if (block + headerBytes > size) return std::nullopt;
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + block, headerBytes);
    if (length != tuples * static_cast<std::size_t>(components) * valueSize ||
        block + headerBytes + length > size)
      throw InputError(file.string() + ": array '" + *name +
                       "' is truncated or does not match the grid");
    const char* data = bytes.data() + block + headerBytes;
    std::vector<std::vector<float>> planes;
    if (*type == "Float32")
      toPlanes<float>(data, tuples, components, planes);
    else if (*type == "Int8")
      toPlanes<std::int8_t>(data, tuples, components, planes);
    else
      toPlanes<std::uint8_t>(data, tuples, components, planes);
    out.names.push_back(*name);
    out.arrays.push_back(std::move(planes));
  }
  return out;
}

}  // namespace flowlens::io::detail
