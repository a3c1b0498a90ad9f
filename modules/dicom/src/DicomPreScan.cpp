#include "DicomPreScan.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

namespace flowlens::dicom::detail {
namespace {

constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFu;
constexpr std::uint16_t kItemGroup = 0xFFFE;
constexpr std::uint16_t kItem = 0xE000, kItemEnd = 0xE00D, kSequenceEnd = 0xE0DD;

enum class Encoding { ExplicitLittle, ImplicitLittle, ExplicitBig };

// The bytes a walk reads: the file's, or a deflated data set inflated into memory.
struct Bytes {
  const unsigned char* bytes;
  std::size_t length;
  const unsigned char* data() const { return bytes; }
  std::size_t size() const { return length; }
};

// A deflated data set (raw deflate after the meta group) inflated, or nullopt when it is not
// valid deflate data or inflates to more than `limit` bytes (a deflate bomb: 1 KB of input can
// stand for megabytes of zeros).
std::optional<std::vector<unsigned char>> inflateDataSet(const unsigned char* data,
                                                         std::size_t size, std::size_t limit) {
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) return std::nullopt;
  std::vector<unsigned char> out(
      std::min<std::size_t>(limit, std::max<std::size_t>(4 * size, 1 << 16)));
  z.next_in = const_cast<unsigned char*>(data);
  z.avail_in = static_cast<uInt>(std::min<std::size_t>(size, UINT32_MAX));
  int status = Z_OK;
  while (status == Z_OK) {
    if (z.total_out == out.size()) {
      if (out.size() >= limit) break;
      out.resize(std::min(limit, 2 * out.size()));
    }
    z.next_out = out.data() + z.total_out;
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    status = inflate(&z, Z_NO_FLUSH);
  }
  const bool complete = status == Z_STREAM_END || (status == Z_BUF_ERROR && z.avail_in == 0);
  const std::size_t produced = z.total_out;
  inflateEnd(&z);
  if (!complete) return std::nullopt;
  out.resize(produced);
  return out;
}

std::string tagText(std::uint16_t group, std::uint16_t element) {
  char out[16];
  std::snprintf(out, sizeof out, "(%04X,%04X)", group, element);
  return out;
}

bool isUpper(unsigned char c) { return c >= 'A' && c <= 'Z'; }

// Value representations whose explicit-VR header has a 4-byte length (PS3.5 7.1.2).
bool hasLongLength(const unsigned char* vr) {
  static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                "SV", "UC", "UN", "UR", "UT", "UV"};
  for (const char* v : kLong)
    if (vr[0] == v[0] && vr[1] == v[1]) return true;
  return false;
}

struct Container {
  std::uint64_t end;  // byte offset, or UINT64_MAX for undefined length
  bool sequence;      // a sequence (holding items) rather than an item (holding elements)
  bool fragments;     // encapsulated pixel data: its items hold bytes, not elements
  Encoding encoding;  // of the elements inside
};
constexpr std::uint64_t kOpenEnd = UINT64_MAX;

class Walker {
 public:
  Walker(Bytes f, const PreScanLimits& limits) : f_(f), limits_(limits) {}

  PreScanResult run() {
    PreScanResult result;
    const std::size_t size = f_.size();
    std::uint64_t pos = 0;
    result.hasPreamble = size >= 132 && std::equal(f_.data() + 128, f_.data() + 132, "DICM");
    if (result.hasPreamble) pos = 132;
    std::string transferSyntax;
    if (auto p = readMeta(pos, transferSyntax)) {
      result.problem = *p;
      return result;
    }
    Encoding encoding = Encoding::ExplicitLittle;
    native_ = true;
    if (transferSyntax == "1.2.840.10008.1.2") {
      encoding = Encoding::ImplicitLittle;
    } else if (transferSyntax == "1.2.840.10008.1.2.2") {
      encoding = Encoding::ExplicitBig;
    } else if (transferSyntax == "1.2.840.10008.1.2.1.99") {
      // Image data deflates by a few times; only a crafted stream by a thousand.
      const std::size_t compressed = size - pos;
      const std::size_t limit =
          std::min(limits_.maxInflatedBytes, limits_.maxInflationRatio * compressed + (1u << 20));
      const auto inflated = inflateDataSet(f_.data() + pos, compressed, limit);
      if (!inflated) {
        result.problem =
            "its deflated data set is not valid deflate data, or inflates to more "
            "than " +
            std::to_string(limit) + " bytes from " + std::to_string(compressed);
        return result;
      }
      Walker inner(Bytes{inflated->data(), inflated->size()}, limits_);
      if (auto p = inner.walk(0, Encoding::ExplicitLittle)) result.problem = "deflated: " + *p;
      return result;
    } else if (transferSyntax.empty()) {
      // No meta information: guess as DCMTK does, from whether a VR follows the first tag.
      const bool explicitVr =
          pos + 6 <= size && isUpper(f_.data()[pos + 4]) && isUpper(f_.data()[pos + 5]);
      encoding = explicitVr ? Encoding::ExplicitLittle : Encoding::ImplicitLittle;
    } else {
      native_ = transferSyntax == "1.2.840.10008.1.2.1";
    }
    if (auto p = walk(pos, encoding)) result.problem = *p;
    return result;
  }

 private:
  std::uint16_t u16(std::uint64_t at, Encoding e) const {
    const unsigned char* b = f_.data() + at;
    return e == Encoding::ExplicitBig ? static_cast<std::uint16_t>(b[0] << 8 | b[1])
                                      : static_cast<std::uint16_t>(b[1] << 8 | b[0]);
  }
  std::uint32_t u32(std::uint64_t at, Encoding e) const {
    const unsigned char* b = f_.data() + at;
    return e == Encoding::ExplicitBig
               ? std::uint32_t{b[0]} << 24 | std::uint32_t{b[1]} << 16 | b[2] << 8 | b[3]
               : std::uint32_t{b[3]} << 24 | std::uint32_t{b[2]} << 16 | b[1] << 8 | b[0];
  }

  // The file meta group (explicit VR little endian, group 0002): its transfer syntax.
  std::optional<std::string> readMeta(std::uint64_t& pos, std::string& transferSyntax) const {
    const std::size_t size = f_.size();
    while (pos + 8 <= size && u16(pos, Encoding::ExplicitLittle) == 0x0002) {
      const std::uint16_t element = u16(pos + 2, Encoding::ExplicitLittle);
      const unsigned char* vr = f_.data() + pos + 4;
      if (!isUpper(vr[0]) || !isUpper(vr[1]))
        return "malformed file meta element " + tagText(2, element) + " at byte " +
               std::to_string(pos);
      std::uint64_t header = 8, length = u16(pos + 6, Encoding::ExplicitLittle);
      if (hasLongLength(vr)) {
        if (pos + 12 > size) break;
        header = 12;
        length = u32(pos + 8, Encoding::ExplicitLittle);
      }
      if (length == kUndefinedLength || pos + header + length > size)
        return "truncated file meta element " + tagText(2, element) + " at byte " +
               std::to_string(pos);
      if (element == 0x0010) {
        transferSyntax.assign(reinterpret_cast<const char*>(f_.data() + pos + header),
                              static_cast<std::size_t>(length));
        while (!transferSyntax.empty() &&
               (transferSyntax.back() == '\0' || transferSyntax.back() == ' '))
          transferSyntax.pop_back();
      }
      pos += header + length;
    }
    return std::nullopt;
  }

  std::optional<std::string> walk(std::uint64_t pos, Encoding topEncoding) {
    const std::uint64_t size = f_.size();
    std::vector<Container> stack;
    int sequenceDepth = 0;
    std::size_t elements = 0;
    auto pop = [&] {
      if (stack.back().sequence) --sequenceDepth;
      stack.pop_back();
    };
    while (true) {
      while (!stack.empty() && stack.back().end != kOpenEnd && pos >= stack.back().end) {
        if (pos > stack.back().end)
          return "an element overruns its enclosing " +
                 std::string(stack.back().sequence ? "sequence" : "item") + " at byte " +
                 std::to_string(pos);
        pop();
      }
      // Fewer bytes than an element header: trailing padding, which DCMTK tolerates.
      if (pos + 8 > size) return std::nullopt;
      const Encoding e = stack.empty() ? topEncoding : stack.back().encoding;
      const std::uint16_t group = u16(pos, e), element = u16(pos + 2, e);
      if (++elements > limits_.maxElements)
        return "more than " + std::to_string(limits_.maxElements) + " elements (at byte " +
               std::to_string(pos) + ")";
      if (group == kItemGroup) {
        const std::uint32_t length = u32(pos + 4, e);
        pos += 8;
        if (element == kItem) {
          if (stack.empty() || !stack.back().sequence)
            return "an item outside a sequence at byte " + std::to_string(pos - 8);
          if (stack.back().fragments) {
            if (length == kUndefinedLength || pos + length > size)
              return "truncated: a pixel data fragment at byte " + std::to_string(pos - 8) +
                     " runs past the end of the file";
            pos += length;
            continue;
          }
          const std::uint64_t end = length == kUndefinedLength ? kOpenEnd : pos + length;
          if (end != kOpenEnd && end > size)
            return "truncated: an item at byte " + std::to_string(pos - 8) + " declares " +
                   std::to_string(length) + " bytes, past the end of the file (" +
                   std::to_string(size) + " bytes)";
          stack.push_back({end, false, false, stack.back().encoding});
        } else if (element == kItemEnd) {
          if (!stack.empty() && !stack.back().sequence) pop();
        } else if (element == kSequenceEnd) {
          if (!stack.empty() && !stack.back().sequence) pop();  // an item left open
          if (!stack.empty() && stack.back().sequence) pop();
        } else {
          pos += length == kUndefinedLength ? 0 : length;
        }
        continue;
      }
      std::uint64_t header = 8, length = 0;
      bool sequence = false, implicitInside = e == Encoding::ImplicitLittle;
      if (e == Encoding::ImplicitLittle) {
        length = u32(pos + 4, e);
        // Without VRs a sequence shows itself by an undefined length or by an item tag first.
        sequence = length == kUndefinedLength ||
                   (length >= 8 && pos + 12 <= size && u16(pos + 8, e) == kItemGroup &&
                    u16(pos + 10, e) == kItem);
      } else {
        const unsigned char* vr = f_.data() + pos + 4;
        if (!isUpper(vr[0]) || !isUpper(vr[1]))
          return "malformed element " + tagText(group, element) + " at byte " +
                 std::to_string(pos) + " (no value representation)";
        if (hasLongLength(vr)) {
          if (pos + 12 > size) return std::nullopt;
          header = 12;
          length = u32(pos + 8, e);
        } else {
          length = u16(pos + 6, e);
        }
        const bool un = vr[0] == 'U' && vr[1] == 'N';
        sequence = (vr[0] == 'S' && vr[1] == 'Q') || (un && length == kUndefinedLength);
        implicitInside = un;  // an undefined-length UN holds implicit VR little endian items
        const bool bytes = vr[0] == 'O' && (vr[1] == 'B' || vr[1] == 'W');
        if (length == kUndefinedLength && !sequence && !bytes)
          return "element " + tagText(group, element) + " at byte " + std::to_string(pos) +
                 " has an undefined length";
      }
      const bool pixelData = group == 0x7FE0 && element == 0x0010 && stack.empty();
      const std::uint64_t valueStart = pos + header;
      if (length == kUndefinedLength) {
        // A sequence, or encapsulated pixel data (fragments until the sequence delimiter).
        if (pixelData || !sequence) {
          stack.push_back({kOpenEnd, true, true, e});
          ++sequenceDepth;
          pos = valueStart;
          continue;
        }
      } else if (valueStart + length >
                 (stack.empty() || stack.back().end == kOpenEnd ? size : stack.back().end)) {
        return "truncated: element " + tagText(group, element) + " at byte " + std::to_string(pos) +
               " declares " + std::to_string(length) + " bytes, past the end of " +
               (stack.empty() ? "the file (" + std::to_string(size) + " bytes)"
                              : std::string("its enclosing item"));
      }
      if (stack.empty()) noteImageAttribute(group, element, valueStart, length, e);
      if (pixelData) {
        if (auto p = checkPixelLength(length, pos)) return p;
      }
      if (sequence && !pixelData) {
        if (++sequenceDepth > limits_.maxSequenceDepth)
          return "sequences nested more than " + std::to_string(limits_.maxSequenceDepth) +
                 " levels deep (at byte " + std::to_string(pos) + ")";
        const Encoding inside = implicitInside ? Encoding::ImplicitLittle : e;
        stack.push_back(
            {length == kUndefinedLength ? kOpenEnd : valueStart + length, true, false, inside});
        pos = valueStart;
        continue;
      }
      pos = valueStart + length;
    }
  }

  // Rows, Columns, Samples per Pixel, Bits Allocated and Number of Frames, for the pixel data
  // length check.
  void noteImageAttribute(std::uint16_t group, std::uint16_t element, std::uint64_t at,
                          std::uint64_t length, Encoding e) {
    if (group != 0x0028) return;
    if (element == 0x0008) {  // Number of Frames, an integer string
      std::uint64_t frames = 0;
      for (std::uint64_t i = 0; i < length && i < 12; ++i) {
        const unsigned char c = f_.data()[at + i];
        if (c >= '0' && c <= '9') frames = frames * 10 + (c - '0');
      }
      frames_ = frames;
      return;
    }
    if (length != 2) return;
    const std::uint16_t v = u16(at, e);
    if (element == 0x0010) rows_ = v;
    if (element == 0x0011) columns_ = v;
    if (element == 0x0002) samples_ = v;
    if (element == 0x0100) bitsAllocated_ = v;
  }

  std::optional<std::string> checkPixelLength(std::uint64_t length, std::uint64_t at) const {
    if (!native_ || rows_ == 0 || columns_ == 0 || bitsAllocated_ % 8 != 0 || bitsAllocated_ == 0)
      return std::nullopt;
    const std::uint64_t frames = frames_ > 0 ? frames_ : 1;
    const std::uint64_t expected =
        std::uint64_t{rows_} * columns_ * (samples_ ? samples_ : 1) * frames * (bitsAllocated_ / 8);
    if (length <= expected + 1) return std::nullopt;  // +1: padding to an even length
    return "Pixel Data at byte " + std::to_string(at) + " declares " + std::to_string(length) +
           " bytes where Rows x Columns x Samples x Frames x Bits Allocated give " +
           std::to_string(expected);
  }

  Bytes f_;
  PreScanLimits limits_;
  bool native_ = true;
  std::uint16_t rows_ = 0, columns_ = 0, samples_ = 0, bitsAllocated_ = 0;
  std::uint64_t frames_ = 0;
};

}  // namespace

FileBytes::FileBytes(const std::filesystem::path& file) {
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (fd_ < 0 || ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) return;
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ == 0) return;
  if (size_ <= kReadLimit) {
    // Unmapping costs a TLB flush on every core, which for a study of thousands of small files
    // costs more than the copy.
    thread_local std::vector<unsigned char> buffer;
    buffer.resize(size_);
    if (readAll(buffer.data())) data_ = buffer.data();
    return;
  }
  void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
  if (p != MAP_FAILED) {
    data_ = static_cast<const unsigned char*>(p);
    mapped_ = true;
  }
}

FileBytes::~FileBytes() {
  if (mapped_) ::munmap(const_cast<unsigned char*>(data_), size_);
  if (fd_ >= 0) ::close(fd_);
}

bool FileBytes::readAll(unsigned char* to) const {
  for (std::size_t done = 0; done < size_;) {
    const ssize_t n = ::read(fd_, to + done, size_ - done);
    if (n <= 0) return false;  // an error, or the file shrank under us
    done += static_cast<std::size_t>(n);
  }
  return true;
}

PreScanResult preScanDicomBytes(const FileBytes& bytes, const PreScanLimits& limits) {
  if (!bytes.opened()) return {"cannot be opened for reading", false};
  if (bytes.size() == 0) return {"empty file", false};
  if (bytes.data() == nullptr) return {"cannot be read into memory", false};
  return Walker(Bytes{bytes.data(), bytes.size()}, limits).run();
}

}  // namespace flowlens::dicom::detail
