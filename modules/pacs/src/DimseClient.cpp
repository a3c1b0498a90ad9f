#include "flowlens/pacs/DimseClient.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <memory>

#include "Association.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/Utf8.h"

namespace flowlens::pacs {
namespace {

using detail::Association;

const char* const kFindModel = UID_FINDStudyRootQueryRetrieveInformationModel;

bool isAscii(const std::string& text) {
  for (const unsigned char c : text)
    if (c >= 0x80) return false;
  return true;
}

// A DICOM DA value: eight digits.
bool isDate(const std::string& text) {
  if (text.size() != 8) return false;
  for (const char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

void checkText(const std::string& value, const char* key) {
  for (const unsigned char c : value)
    if (c < 0x20 || c == '\\')
      throw InputError(std::string("the query's ") + key +
                       " holds a backslash or a control character");
}

// The element's value in UTF-8 (the dataset was converted to it), or empty.
std::string text(DcmItem& item, const DcmTagKey& key) {
  OFString value;
  if (item.findAndGetOFStringArray(key, value).bad()) return "";
  return validUtf8(std::string(value.c_str()));
}

long count(DcmItem& item, const DcmTagKey& key) {
  OFString value;
  if (item.findAndGetOFString(key, value).bad() || value.empty()) return -1;
  try {
    return std::stol(value.c_str());
  } catch (const std::exception&) {
    return -1;
  }
}

// Every C-FIND response's identifier in UTF-8; NetworkError when the PACS ended with an error.
std::vector<std::unique_ptr<DcmDataset>> find(Association& association, DcmDataset& keys) {
  const T_ASC_PresentationContextID context = association.contextFor(kFindModel, "C-FIND");
  OFList<QRResponse*> responses;
  const OFCondition condition = association.sendFINDRequest(context, &keys, &responses);
  std::vector<std::unique_ptr<DcmDataset>> matches;
  Uint16 finalStatus = STATUS_Success;
  for (QRResponse* r : responses) {
    if (r->m_dataset && r->m_status != STATUS_Success) {
      // A match: its text in UTF-8 whatever character set the PACS answered in; a set DCMTK
      // cannot convert keeps its bytes, made valid UTF-8 by text().
      r->m_dataset->convertToUTF8();
      matches.emplace_back(static_cast<DcmDataset*>(r->m_dataset->clone()));
    }
    finalStatus = r->m_status;
    delete r;
  }
  if (condition.bad()) association.fail("C-FIND", condition);
  if (finalStatus != STATUS_Success && finalStatus != STATUS_FIND_Pending_MatchesAreContinuing &&
      finalStatus != STATUS_FIND_Pending_WarningUnsupportedOptionalKeys)
    throw NetworkError("C-FIND to " + describe(association.peer()) + " ended with status 0x" + [&] {
      char hex[8];
      std::snprintf(hex, sizeof hex, "%04x", finalStatus);
      return std::string(hex);
    }() + " (the PACS refused or could not do the query)");
  return matches;
}

}  // namespace

void echo(const PacsPeer& peer) {
  Association association(peer,
                          {{UID_VerificationSOPClass, detail::uncompressedTransferSyntaxes()}});
  const OFCondition condition =
      association.sendECHORequest(association.contextFor(UID_VerificationSOPClass, "C-ECHO"));
  if (condition.bad()) association.fail("C-ECHO", condition);
}

void checkQuery(const StudyQuery& q) {
  for (const auto& [value, key] : {std::pair{&q.patientId, "patient ID"},
                                   {&q.patientName, "patient name"},
                                   {&q.modality, "modality"},
                                   {&q.studyDescription, "study description"},
                                   {&q.accessionNumber, "accession number"}})
    checkText(*value, key);
  if (!q.studyDate.empty()) {
    const auto dash = q.studyDate.find('-');
    const std::string from = q.studyDate.substr(0, dash),
                      to = dash == std::string::npos ? "" : q.studyDate.substr(dash + 1);
    const bool ok = dash == std::string::npos
                        ? isDate(from)
                        : (from.empty() || isDate(from)) && (to.empty() || isDate(to)) &&
                              !(from.empty() && to.empty());
    if (!ok)
      throw InputError("the query's study date '" + q.studyDate +
                       "' is not YYYYMMDD, YYYYMMDD-YYYYMMDD, YYYYMMDD- or -YYYYMMDD");
  }
  for (const char c : q.studyInstanceUid)
    if (!((c >= '0' && c <= '9') || c == '.'))
      throw InputError("the query's study instance UID '" + q.studyInstanceUid +
                       "' holds a character other than digits and dots");
}

std::vector<StudyMatch> findStudies(const PacsPeer& peer, const StudyQuery& q) {
  checkQuery(q);
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
  if (!isAscii(q.patientName) || !isAscii(q.studyDescription))
    keys.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192");
  keys.putAndInsertString(DCM_StudyInstanceUID, q.studyInstanceUid.c_str());
  keys.putAndInsertString(DCM_PatientID, q.patientId.c_str());
  keys.putAndInsertString(DCM_PatientName, q.patientName.c_str());
  keys.putAndInsertString(DCM_StudyDate, q.studyDate.c_str());
  keys.putAndInsertString(DCM_StudyTime, "");
  keys.putAndInsertString(DCM_ModalitiesInStudy, q.modality.c_str());
  keys.putAndInsertString(DCM_StudyDescription, q.studyDescription.c_str());
  keys.putAndInsertString(DCM_AccessionNumber, q.accessionNumber.c_str());
  keys.putAndInsertString(DCM_NumberOfStudyRelatedSeries, "");
  keys.putAndInsertString(DCM_NumberOfStudyRelatedInstances, "");
  Association association(peer, {{kFindModel, detail::uncompressedTransferSyntaxes()}});
  std::vector<StudyMatch> out;
  for (const auto& d : find(association, keys)) {
    StudyMatch m;
    m.studyInstanceUid = text(*d, DCM_StudyInstanceUID);
    m.patientId = text(*d, DCM_PatientID);
    m.patientName = text(*d, DCM_PatientName);
    m.studyDate = text(*d, DCM_StudyDate);
    m.studyTime = text(*d, DCM_StudyTime);
    m.studyDescription = text(*d, DCM_StudyDescription);
    m.accessionNumber = text(*d, DCM_AccessionNumber);
    m.modalities = text(*d, DCM_ModalitiesInStudy);
    m.seriesCount = count(*d, DCM_NumberOfStudyRelatedSeries);
    m.instanceCount = count(*d, DCM_NumberOfStudyRelatedInstances);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<SeriesMatch> findSeries(const PacsPeer& peer, const std::string& studyInstanceUid) {
  StudyQuery q;
  q.studyInstanceUid = studyInstanceUid;
  checkQuery(q);
  if (studyInstanceUid.empty()) throw InputError("a series query needs the study instance UID");
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "SERIES");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyInstanceUid.c_str());
  keys.putAndInsertString(DCM_SeriesInstanceUID, "");
  keys.putAndInsertString(DCM_Modality, "");
  keys.putAndInsertString(DCM_SeriesDescription, "");
  keys.putAndInsertString(DCM_SeriesNumber, "");
  keys.putAndInsertString(DCM_NumberOfSeriesRelatedInstances, "");
  Association association(peer, {{kFindModel, detail::uncompressedTransferSyntaxes()}});
  std::vector<SeriesMatch> out;
  for (const auto& d : find(association, keys)) {
    SeriesMatch m;
    m.seriesInstanceUid = text(*d, DCM_SeriesInstanceUID);
    m.modality = text(*d, DCM_Modality);
    m.seriesDescription = text(*d, DCM_SeriesDescription);
    m.seriesNumber = text(*d, DCM_SeriesNumber);
    m.instanceCount = count(*d, DCM_NumberOfSeriesRelatedInstances);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace flowlens::pacs
