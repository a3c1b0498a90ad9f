// C-GET of a study into a staged folder (DimseClient.h's getStudy).

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <cstdio>

#include "Association.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pacs/DimseClient.h"

namespace fs = std::filesystem;

namespace flowlens::pacs {
namespace {

using detail::Association;
using detail::PresentationContext;

const char* const kGetModel = UID_GETStudyRootQueryRetrieveInformationModel;

std::vector<PresentationContext> getContexts() {
  std::vector<PresentationContext> contexts{{kGetModel, detail::uncompressedTransferSyntaxes()}};
  for (const auto& c : detail::storageClasses())
    contexts.push_back({c, detail::storageTransferSyntaxes(), ASC_SC_ROLE_SCP});
  return contexts;
}

// An SCU whose C-GET stores each image in `folder` under a name of its own, counts them and
// reports progress, and stops when the progress is cancelled.
class GetScu final : public Association {
 public:
  GetScu(const PacsPeer& peer, fs::path folder, const Progress& progress)
      : Association(peer, getContexts()), folder_(std::move(folder)), progress_(progress) {
    setStorageMode(DCMSCU_STORAGE_DISK);
    setStorageDir(folder_.string().c_str());
  }

  std::size_t stored = 0, bytes = 0;
  long completed = 0, failed = 0, warnings = 0, remaining = -1;
  Uint16 lastStatus = STATUS_Pending;
  bool cancelled = false;

 protected:
  OFString createStorageFilename(DcmDataset*) override {
    char name[32];
    std::snprintf(name, sizeof name, "image_%05zu.dcm", stored + 1);
    lastFile_ = folder_ / name;
    return lastFile_.string().c_str();
  }

  OFCondition handleSTORERequest(const T_ASC_PresentationContextID presID,
                                 DcmDataset* incomingObject, OFBool& continueSession,
                                 Uint16& storeStatus) override {
    const OFCondition condition =
        Association::handleSTORERequest(presID, incomingObject, continueSession, storeStatus);
    if (condition.good() && storeStatus == STATUS_Success) {
      ++stored;
      std::error_code error;
      bytes += static_cast<std::size_t>(fs::file_size(lastFile_, error));
    }
    report();
    if (progress_.cancelRequested()) {
      cancelled = true;
      continueSession = OFFalse;
    }
    return condition;
  }

  OFCondition handleCGETResponse(const T_ASC_PresentationContextID presID,
                                 RetrieveResponse* response, OFBool& continueSession) override {
    if (response) {
      lastStatus = response->m_status;
      completed = response->m_numberOfCompletedSubops;
      failed = response->m_numberOfFailedSubops;
      warnings = response->m_numberOfWarningSubops;
      remaining = response->m_numberOfRemainingSubops;
    }
    return Association::handleCGETResponse(presID, response, continueSession);
  }

 private:
  void report() const {
    const double total = remaining >= 0 ? double(stored) + double(remaining) : 0.0;
    progress_.report("retrieving", total > 0.0 ? double(stored) / total : 0.0);
  }

  fs::path folder_, lastFile_;
  const Progress& progress_;
};

}  // namespace

RetrieveSummary getStudy(const PacsPeer& peer, const std::string& studyInstanceUid,
                         const fs::path& out, const Progress& progress) {
  StudyQuery q;
  q.studyInstanceUid = studyInstanceUid;
  checkQuery(q);
  if (studyInstanceUid.empty()) throw InputError("a retrieve needs the study instance UID");
  StagedDirectory staged(out);
  GetScu scu(peer, staged.path(), progress);
  DcmDataset keys;
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
  keys.putAndInsertString(DCM_StudyInstanceUID, studyInstanceUid.c_str());
  progress.report("retrieving", 0.0);
  const OFCondition condition =
      scu.sendCGETRequest(scu.contextFor(kGetModel, "C-GET"), &keys, nullptr);
  if (scu.cancelled) {
    scu.abortAssociation();
    throw CancelledError();
  }
  const std::string arrived = std::to_string(scu.stored) + " image(s) arrived";
  const std::string nothing = "; nothing was written to " + out.string();
  if (condition.bad())
    throw NetworkError("C-GET of study " + studyInstanceUid + " from " + describe(peer) +
                       " broke off (" + condition.text() + "): partial, " + arrived + nothing);
  if (scu.lastStatus != STATUS_Success || scu.failed > 0 || scu.warnings > 0)
    throw NetworkError("C-GET of study " + studyInstanceUid + " from " + describe(peer) +
                       " was partial (final status " + detail::statusText(scu.lastStatus) + ", " +
                       std::to_string(scu.failed) + " failed, " + std::to_string(scu.warnings) +
                       " with warnings): " + arrived + nothing);
  if (scu.stored == 0)
    throw InputError("the PACS " + describe(peer) + " holds no images of study " +
                     studyInstanceUid);
  progress.report("retrieving", 1.0);
  staged.commit();
  return {scu.stored, scu.bytes};
}

}  // namespace flowlens::pacs
