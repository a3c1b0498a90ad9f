#include "flowlens/pacs/DimseClient.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <initializer_list>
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

namespace {

// Each returned text field of a match and its tag, which the query asks for (with the value to
// match, or empty: return it).
template <typename Match>
struct TextKey {
  std::string Match::*field;
  DcmTagKey tag;
};
const TextKey<StudyMatch> kStudyText[] = {{&StudyMatch::studyInstanceUid, DCM_StudyInstanceUID},
                                          {&StudyMatch::patientId, DCM_PatientID},
                                          {&StudyMatch::patientName, DCM_PatientName},
                                          {&StudyMatch::studyDate, DCM_StudyDate},
                                          {&StudyMatch::studyTime, DCM_StudyTime},
                                          {&StudyMatch::modalities, DCM_ModalitiesInStudy},
                                          {&StudyMatch::studyDescription, DCM_StudyDescription},
                                          {&StudyMatch::accessionNumber, DCM_AccessionNumber}};
const TextKey<SeriesMatch> kSeriesText[] = {
    {&SeriesMatch::seriesInstanceUid, DCM_SeriesInstanceUID},
    {&SeriesMatch::modality, DCM_Modality},
    {&SeriesMatch::seriesDescription, DCM_SeriesDescription},
    {&SeriesMatch::seriesNumber, DCM_SeriesNumber}};

// The query's keys: the level, `values` (a match's fields to match, empty: any) for `textKeys`,
// and the count tags to return.
template <typename Match, std::size_t N>
void putKeys(DcmDataset& keys, const char* level, const Match& values,
             const TextKey<Match> (&textKeys)[N], std::initializer_list<DcmTagKey> counts) {
  keys.putAndInsertString(DCM_QueryRetrieveLevel, level);
  for (const auto& k : textKeys) keys.putAndInsertString(k.tag, (values.*k.field).c_str());
  for (const auto& tag : counts) keys.putAndInsertString(tag, "");
}

template <typename Match, std::size_t N>
Match readMatch(DcmItem& d, const TextKey<Match> (&textKeys)[N]) {
  Match m;
  for (const auto& k : textKeys) m.*k.field = text(d, k.tag);
  return m;
}

}  // namespace

std::vector<StudyMatch> findStudies(const PacsPeer& peer, const StudyQuery& q) {
  checkQuery(q);
  StudyMatch values;
  values.studyInstanceUid = q.studyInstanceUid;
  values.patientId = q.patientId;
  values.patientName = q.patientName;
  values.studyDate = q.studyDate;
  values.modalities = q.modality;
  values.studyDescription = q.studyDescription;
  values.accessionNumber = q.accessionNumber;
  DcmDataset keys;
  if (!isAscii(q.patientName) || !isAscii(q.studyDescription))
    keys.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 192");
  putKeys(keys, "STUDY", values, kStudyText,
          {DCM_NumberOfStudyRelatedSeries, DCM_NumberOfStudyRelatedInstances});
  Association association(peer, {{kFindModel, detail::uncompressedTransferSyntaxes()}});
  std::vector<StudyMatch> out;
  for (const auto& d : find(association, keys)) {
    StudyMatch m = readMatch(*d, kStudyText);
    m.seriesCount = count(*d, DCM_NumberOfStudyRelatedSeries);
    m.instanceCount = count(*d, DCM_NumberOfStudyRelatedInstances);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<SeriesMatch> findSeries(const PacsPeer& peer, const std::string& studyInstanceUid) {
  detail::checkStudyUid(studyInstanceUid, "a series query");
  DcmDataset keys;
  keys.putAndInsertString(DCM_StudyInstanceUID, studyInstanceUid.c_str());
  putKeys(keys, "SERIES", SeriesMatch{}, kSeriesText, {DCM_NumberOfSeriesRelatedInstances});
  Association association(peer, {{kFindModel, detail::uncompressedTransferSyntaxes()}});
  std::vector<SeriesMatch> out;
  for (const auto& d : find(association, keys)) {
    SeriesMatch m = readMatch(*d, kSeriesText);
    m.instanceCount = count(*d, DCM_NumberOfSeriesRelatedInstances);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace flowlens::pacs
