#pragma once
// The PACS client over DIMSE (DCMTK's dcmnet): C-ECHO, C-FIND at study and series level, and
// C-GET of a whole study into a folder that appears only when every image arrived
// (docs/pacs.md). Each call opens its own association and releases it. Failures to reach the PACS
// or refusals by it are NetworkError naming the PACS and what to check; bad query values are
// InputError.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "flowlens/core/Progress.h"
#include "flowlens/pacs/PacsPeer.h"

namespace flowlens::pacs {

// C-ECHO: returns when the PACS answered.
void echo(const PacsPeer& peer);

// Matching keys of a study-level query; empty: any. Text keys may hold DICOM wildcards (* and ?);
// a patient name with characters beyond ASCII is sent in UTF-8 (ISO_IR 192).
struct StudyQuery {
  std::string patientId;
  std::string patientName;  // DICOM PN: FAMILY^GIVEN
  std::string studyDate;    // YYYYMMDD, or a range YYYYMMDD-YYYYMMDD, YYYYMMDD- or -YYYYMMDD
  std::string modality;     // one of the study's modalities, e.g. MR
  std::string studyDescription;
  std::string accessionNumber;
  std::string studyInstanceUid;
};
// InputError naming the key when a date or a UID is malformed, or a value holds a backslash or
// a control character.
void checkQuery(const StudyQuery& query);

// What a PACS says of a study or a series, in UTF-8 (decoded by the response's Specific
// Character Set). Counts are -1 when the PACS did not say.
struct StudyMatch {
  std::string studyInstanceUid, patientId, patientName, studyDate, studyTime, studyDescription,
      accessionNumber, modalities;
  long seriesCount = -1, instanceCount = -1;
};
struct SeriesMatch {
  std::string seriesInstanceUid, modality, seriesDescription, seriesNumber;
  long instanceCount = -1;
};

// C-FIND in the Study Root model.
std::vector<StudyMatch> findStudies(const PacsPeer& peer, const StudyQuery& query);
std::vector<SeriesMatch> findSeries(const PacsPeer& peer, const std::string& studyInstanceUid);

// C-GET of every instance of a study into `out`, under names made here (image_00001.dcm, ...,
// never from values in the data), staged and renamed onto `out` only when the PACS reports
// every sub-operation done and none failed (out follows docs/cli.md's rules for result folders).
// A partial retrieve (failed or aborted sub-operations, an association that broke) is a
// NetworkError that says how many arrived, and leaves `out` as it was. Progress per image;
// cancellable (C-CANCEL, then the association is aborted).
struct RetrieveSummary {
  std::size_t images = 0;
  std::size_t bytes = 0;
};
RetrieveSummary getStudy(const PacsPeer& peer, const std::string& studyInstanceUid,
                         const std::filesystem::path& out, const Progress& progress = {});

// Our storage SCP for C-MOVE: the PACS connects back to it to send the images.
struct ReceiverOptions {
  int port = 11112;
  // The AE titles allowed to store (empty: the PACS' own called AE title only).
  std::vector<std::string> allowedAets;
  // The addresses allowed to connect (empty: 127.0.0.1 only). DCMTK 3.6.7's SCP listens on
  // every interface; a connection from another address is refused at the association.
  std::vector<std::string> allowedHosts;
  std::size_t maxBytes = std::size_t(8) << 30;  // the study's size beyond which images are refused
};

// C-MOVE of every instance of a study to our own storage SCP (ReceiverOptions; the PACS must know
// our AE title with this host and port), written as getStudy writes (names of our own, staged,
// partial: NetworkError and nothing written). The SCP refuses associations from AE titles and
// addresses not allowed, images beyond maxBytes, and drops an association idle for the peer's
// timeout.
RetrieveSummary moveStudy(const PacsPeer& peer, const std::string& studyInstanceUid,
                          const std::filesystem::path& out, const ReceiverOptions& receiver,
                          const Progress& progress = {});

}  // namespace flowlens::pacs
