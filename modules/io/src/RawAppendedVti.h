#pragma once
// Internal: a direct reader for the .vti files writeVti produces (raw appended little-endian
// blocks, no compression), several times faster than VTK's XML reader, which copies the data
// repeatedly. Returns nullopt for any other flavour (compressed, base64, ASCII, big endian,
// another extent), which the caller then reads through VTK.

#include <filesystem>
#include <optional>

#include "flowlens/io/VtiFile.h"

namespace flowlens::io::detail {

std::optional<VtiContents> readRawAppendedVti(const std::filesystem::path& file);

}  // namespace flowlens::io::detail
