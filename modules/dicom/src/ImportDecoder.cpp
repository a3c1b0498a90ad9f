// Decodes the planned images into a FlowSeries: stored values -> cm/s along the encoding axes
// -> cm/s along L, P, S.

#include <dcmtk/dcmdata/dctk.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <map>

#include "DcmtkSetup.h"
#include "DicomAttributes.h"
#include "Jpeg2000.h"
#include "flowlens/core/EncodingTransform.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/dicom/FlowImporter.h"

namespace fs = std::filesystem;

namespace flowlens::dicom {
namespace {

// Where one image goes: the destination plane and the linear map stored -> physical value.
struct PlaneTarget {
  std::size_t image;
  float* destination;
  double scale;
  double offset;
};

// physical = scale * stored + offset, folding rescale and unit conversion into one map.
std::pair<double, double> linearMap(const ImageRecord& r, double vencCmS) {
  const PixelMapping& m = r.mapping;
  switch (m.unit) {
    case PixelMapping::Unit::AsIs:
    case PixelMapping::Unit::CmPerS:
      return {m.slope, m.intercept};
    case PixelMapping::Unit::MmPerS:
      return {m.slope / 10.0, m.intercept / 10.0};
    case PixelMapping::Unit::FractionOfVenc:
      return {m.slope * vencCmS / m.halfRange, (m.intercept - m.centre) * vencCmS / m.halfRange};
  }
  return {1.0, 0.0};
}

// Stored values to physical ones. The sign handling is chosen once per plane so the loop
// vectorises; float arithmetic keeps the error far below one quantisation step.
template <typename Raw>
void decodePlane(const Raw* raw, const ImageRecord& r, const PlaneTarget& t, std::size_t count) {
  const int bits = std::clamp(r.bitsStored, 1, static_cast<int>(8 * sizeof(Raw)));
  const std::uint32_t mask = (1u << bits) - 1u;
  const auto scale = static_cast<float>(t.scale);
  const auto offset = static_cast<float>(t.offset);
  float* out = t.destination;
  if (r.pixelRepresentation == 1) {
    const int shift = 32 - bits;  // sign-extend from bit (bits - 1)
    for (std::size_t p = 0; p < count; ++p) {
      const auto u = static_cast<std::uint32_t>(raw[p]) & mask;
      out[p] = scale * static_cast<float>(static_cast<std::int32_t>(u << shift) >> shift) + offset;
    }
  } else {
    for (std::size_t p = 0; p < count; ++p) {
      out[p] = scale * static_cast<float>(static_cast<std::int32_t>(raw[p] & mask)) + offset;
    }
  }
}

// The index of the plane an image is in its file's pixel data, after checking that the pixel data
// (`available` values) holds it.
std::size_t planeIndex(const ImageRecord& r, std::size_t planeSize, std::size_t available,
                       const fs::path& file) {
  const std::size_t frame = r.frameInFile < 0 ? 0 : static_cast<std::size_t>(r.frameInFile);
  if ((frame + 1) * planeSize > available) {
    throw InputError(file.string() + ": pixel data ends before frame " + std::to_string(frame + 1) +
                     " (truncated file)");
  }
  return frame;
}

// One plane of stored values (8 or 16 bits, as the image says) into its target.
void decodeTarget(const void* plane, const ImageRecord& r, const PlaneTarget& t,
                  std::size_t planeSize) {
  if (r.bitsAllocated == 16) {
    decodePlane(static_cast<const Uint16*>(plane), r, t, planeSize);
  } else {
    decodePlane(static_cast<const Uint8*>(plane), r, t, planeSize);
  }
}

void decodeTargets(const void* data, std::size_t available, const fs::path& file,
                   const std::vector<PlaneTarget>& targets, const ScanResult& scan) {
  const ImageRecord& first = scan.images[targets[0].image];
  const std::size_t planeSize = static_cast<std::size_t>(first.rows) * first.columns;
  const std::size_t bytesPerValue = static_cast<std::size_t>(first.bitsAllocated / 8);
  for (const PlaneTarget& t : targets) {
    const ImageRecord& r = scan.images[t.image];
    const std::size_t frame = planeIndex(r, planeSize, available, file);
    decodeTarget(static_cast<const char*>(data) + frame * planeSize * bytesPerValue, r, t,
                 planeSize);
  }
}

// Reads `size` bytes at `offset` of `fd`; false when the file is shorter or cannot be read.
bool readAt(int fd, void* to, std::size_t size, std::uint64_t offset) {
  auto* p = static_cast<char*>(to);
  while (size > 0) {
    const ssize_t got = ::pread(fd, p, size, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    size -= static_cast<std::size_t>(got);
    offset += static_cast<std::uint64_t>(got);
  }
  return true;
}

// Reads native pixel data straight from the file at the offset the scan noted, after checking
// that the bytes before it are the Pixel Data element header with the expected length, one plane
// at a time (a multi-frame object's 115 MB of pixels are never in memory at once). Returns false
// when the header does not match or a read fails, so the caller decodes the file with DCMTK.
bool decodeDirect(const fs::path& file, const std::vector<PlaneTarget>& targets,
                  const ScanResult& scan) {
  if constexpr (std::endian::native != std::endian::little) return false;
  const ImageRecord& first = scan.images[targets[0].image];
  if (first.pixelDataOffset == 0 || (first.bitsAllocated != 16 && first.bitsAllocated != 8))
    return false;
  const std::size_t header = first.explicitVr ? 12 : 8;
  if (first.pixelDataOffset < header) return false;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0 ||
      static_cast<std::uint64_t>(status.st_size) < first.pixelDataOffset)
    return false;
  const std::uint64_t length = static_cast<std::uint64_t>(status.st_size) - first.pixelDataOffset;
  unsigned char h[12];
  if (!readAt(fd, h, header, first.pixelDataOffset - header)) return false;
  const bool tagMatches = h[0] == 0xE0 && h[1] == 0x7F && h[2] == 0x10 && h[3] == 0x00;
  const bool vrMatches = !first.explicitVr || (h[4] == 'O' && (h[5] == 'W' || h[5] == 'B'));
  const unsigned char* len = h + header - 4;
  const std::uint64_t stored =
      len[0] | (len[1] << 8) | (len[2] << 16) | (std::uint64_t{len[3]} << 24);
  if (!tagMatches || !vrMatches || stored != length) return false;
  const std::size_t planeSize = static_cast<std::size_t>(first.rows) * first.columns;
  const std::size_t bytesPerValue = static_cast<std::size_t>(first.bitsAllocated / 8);
  thread_local std::vector<char> plane;
  plane.resize(planeSize * bytesPerValue);
  for (const PlaneTarget& t : targets) {
    const ImageRecord& r = scan.images[t.image];
    const std::size_t frame = planeIndex(r, planeSize, length / bytesPerValue, file);
    // Little-endian words on a little-endian host: the bytes are the values.
    if (!readAt(fd, plane.data(), plane.size(), first.pixelDataOffset + frame * plane.size()))
      return false;
    decodeTarget(plane.data(), r, t, planeSize);
  }
  return true;
}

void decodeFile(const fs::path& file, const std::vector<PlaneTarget>& targets,
                const ScanResult& scan) {
  if (decodeDirect(file, targets, scan)) return;
  DcmFileFormat format;
  OFCondition status = format.loadFile(file.c_str());
  if (status.bad()) {
    throw InputError("cannot read " + file.string() + " while decoding pixels: " + status.text());
  }
  DcmDataset& ds = *format.getDataset();
  const ImageRecord& firstImage = scan.images[targets[0].image];
  if (detail::isJpeg2000(ds.getOriginalXfer())) {
    const long frames = static_cast<long>(detail::number(ds, DCM_NumberOfFrames).value_or(1.0));
    const auto words =
        detail::decodeJpeg2000Frames(ds, file, firstImage.rows, firstImage.columns, frames,
                                     {firstImage.bitsStored, firstImage.pixelRepresentation == 1});
    if (firstImage.bitsAllocated != 16)
      throw InputError(file.string() + ": 8-bit JPEG 2000 pixel data is not supported");
    decodeTargets(words.data(), words.size(), file, targets, scan);
    return;
  }
  if (DcmXfer(ds.getOriginalXfer()).isEncapsulated()) {
    status = ds.chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
    if (status.bad()) {
      throw InputError("cannot decompress " + file.string() + ": " + status.text());
    }
  }
  DcmElement* pixels = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixels).bad()) {
    throw InputError("no pixel data in " + file.string());
  }
  const ImageRecord& first = scan.images[targets[0].image];
  const std::size_t bytesPerPixel = static_cast<std::size_t>(first.bitsAllocated / 8);
  const void* data = nullptr;
  if (bytesPerPixel == 2) {
    Uint16* words = nullptr;
    status = pixels->getUint16Array(words);
    data = words;
  } else {
    Uint8* bytes = nullptr;
    status = pixels->getUint8Array(bytes);
    data = bytes;
  }
  if (status.bad() || data == nullptr) {
    throw InputError("cannot read pixel data of " + file.string() + ": " + status.text());
  }
  decodeTargets(data, pixels->getLength() / bytesPerPixel, file, targets, scan);
}

}  // namespace

FlowSeries decodeImport(const ScanResult& scan, const ImportPlan& plan,
                        const ImportOptions& options, const Progress& progress) {
  detail::prepareDcmtk();
  FlowSeries out;
  const std::size_t frames = plan.triggerTimesMs.size();
  // The plan fills every plane of every frame: no need to zero the memory first.
  out.allocate(plan.geometry, frames, false);
  out.triggerTimesMs = plan.triggerTimesMs;
  out.encoding = plan.encoding;
  const std::size_t nz = static_cast<std::size_t>(plan.geometry.size[2]);
  const std::size_t planeSize =
      static_cast<std::size_t>(plan.geometry.size[0]) * plan.geometry.size[1];

  std::map<fs::path, std::vector<PlaneTarget>> byFile;
  for (int c = 0; c < 4; ++c) {
    for (std::size_t f = 0; f < frames; ++f) {
      for (std::size_t k = 0; k < nz; ++k) {
        const std::size_t image = plan.placement[c][f * nz + k];
        const ImageRecord& r = scan.images[image];
        float* destination =
            (c == 0 ? out.magnitude[f].data() : out.velocityCmS[f][c - 1].data()) + k * planeSize;
        const auto [scale, offset] = linearMap(r, c == 0 ? 0.0 : plan.encoding[c - 1].vencCmS);
        byFile[r.file].push_back({image, destination, scale, offset});
      }
    }
  }
  std::vector<const std::pair<const fs::path, std::vector<PlaneTarget>>*> jobs;
  for (const auto& job : byFile) jobs.push_back(&job);
  // Chunks keep progress reports and cancellation on the calling thread.
  const std::size_t chunk = std::max<std::size_t>(16, jobs.size() / 50);
  for (std::size_t begin = 0; begin < jobs.size(); begin += chunk) {
    progress.throwIfCancelled();
    progress.report("decoding pixels",
                    static_cast<double>(begin) / static_cast<double>(jobs.size()));
    const std::size_t end = std::min(jobs.size(), begin + chunk);
    parallelFor(begin, end,
                [&](std::size_t j) { decodeFile(jobs[j]->first, jobs[j]->second, scan); });
  }
  progress.report("decoding pixels", 1.0);
  convertEncodedToLps(out);
  for (auto& frame : out.velocityCmS) {
    std::array<FloatVolume, 3> reordered;
    for (int c = 0; c < 3; ++c) reordered[c] = std::move(frame[options.permute[c]]);
    frame = std::move(reordered);
  }
  for (int c = 0; c < 3; ++c) {
    if (!options.flip[c]) continue;
    for (auto& frame : out.velocityCmS) {
      for (float& v : frame[c]) v = -v;
    }
  }

  out.patient = scan.patient;
  const std::string& studyUid = scan.series[plan.velocitySeries[0]].studyInstanceUid;
  for (const auto& s : scan.studies) {
    if (s.studyInstanceUid == studyUid) out.study = s;
  }
  out.provenance.source = fs::absolute(scan.root).string();
  out.provenance.vendorStyle = plan.vendorStyle;
  for (std::size_t s : seriesUsedBy(scan, plan)) {
    out.provenance.seriesInstanceUids.push_back(scan.series[s].seriesInstanceUid);
    out.provenance.seriesDescriptions.push_back(scan.series[s].description);
    out.provenance.fileCount += scan.series[s].fileCount;
  }
  out.provenance.software = "FlowLens " FLOWLENS_VERSION;
  out.provenance.notes = plan.notes;
  static const char* kAxis[3] = {"L", "P", "S"};
  for (int c = 0; c < 3; ++c) {
    if (options.permute[c] != c)
      out.provenance.notes.push_back(std::string("velocity component ") + kAxis[c] +
                                     " taken from the converted component " +
                                     kAxis[options.permute[c]] + " by the user (--permute)");
    if (options.flip[c])
      out.provenance.notes.push_back(std::string("velocity component ") + kAxis[c] +
                                     " flipped by the user");
  }
  for (const auto& w : scan.warnings) out.provenance.notes.push_back("warning: " + w);
  return out;
}

FlowSeries importFlowStudy(const fs::path& root, const ImportOptions& options,
                           const Progress& progress) {
  ScanResult scan = scanDirectory(root, progress);
  const ImportPlan plan = planImport(scan, options);
  return decodeImport(scan, plan, options, progress);
}

}  // namespace flowlens::dicom
