#include "flowlens/dicom/StudyScanner.h"

#include <dcmtk/dcmdata/dcistrmb.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "DcmtkSetup.h"
#include "DicomAttributes.h"
#include "DicomPreScan.h"
#include "TextDecoding.h"
#include "VendorRecognition.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/InputFiles.h"
#include "flowlens/core/ParallelFor.h"

namespace fs = std::filesystem;

namespace flowlens::dicom {

std::string SeriesSummary::label() const {
  return "series " + std::to_string(seriesNumber) + " '" + description + "' (" + seriesInstanceUid +
         ")";
}

namespace {

using namespace detail;

// Values DCMTK keeps on disk instead of in memory while headers are read: the pixel data.
constexpr Uint32 kMaxHeaderValueLength = 4096;

struct ParsedFile {
  bool isDicom = false;
  std::string warning;
  std::string textNote;  // header text that could not be decoded (TextDecoder::problem)
  std::vector<fs::path> referencedFiles;  // from a DICOMDIR
  SeriesSummary series;
  StudyInfo study;
  PatientInfo patient;
  FileRecognition recognition;
};

// Files a DICOMDIR lists, as paths below its folder. A ReferencedFileID that would leave the
// folder (a "..", "." or absolute component) is skipped with a warning: a DICOMDIR must not make
// the scan read files elsewhere on the system.
std::vector<fs::path> referencedFiles(DcmDataset& ds, const fs::path& dicomdir,
                                      std::string& warning) {
  std::vector<fs::path> files;
  DcmSequenceOfItems* records = nullptr;
  if (ds.findAndGetSequence(DCM_DirectoryRecordSequence, records).bad() || records == nullptr) {
    return files;
  }
  for (unsigned long i = 0; i < records->card(); ++i) {
    const std::string parts = text(*records->getItem(i), DCM_ReferencedFileID);
    if (!parts.empty()) {
      fs::path p = dicomdir.parent_path();
      std::string part;
      bool inside = true;
      for (char c : parts + "\\") {
        if (c == '\\') {
          inside = inside && part != ".." && part != "." && part.find('/') == std::string::npos;
          if (!part.empty()) p /= part;
          part.clear();
        } else {
          part += c;
        }
      }
      if (inside) {
        files.push_back(p);
      } else {
        warning =
            "DICOMDIR " + dicomdir.string() + " lists '" + parts + "', outside its folder: skipped";
      }
    }
  }
  return files;
}

// Expected bytes of native pixel data; 0 when compressed (encapsulated or deflated), where the
// file size says nothing about the pixel data's.
std::size_t nativePixelBytes(DcmDataset& ds, const ImageRecord& r, long frames) {
  const DcmXfer xfer(ds.getOriginalXfer());
  if (xfer.isEncapsulated() || xfer.getStreamCompression() != ESC_none) return 0;
  return static_cast<std::size_t>(r.rows) * r.columns * frames * (r.bitsAllocated / 8);
}

// For native little-endian files whose last element is the pixel data, its byte offset: the
// decoder then reads the pixels directly (after checking the element header there) instead of
// parsing the file a second time.
void notePixelOffset(DcmDataset& ds, DcmElement* pixels, const fs::path& file, ImageRecord& r) {
  const E_TransferSyntax xfer = ds.getOriginalXfer();
  if (xfer != EXS_LittleEndianExplicit && xfer != EXS_LittleEndianImplicit) return;
  if (ds.card() == 0 || ds.getElement(ds.card() - 1) != pixels) return;
  const std::uint64_t size = fs::file_size(file);
  if (size < pixels->getLength()) return;
  r.pixelDataOffset = size - pixels->getLength();
  r.explicitVr = xfer == EXS_LittleEndianExplicit;
}

// DCMTK parses a file the pre-scan has read into memory from that memory: opening and reading it
// again costs as much as the parse. Mapped (large, multi-frame) files are read by DCMTK from
// disk, so that their pixel data stays there (values past kMaxHeaderValueLength are loaded only
// on demand from a file, never from a buffer).
OFCondition loadHeaders(DcmFileFormat& format, const fs::path& file, const FileBytes& bytes) {
  if (bytes.mapped() || bytes.data() == nullptr || bytes.size() % 2 != 0)
    return format.loadFile(file.c_str(), EXS_Unknown, EGL_noChange, kMaxHeaderValueLength,
                           ERM_autoDetect);
  DcmInputBufferStream stream;
  stream.setBuffer(bytes.data(), static_cast<offile_off_t>(bytes.size()));
  stream.setEos();
  format.transferInit();  // as DcmFileFormat::loadFile does around its read
  const OFCondition status = format.read(stream, EXS_Unknown, EGL_noChange, kMaxHeaderValueLength);
  format.transferEnd();
  stream.releaseBuffer();
  return status;
}

// The image-plane elements of a classic image that are missing or do not read as numbers, each
// named with what it holds ("" when all read).
std::string unreadablePlaneElements(DcmDataset& ds) {
  const std::pair<DcmTagKey, unsigned long> elements[] = {
      {DCM_ImagePositionPatient, 3}, {DCM_ImageOrientationPatient, 6}, {DCM_PixelSpacing, 2}};
  std::string out;
  for (const auto& [key, count] : elements) {
    std::string problem;
    if (!ds.tagExistsWithValue(key)) {
      problem = " missing";
    } else {
      for (unsigned long i = 0; i < count && problem.empty(); ++i)
        if (!number(ds, key, i))
          problem = " is '" + text(ds, key).substr(0, 60) + "', not " + std::to_string(count) +
                    " numbers";
    }
    if (!problem.empty()) out += (out.empty() ? "" : "; ") + elementName(key) + problem;
  }
  return out;
}

ParsedFile parseFile(const fs::path& file) {
  ParsedFile out;
  const FileBytes bytes(file);
  if (const PreScanResult check = preScanDicomBytes(bytes); !check.problem.empty()) {
    out.warning = check.hasPreamble ? "unreadable or truncated DICOM file " + file.string() + " (" +
                                          check.problem + "): skipped"
                                    : "not a DICOM file " + file.string() + ": skipped";
    return out;
  }
  DcmFileFormat format;
  const OFCondition status = loadHeaders(format, file, bytes);
  DcmDataset& ds = *format.getDataset();
  std::string sopClass = text(ds, DCM_SOPClassUID);
  if (sopClass.empty() && status.good()) {
    // A DICOMDIR names its SOP class only in the file meta information.
    sopClass = text(*format.getMetaInfo(), DCM_MediaStorageSOPClassUID);
  }
  if (status.bad() || sopClass.empty()) {
    const bool looksDicom = status.good() || ds.card() > 3;
    out.warning = (looksDicom ? "unreadable or truncated DICOM file " : "not a DICOM file ") +
                  file.string() + " (" + (status.bad() ? status.text() : "no SOP Class UID") +
                  "): skipped";
    return out;
  }
  out.isDicom = true;
  if (sopClass == UID_MediaStorageDirectoryStorage) {
    out.referencedFiles = referencedFiles(ds, file, out.warning);
    return out;
  }
  SeriesSummary& s = out.series;
  TextDecoder forPeople(ds);
  s.studyInstanceUid = text(ds, DCM_StudyInstanceUID);
  s.seriesInstanceUid = text(ds, DCM_SeriesInstanceUID);
  s.frameOfReferenceUid = text(ds, DCM_FrameOfReferenceUID);
  s.seriesNumber = static_cast<int>(number(ds, DCM_SeriesNumber).value_or(0.0));
  s.description = forPeople(ds, DCM_SeriesDescription);
  s.modality = text(ds, DCM_Modality);
  s.manufacturer = forPeople(ds, DCM_Manufacturer);
  s.acquisitionNumber = text(ds, DCM_AcquisitionNumber);
  s.seriesTime = text(ds, DCM_SeriesTime);
  out.patient = {forPeople(ds, DCM_PatientName, true), forPeople(ds, DCM_PatientID),
                 text(ds, DCM_PatientBirthDate), text(ds, DCM_PatientSex)};
  out.study.studyInstanceUid = s.studyInstanceUid;
  out.study.studyDate = text(ds, DCM_StudyDate);
  out.study.studyDescription = forPeople(ds, DCM_StudyDescription);
  out.study.frameOfReferenceUid = s.frameOfReferenceUid;
  out.study.manufacturer = s.manufacturer;
  out.study.modelName = forPeople(ds, DCM_ManufacturerModelName);
  out.textNote = forPeople.problem();
  out.study.fieldStrengthT = number(ds, DCM_MagneticFieldStrength).value_or(0.0);

  if (s.modality != "MR") {
    out.recognition.ignoredReason =
        "modality " + (s.modality.empty() ? "missing" : s.modality) + ", not MR";
    return out;
  }
  ImageRecord base;
  base.file = file;
  base.rows = static_cast<int>(number(ds, DCM_Rows).value_or(0.0));
  base.columns = static_cast<int>(number(ds, DCM_Columns).value_or(0.0));
  base.bitsAllocated = static_cast<int>(number(ds, DCM_BitsAllocated).value_or(16.0));
  base.bitsStored = static_cast<int>(number(ds, DCM_BitsStored).value_or(base.bitsAllocated));
  base.pixelRepresentation = static_cast<int>(number(ds, DCM_PixelRepresentation).value_or(0.0));
  DcmElement* pixels = nullptr;
  if (ds.findAndGetElement(DCM_PixelData, pixels).bad() || base.rows <= 0 || base.columns <= 0) {
    out.recognition.ignoredReason = "no image pixel data";
    return out;
  }
  if (base.bitsAllocated != 8 && base.bitsAllocated != 16) {
    out.recognition.ignoredReason =
        "Bits Allocated " + std::to_string(base.bitsAllocated) + " not supported (8 or 16)";
    return out;
  }
  const E_TransferSyntax xfer = ds.getOriginalXfer();
  if (!canDecode(xfer)) {
    out.warning = file.string() + ": transfer syntax " + DcmXfer(xfer).getXferName() +
                  " cannot be decoded by this build's DCMTK (transcode it, e.g. gdcmconv --raw): "
                  "skipped";
    out.isDicom = false;
    return out;
  }
  const long frames = static_cast<long>(number(ds, DCM_NumberOfFrames).value_or(1.0));
  const std::size_t expected = nativePixelBytes(ds, base, frames);
  if (expected > 0 && (pixels->getLength() < expected || fs::file_size(file) < expected)) {
    out.warning = "truncated DICOM file " + file.string() + " (pixel data shorter than " +
                  std::to_string(expected) + " bytes): skipped";
    out.isDicom = false;
    return out;
  }

  notePixelOffset(ds, pixels, file, base);
  if (sopClass == UID_EnhancedMRImageStorage) {
    out.recognition = recogniseEnhanced(ds, base);
    return out;
  }
  if (const std::string unreadable = unreadablePlaneElements(ds); !unreadable.empty()) {
    out.recognition.ignoredReason = unreadable;
    return out;
  }
  const auto ipp = vector3(ds, DCM_ImagePositionPatient);
  const auto row = vector3(ds, DCM_ImageOrientationPatient, 0);
  const auto col = vector3(ds, DCM_ImageOrientationPatient, 3);
  const auto spacingRow = number(ds, DCM_PixelSpacing, 0);
  const auto spacingCol = number(ds, DCM_PixelSpacing, 1);
  base.positionLps = *ipp;
  base.rowDirection = row->normalized();
  base.columnDirection = col->normalized();
  base.rowSpacingMm = *spacingRow;
  base.columnSpacingMm = *spacingCol;
  base.spacingBetweenSlicesMm = number(ds, DCM_SpacingBetweenSlices);
  base.triggerTimeMs = number(ds, DCM_TriggerTime);
  out.recognition = recogniseClassic(ds, base);
  return out;
}

}  // namespace

ScanResult scanDirectory(const fs::path& root, const Progress& progress) {
  InputFileList list = listInputFiles(root);
  prepareDcmtk();
  ScanResult result;
  result.root = root;
  result.warnings = std::move(list.warnings);
  std::vector<fs::path> files = std::move(list.files);
  // The files already listed, by real path: filled only when a DICOMDIR names files, since
  // resolving thousands of paths costs more than reading their headers in parallel.
  std::set<fs::path> known;

  std::vector<ParsedFile> parsed(files.size());
  std::size_t begin = 0;
  // Parse in passes: a DICOMDIR may add files that were not below root.
  while (begin < files.size()) {
    const std::size_t end = files.size();
    parsed.resize(end);
    // Chunks keep progress reports and cancellation on the calling thread.
    const std::size_t chunk = std::max<std::size_t>(64, (end - begin) / 50);
    for (std::size_t from = begin; from < end; from += chunk) {
      progress.throwIfCancelled();
      progress.report("reading DICOM headers",
                      static_cast<double>(from) / static_cast<double>(end));
      parallelFor(from, std::min(end, from + chunk),
                  [&](std::size_t i) { parsed[i] = parseFile(files[i]); });
    }
    progress.report("reading DICOM headers", 1.0);
    for (std::size_t i = begin; i < end; ++i) {
      if (!parsed[i].referencedFiles.empty() && known.empty())
        for (const auto& f : files) known.insert(fs::weakly_canonical(f));
      for (const auto& ref : parsed[i].referencedFiles) {
        if (fs::is_regular_file(ref) && known.insert(fs::weakly_canonical(ref)).second) {
          files.push_back(ref);
        } else if (!fs::is_regular_file(ref)) {
          result.warnings.push_back("DICOMDIR " + files[i].string() + " lists missing file " +
                                    ref.string());
        }
      }
    }
    begin = end;
  }

  result.filesSeen = files.size();
  std::map<std::string, std::size_t> seriesIndex;
  std::set<std::string> studiesSeen;
  bool havePatient = false;
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    ParsedFile& p = parsed[i];
    if (!p.warning.empty()) result.warnings.push_back(p.warning);
    if (!p.isDicom || !p.referencedFiles.empty() || p.series.seriesInstanceUid.empty()) continue;
    auto [it, inserted] = seriesIndex.try_emplace(p.series.seriesInstanceUid, result.series.size());
    if (inserted) result.series.push_back(p.series);
    SeriesSummary& s = result.series[it->second];
    ++s.fileCount;
    if (s.vendorStyle.empty()) s.vendorStyle = p.recognition.vendorStyle;
    if (s.vencSource.empty()) s.vencSource = p.recognition.vencSource;
    for (const std::string& n : {p.recognition.note, p.textNote})
      if (!n.empty() && std::find(s.notes.begin(), s.notes.end(), n) == s.notes.end())
        s.notes.push_back(n);
    if (!p.recognition.ignoredReason.empty()) {
      if (s.ignoredReason.empty()) s.ignoredReason = p.recognition.ignoredReason;
      continue;
    }
    for (ImageRecord& r : p.recognition.images) {
      r.seriesIndex = it->second;
      ++s.imageCount;
      ++(r.role == ImageRole::Magnitude ? s.magnitudeImages : s.velocityImages);
      result.images.push_back(std::move(r));
    }
    if (!havePatient && !p.recognition.images.empty()) {
      result.patient = p.patient;
      havePatient = true;
    }
    if (studiesSeen.insert(p.study.studyInstanceUid).second) result.studies.push_back(p.study);
  }
  // A series with some usable images is not ignored as a whole.
  for (auto& s : result.series) {
    if (s.imageCount > 0) s.ignoredReason.clear();
  }
  return result;
}

}  // namespace flowlens::dicom
