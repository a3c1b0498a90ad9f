#include "flowlens/core/ContentHash.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "flowlens/core/Error.h"

namespace flowlens {

// Each step is a bijection of the state for a fixed word (xor, multiplication by an odd
// constant, xor-shift), so two inputs that differ in one word always end in different states.
void ContentHash::mixWord(std::uint64_t word) {
  state_ ^= word;
  state_ *= 0x9e3779b97f4a7c15ull;
  state_ ^= state_ >> 32;
}

void ContentHash::add(const void* data, std::size_t bytes) {
  if (bytes == 0) return;  // an empty vector's data() may be null, which memcpy may not take
  const auto* p = static_cast<const unsigned char*>(data);
  length_ += bytes;
  while (bytes > 0 && tailBytes_ > 0 && tailBytes_ < 8) {
    tail_[tailBytes_++] = *p++;
    --bytes;
    if (tailBytes_ == 8) {
      std::uint64_t w;
      std::memcpy(&w, tail_, 8);
      mixWord(w);
      tailBytes_ = 0;
    }
  }
  for (; bytes >= 8; bytes -= 8, p += 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    mixWord(w);
  }
  std::memcpy(tail_ + tailBytes_, p, bytes);
  tailBytes_ += bytes;
}

void ContentHash::addField(std::string_view text) {
  add(text.data(), text.size());
  const unsigned char separator = 0xff;  // never part of UTF-8 text
  add(&separator, 1);
}

std::uint64_t ContentHash::value() const {
  ContentHash end = *this;
  std::uint64_t w = 0;
  std::memcpy(&w, end.tail_, end.tailBytes_);
  end.mixWord(w);
  end.mixWord(length_);
  // Final avalanche (the MurmurHash3 finaliser constants).
  std::uint64_t h = end.state_;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

std::string ContentHash::hex() const {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(value()));
  return out;
}

std::string fileContentHash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + file.string());
  ContentHash hash;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    hash.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("cannot read " + file.string());
  return hash.hex();
}

}  // namespace flowlens
