// libFuzzer custom mutator for fuzz_dicom_file: besides libFuzzer's byte-level mutations, a file
// is re-encoded in another transfer syntax (what dcmconv and gdcmconv do to studies on their way
// through a PACS) or has its text rewritten under another Specific Character Set (what hospital
// exports write). Both go through DCMTK in the process, so a mutation costs no process start.

#include <dcmtk/dcmdata/dcistrmb.h>
#include <dcmtk/dcmdata/dcostrmb.h>
#include <dcmtk/dcmdata/dctk.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace {

// The file in `data`, parsed; false when DCMTK cannot read it.
bool parse(const std::uint8_t* data, std::size_t size, DcmFileFormat& file) {
  if (size % 2 != 0) return false;  // DCMTK's buffer stream reads words
  DcmInputBufferStream in;
  in.setBuffer(data, static_cast<offile_off_t>(size));
  in.setEos();
  file.transferInit();
  const bool good = file.read(in, EXS_Unknown, EGL_noChange).good();
  file.transferEnd();
  in.releaseBuffer();
  return good && file.loadAllDataIntoMemory().good();
}

// Writes `file` in `xfer` over `data`; its new size, or 0 when it does not fit or cannot be
// written.
std::size_t write(DcmFileFormat& file, E_TransferSyntax xfer, std::uint8_t* data,
                  std::size_t maxSize) {
  std::vector<std::uint8_t> out(maxSize);
  DcmOutputBufferStream stream(out.data(), static_cast<offile_off_t>(out.size()));
  file.transferInit();
  const OFCondition status = file.write(stream, xfer, EET_ExplicitLength, nullptr);
  file.transferEnd();
  if (!status.good()) return 0;  // EC_StreamNotifyClient too: the buffer was too small
  void* written = nullptr;
  offile_off_t length = 0;
  stream.flushBuffer(written, length);
  if (length <= 0 || static_cast<std::size_t>(length) > maxSize) return 0;
  std::memcpy(data, written, static_cast<std::size_t>(length));
  return static_cast<std::size_t>(length);
}

// The same data set in another uncompressed transfer syntax (deflated included).
std::size_t reencode(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                     std::minstd_rand& rng) {
  DcmFileFormat file;
  if (!parse(data, size, file)) return 0;
  static const E_TransferSyntax kSyntaxes[] = {EXS_LittleEndianImplicit, EXS_LittleEndianExplicit,
                                               EXS_BigEndianExplicit,
                                               EXS_DeflatedLittleEndianExplicit};
  const E_TransferSyntax xfer = kSyntaxes[rng() % std::size(kSyntaxes)];
  if (file.getDataset()->chooseRepresentation(xfer, nullptr).bad()) return 0;
  return write(file, xfer, data, maxSize);
}

// Person-readable text in another Specific Character Set: bytes of that set, of a neighbouring one,
// escape sequences and invalid sequences, as real exports and broken ones write them.
std::size_t recodeText(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                       std::minstd_rand& rng) {
  DcmFileFormat file;
  if (!parse(data, size, file)) return 0;
  static const char* kCharsets[] = {
      "ISO_IR 100",        "ISO_IR 192",    "\\ISO 2022 IR 87",          "ISO_IR 144", "GB18030",
      "\\ISO 2022 IR 149", "ISO 2022 IR 6", "ISO_IR 13\\ISO 2022 IR 87", "NOT A SET"};
  static const std::string kPieces[] = {"M\xFC", "ller",         "\xC3\xBC", "\x1B$B", "\x1B(B",
                                        ";3",    "\xE5\xBF\x83", "\xFF\xFE", "^",      "=",
                                        "\\",    "\x9B",         " "};
  DcmDataset& ds = *file.getDataset();
  ds.putAndInsertString(DCM_SpecificCharacterSet, kCharsets[rng() % std::size(kCharsets)]);
  for (const DcmTagKey& key :
       {DCM_PatientName, DCM_StudyDescription, DCM_SeriesDescription, DCM_InstitutionName}) {
    std::string value;
    for (unsigned n = rng() % 8; n > 0; --n) value += kPieces[rng() % std::size(kPieces)];
    ds.putAndInsertString(key, value.c_str(), static_cast<Uint32>(value.size()));
  }
  return write(
      file, ds.getOriginalXfer() == EXS_Unknown ? EXS_LittleEndianExplicit : ds.getOriginalXfer(),
      data, maxSize);
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t maxSize, unsigned int seed) {
  std::minstd_rand rng(seed);
  std::size_t out = 0;
  switch (rng() % 10) {
    case 0:
      out = reencode(data, size, maxSize, rng);
      break;
    case 1:
      out = recodeText(data, size, maxSize, rng);
      break;
    default:
      break;
  }
  return out > 0 ? out : LLVMFuzzerMutate(data, size, maxSize);
}
