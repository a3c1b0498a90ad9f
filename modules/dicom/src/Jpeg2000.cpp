#include "Jpeg2000.h"

#include <dcmtk/dcmdata/dcpxitem.h>
#include <openjpeg.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "flowlens/core/Error.h"

namespace flowlens::dicom::detail {
namespace {

// OpenJPEG reads through callbacks: a memory buffer with a cursor.
struct MemoryStream {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
};

OPJ_SIZE_T readBytes(void* buffer, OPJ_SIZE_T bytes, void* user) {
  auto* s = static_cast<MemoryStream*>(user);
  const std::size_t n = std::min<std::size_t>(bytes, s->size - s->at);
  if (n == 0) return static_cast<OPJ_SIZE_T>(-1);
  std::memcpy(buffer, s->data + s->at, n);
  s->at += n;
  return n;
}

OPJ_OFF_T skipBytes(OPJ_OFF_T bytes, void* user) {
  auto* s = static_cast<MemoryStream*>(user);
  const auto n = std::min<std::size_t>(static_cast<std::size_t>(std::max<OPJ_OFF_T>(bytes, 0)),
                                       s->size - s->at);
  s->at += n;
  return static_cast<OPJ_OFF_T>(n);
}

OPJ_BOOL seekTo(OPJ_OFF_T offset, void* user) {
  auto* s = static_cast<MemoryStream*>(user);
  if (offset < 0 || static_cast<std::size_t>(offset) > s->size) return OPJ_FALSE;
  s->at = static_cast<std::size_t>(offset);
  return OPJ_TRUE;
}

// One codestream (raw J2K, or a JP2 file as some writers store) into `out`.
void decodeFrame(const std::uint8_t* data, std::size_t size, const std::string& where, int rows,
                 int columns, StoredRange range, std::vector<std::uint16_t>& out) {
  MemoryStream memory{data, size};
  const bool jp2 = size >= 12 && data[4] == 'j' && data[5] == 'P' && data[6] == ' ';
  std::unique_ptr<opj_codec_t, decltype(&opj_destroy_codec)> codec(
      opj_create_decompress(jp2 ? OPJ_CODEC_JP2 : OPJ_CODEC_J2K), &opj_destroy_codec);
  std::unique_ptr<opj_stream_t, decltype(&opj_stream_destroy)> stream(
      opj_stream_create(1 << 16, OPJ_TRUE), &opj_stream_destroy);
  opj_stream_set_user_data(stream.get(), &memory, nullptr);
  opj_stream_set_user_data_length(stream.get(), size);
  opj_stream_set_read_function(stream.get(), readBytes);
  opj_stream_set_skip_function(stream.get(), skipBytes);
  opj_stream_set_seek_function(stream.get(), seekTo);
  opj_dparameters_t parameters;
  opj_set_default_decoder_parameters(&parameters);
  opj_image_t* raw = nullptr;
  if (!codec || !stream || !opj_setup_decoder(codec.get(), &parameters) ||
      !opj_read_header(stream.get(), codec.get(), &raw))
    throw InputError(where + ": not a readable JPEG 2000 codestream");
  std::unique_ptr<opj_image_t, decltype(&opj_image_destroy)> image(raw, &opj_image_destroy);
  if (!opj_decode(codec.get(), stream.get(), image.get()) ||
      !opj_end_decompress(codec.get(), stream.get()))
    throw InputError(where + ": JPEG 2000 decoding failed");
  if (image->numcomps != 1 || image->comps[0].w != static_cast<OPJ_UINT32>(columns) ||
      image->comps[0].h != static_cast<OPJ_UINT32>(rows) || image->comps[0].data == nullptr)
    throw InputError(where + ": the JPEG 2000 image is not one " + std::to_string(columns) + " x " +
                     std::to_string(rows) + " grey plane");
  const int bits = std::clamp(range.bitsStored, 1, 16);
  const OPJ_INT32 low = range.isSigned ? -(1 << (bits - 1)) : 0;
  const OPJ_INT32 high = range.isSigned ? (1 << (bits - 1)) - 1 : (1 << bits) - 1;
  const OPJ_INT32* samples = image->comps[0].data;
  const std::size_t plane = static_cast<std::size_t>(rows) * columns;
  for (std::size_t p = 0; p < plane; ++p)
    out.push_back(static_cast<std::uint16_t>(std::clamp(samples[p], low, high)));
}

}  // namespace

bool isJpeg2000(E_TransferSyntax xfer) {
  return xfer == EXS_JPEG2000LosslessOnly || xfer == EXS_JPEG2000;
}

std::vector<std::uint16_t> decodeJpeg2000Frames(DcmDataset& ds, const std::filesystem::path& file,
                                                int rows, int columns, long frames,
                                                StoredRange range) {
  DcmElement* element = nullptr;
  auto* pixels = ds.findAndGetElement(DCM_PixelData, element).good()
                     ? dynamic_cast<DcmPixelData*>(element)
                     : nullptr;
  DcmPixelSequence* sequence = nullptr;
  if (pixels == nullptr ||
      pixels->getEncapsulatedRepresentation(ds.getOriginalXfer(), nullptr, sequence).bad() ||
      sequence == nullptr || sequence->card() < 2)
    throw InputError(file.string() + ": no encapsulated JPEG 2000 pixel data");
  // Item 0 is the basic offset table; then one fragment per frame, or (one frame) several
  // fragments of one codestream.
  const unsigned long fragments = sequence->card() - 1;
  if (frames > 1 && fragments != static_cast<unsigned long>(frames))
    throw InputError(file.string() + ": " + std::to_string(fragments) +
                     " JPEG 2000 fragments for " + std::to_string(frames) +
                     " frames (frames split over fragments are not "
                     "supported)");
  std::vector<std::uint16_t> out;
  out.reserve(static_cast<std::size_t>(rows) * columns * static_cast<std::size_t>(frames));
  std::vector<std::uint8_t> joined;
  for (unsigned long f = 1; f <= fragments; ++f) {
    DcmPixelItem* item = nullptr;
    Uint8* bytes = nullptr;
    if (sequence->getItem(item, f).bad() || item->getUint8Array(bytes).bad() || bytes == nullptr)
      throw InputError(file.string() + ": unreadable JPEG 2000 fragment " + std::to_string(f));
    joined.insert(joined.end(), bytes, bytes + item->getLength());
    if (frames > 1 || f == fragments) {
      decodeFrame(joined.data(), joined.size(),
                  file.string() + " frame " + std::to_string(frames > 1 ? f : 1), rows, columns,
                  range, out);
      joined.clear();
    }
  }
  return out;
}

}  // namespace flowlens::dicom::detail
