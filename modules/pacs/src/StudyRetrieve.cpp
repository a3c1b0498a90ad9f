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
  detail::checkStudyUid(studyInstanceUid, "a retrieve");
  StagedDirectory staged(out);
  GetScu scu(peer, staged.path(), progress);
  DcmDataset keys;
  detail::putStudyRetrieveKeys(keys, studyInstanceUid);
  progress.report("retrieving", 0.0);
  const OFCondition condition =
      scu.sendCGETRequest(scu.contextFor(kGetModel, "C-GET"), &keys, nullptr);
  if (scu.cancelled) {
    scu.abortAssociation();
    throw CancelledError();
  }
  detail::requireComplete(
      "C-GET", peer, studyInstanceUid, out,
      {condition, scu.lastStatus, scu.completed, scu.failed, scu.warnings, scu.stored});
  progress.report("retrieving", 1.0);
  staged.commit();
  return {scu.stored, scu.bytes};
}

}  // namespace flowlens::pacs
