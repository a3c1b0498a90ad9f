// C-MOVE of a study to our own storage SCP (DimseClient.h's moveStudy).

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmnet/scp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "Association.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/pacs/DimseClient.h"

namespace fs = std::filesystem;

namespace flowlens::pacs {
namespace {

using detail::Association;

const char* const kMoveModel = UID_MOVEStudyRootQueryRetrieveInformationModel;

// The storage SCP a C-MOVE sends to: only the allowed AE titles and addresses, only C-STORE
// (and C-ECHO) of the storage classes we take, each image under a name of its own in `folder`,
// no more than maxBytes in all; listen() returns once stop() was called.
class Receiver final : public DcmSCP {
 public:
  Receiver(const PacsPeer& peer, const ReceiverOptions& options, fs::path folder,
           const Progress& progress)
      : options_(options), folder_(std::move(folder)), progress_(progress) {
    if (options_.allowedAets.empty()) options_.allowedAets = {peer.calledAet};
    if (options_.allowedHosts.empty()) options_.allowedHosts = {"127.0.0.1"};
    DcmSCPConfig& c = getConfig();
    c.setAETitle(peer.callingAet.c_str());
    c.setPort(static_cast<Uint16>(options_.port));
    c.setConnectionBlockingMode(DUL_NOBLOCK);
    c.setConnectionTimeout(1);  // how often listen() asks stopAfterConnectionTimeout()
    c.setDIMSEBlockingMode(DIMSE_NONBLOCKING);
    c.setDIMSETimeout(static_cast<Uint32>(peer.timeoutSeconds));  // an idle association ends
    c.setACSETimeout(static_cast<Uint32>(peer.timeoutSeconds));
    c.setHostLookupEnabled(OFFalse);
    OFList<OFString> syntaxes;
    for (const auto& s : detail::storageTransferSyntaxes()) syntaxes.push_back(s.c_str());
    for (const auto& s : detail::storageClasses())
      c.addPresentationContext(s.c_str(), syntaxes);  // the default role: the PACS is the SCU
    OFList<OFString> plain;
    for (const auto& s : detail::uncompressedTransferSyntaxes()) plain.push_back(s.c_str());
    c.addPresentationContext(UID_VerificationSOPClass, plain);
  }

  void stop() { stop_ = true; }
  std::size_t stored() const { return stored_; }
  std::size_t bytes() const { return bytes_; }
  std::size_t refused() const { return refused_; }
  bool overflowed() const { return overflowed_; }

 protected:
  OFBool checkCalledAETitleAccepted(const OFString& calledAE) override {
    return calledAE == getConfig().getAETitle();
  }
  // Every association request: refused unless its calling AE title and address are allowed.
  void notifyAssociationRequest(const T_ASC_Parameters& params,
                                DcmSCPActionType& desiredAction) override {
    std::string aet = params.DULparams.callingAPTitle;
    aet.erase(aet.find_last_not_of(' ') + 1);
    std::string host = params.DULparams.callingPresentationAddress;
    host = host.substr(0, host.find(':'));
    const auto allowed = [](const std::vector<std::string>& list, const std::string& value) {
      return std::find(list.begin(), list.end(), value) != list.end();
    };
    if (!allowed(options_.allowedAets, aet) || !allowed(options_.allowedHosts, host)) {
      ++refused_;
      desiredAction = DCMSCP_ACTION_REFUSE_ASSOCIATION;
    }
  }
  OFBool stopAfterConnectionTimeout() override { return stop_.load(); }
  OFBool stopAfterCurrentAssociation() override { return stop_.load(); }

  OFCondition handleIncomingCommand(T_DIMSE_Message* message,
                                    const DcmPresentationContextInfo& context) override {
    if (message->CommandField != DIMSE_C_STORE_RQ)
      return DcmSCP::handleIncomingCommand(message, context);
    // Cancelled: the association is aborted, so the PACS' sub-operations fail and the C-MOVE
    // ends.
    if (progress_.cancelRequested()) return DIMSE_ILLEGALASSOCIATION;
    T_DIMSE_C_StoreRQ& request = message->msg.CStoreRQ;
    char name[32];
    std::snprintf(name, sizeof name, "image_%05zu.dcm", stored_ + 1);
    const fs::path file = folder_ / name;
    OFCondition condition = receiveSTORERequest(request, context.presentationContextID,
                                                OFString(file.string().c_str()));
    if (condition.bad()) return condition;
    std::error_code error;
    const auto size = static_cast<std::size_t>(fs::file_size(file, error));
    Uint16 status = STATUS_Success;
    if (error || bytes_ + size > options_.maxBytes) {
      fs::remove(file, error);
      overflowed_ = true;
      status = STATUS_STORE_Refused_OutOfResources;
    } else {
      bytes_ += size;
      ++stored_;
    }
    return sendSTOREResponse(context.presentationContextID, request, status);
  }

 private:
  ReceiverOptions options_;
  fs::path folder_;
  const Progress& progress_;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> stored_{0}, bytes_{0}, refused_{0};
  std::atomic<bool> overflowed_{false};
};

}  // namespace

RetrieveSummary moveStudy(const PacsPeer& peer, const std::string& studyInstanceUid,
                          const fs::path& out, const ReceiverOptions& options,
                          const Progress& progress) {
  detail::checkStudyUid(studyInstanceUid, "a retrieve");
  if (options.port < 1 || options.port > 65535)
    throw InputError("the receiver's port " + std::to_string(options.port) + " is not in 1-65535");
  StagedDirectory staged(out);
  Association association(peer, {{kMoveModel, detail::uncompressedTransferSyntaxes()}});
  Receiver receiver(peer, options, staged.path(), progress);
  // The port first, so that one in use is said before the PACS is asked to send.
  if (const OFCondition open = receiver.openListenPort(); open.bad())
    throw NetworkError("our storage SCP cannot listen on port " + std::to_string(options.port) +
                       " (" + open.text() + "): choose another --move-port, one the PACS " +
                       describe(peer) + " knows for our AE title '" + peer.callingAet + "'");
  std::thread listener([&] { receiver.acceptAssociations(); });
  DcmDataset keys;
  detail::putStudyRetrieveKeys(keys, studyInstanceUid);
  progress.report("retrieving", 0.0);
  OFList<RetrieveResponse*> responses;
  const OFCondition condition = association.sendMOVERequest(
      association.contextFor(kMoveModel, "C-MOVE"), peer.callingAet.c_str(), &keys, &responses);
  Uint16 status = STATUS_Pending;
  long completed = 0, failed = 0, warnings = 0;
  for (RetrieveResponse* r : responses) {
    status = r->m_status;
    completed = r->m_numberOfCompletedSubops;
    failed = r->m_numberOfFailedSubops;
    warnings = r->m_numberOfWarningSubops;
    delete r;
  }
  // The last store's association may still be closing: wait for it, briefly.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (receiver.stored() < static_cast<std::size_t>(completed) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  receiver.stop();
  listener.join();
  progress.throwIfCancelled();
  std::string why;
  if (receiver.refused() > 0)
    why = "; our storage SCP refused " + std::to_string(receiver.refused()) +
          " association(s) from an AE title or address not allowed";
  if (receiver.overflowed()) why += "; images beyond the receiver's size limit were refused";
  if (completed == 0 && failed > 0)
    why += "; does the PACS know our AE title '" + peer.callingAet + "' at this host and port " +
           std::to_string(options.port) + "?";
  detail::requireComplete("C-MOVE", peer, studyInstanceUid, out,
                          {condition, status, completed, failed, warnings, receiver.stored(),
                           receiver.stored() == static_cast<std::size_t>(completed)},
                          why);
  progress.report("retrieving", 1.0);
  staged.commit();
  return {receiver.stored(), receiver.bytes()};
}

}  // namespace flowlens::pacs
