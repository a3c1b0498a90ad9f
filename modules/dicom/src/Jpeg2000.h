#pragma once
// Internal: JPEG 2000 pixel data (lossless 1.2.840.10008.1.2.4.90 and lossy .91), decoded with
// OpenJPEG, since Debian's DCMTK has no JPEG 2000 codec.

#include <dcmtk/dcmdata/dctk.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace flowlens::dicom::detail {

bool isJpeg2000(E_TransferSyntax xfer);

// The stored values an image may hold: Bits Stored and Pixel Representation.
struct StoredRange {
  int bitsStored = 16;
  bool isSigned = false;
};

// Every frame of the file's encapsulated Pixel Data, decoded and laid end to end as 16-bit words
// (the stored values; signed ones keep their two's-complement bits). A lossy coder overshoots the
// stored range (4,146 where Bits Stored 12 allows 4,095): values are clamped to `range`, never
// wrapped to its other end. Throws InputError naming the file and frame when a frame cannot be
// decoded or does not have `rows` x `columns` samples.
std::vector<std::uint16_t> decodeJpeg2000Frames(DcmDataset& dataset,
                                                const std::filesystem::path& file, int rows,
                                                int columns, long frames, StoredRange range);

}  // namespace flowlens::dicom::detail
