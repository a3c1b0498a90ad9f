#pragma once
// A fast 64-bit hash of bytes, for cache keys and for checking that cached files are intact. Not
// cryptographic: it detects damage (any change of one 8-byte word always changes the hash), not
// deliberate forgery.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace flowlens {

class ContentHash {
 public:
  void add(const void* data, std::size_t bytes);
  // A text followed by a separator, so that ("ab", "c") and ("a", "bc") differ.
  void addField(std::string_view text);
  std::uint64_t value() const;
  std::string hex() const;  // 16 hex digits

 private:
  void mixWord(std::uint64_t word);
  std::uint64_t state_ = 0x6a09e667f3bcc908ull;
  std::uint64_t length_ = 0;
  unsigned char tail_[8] = {};
  std::size_t tailBytes_ = 0;
};

// The hash of a file's whole content, as 16 hex digits; throws InputError naming the file when it
// cannot be read.
std::string fileContentHash(const std::filesystem::path& file);

}  // namespace flowlens
