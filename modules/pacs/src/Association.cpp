#include "Association.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmnet/diutil.h>
#include <dcmtk/oflog/oflog.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "flowlens/core/Error.h"
#include "flowlens/pacs/DimseClient.h"

namespace flowlens::pacs::detail {
namespace {

// Once per process: DCMTK's log off, and Nagle's algorithm off on DICOM connections. Debian's
// DCMTK leaves it on unless the environment says TCP_NODELAY=1; with the peer's delayed ACK each
// small message (a C-STORE response, a C-FIND match) then waits about 40 ms, which made a C-GET
// of 72 images take 6.4 s instead of 0.2 s. A TCP_NODELAY the user set is kept.
void prepareDcmtkNetwork() {
  static std::once_flag once;
  std::call_once(once, [] {
    OFLog::getLogger("dcmtk").setLogLevel(OFLogger::OFF_LOG_LEVEL);
    ::setenv("TCP_NODELAY", "1", 0);
  });
}

// What a failed connection or negotiation means to the user.
std::string connectionProblem(const PacsPeer& peer, const OFCondition& condition) {
  const std::string text = condition.text();
  if (condition == DUL_ASSOCIATIONREJECTED)
    return "it refused the association; check the called AE title '" + peer.calledAet +
           "' and that the PACS knows ours, '" + peer.callingAet + "'";
  if (text.find("Connection refused") != std::string::npos)
    return "nothing listens there (connection refused); check the host and port";
  if (text.find("timed out") != std::string::npos || text.find("Timeout") != std::string::npos ||
      text.find("timeout") != std::string::npos || text.find("in progress") != std::string::npos)
    return "no answer within " + std::to_string(peer.timeoutSeconds) +
           " s; check the host, the port and the network";
  if (text.find("Name or service not known") != std::string::npos ||
      text.find("Unknown host") != std::string::npos ||
      text.find("unknown host") != std::string::npos)
    return "an unknown host name";
  return "not reached (" + text + ")";
}

}  // namespace

std::vector<std::string> uncompressedTransferSyntaxes() {
  return {UID_LittleEndianExplicitTransferSyntax, UID_LittleEndianImplicitTransferSyntax};
}

std::vector<std::string> storageClasses() {
  return {UID_MRImageStorage,
          UID_EnhancedMRImageStorage,
          UID_EnhancedMRColorImageStorage,
          UID_MRSpectroscopyStorage,
          UID_RawDataStorage,
          UID_SecondaryCaptureImageStorage,
          UID_MultiframeTrueColorSecondaryCaptureImageStorage,
          UID_SegmentationStorage,
          UID_EncapsulatedPDFStorage,
          UID_BasicTextSRStorage,
          UID_EnhancedSRStorage,
          UID_ComprehensiveSRStorage,
          UID_CTImageStorage};
}

std::vector<std::string> storageTransferSyntaxes() {
  auto out = uncompressedTransferSyntaxes();
  for (const char* s : {UID_JPEGProcess14SV1TransferSyntax, UID_JPEGLSLosslessTransferSyntax,
                        UID_RLELosslessTransferSyntax, UID_JPEG2000LosslessOnlyTransferSyntax,
                        UID_DeflatedExplicitVRLittleEndianTransferSyntax})
    out.emplace_back(s);
  return out;
}

std::string statusText(Uint16 status) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%04x", status);
  return text;
}

void checkStudyUid(const std::string& uid, const char* what) {
  StudyQuery q;
  q.studyInstanceUid = uid;
  checkQuery(q);
  if (uid.empty()) throw InputError(std::string(what) + " needs the study instance UID");
}

void putStudyRetrieveKeys(DcmDataset& keys, const std::string& uid) {
  keys.putAndInsertString(DCM_QueryRetrieveLevel, "STUDY");
  keys.putAndInsertString(DCM_StudyInstanceUID, uid.c_str());
}

void requireComplete(const char* service, const PacsPeer& peer, const std::string& uid,
                     const std::filesystem::path& out, const RetrieveOutcome& o,
                     const std::string& why) {
  const std::string what = std::string(service) + " of study " + uid + " from " + describe(peer);
  const std::string arrived = std::to_string(o.stored) + " image(s) arrived";
  const std::string nothing = "; nothing was written to " + out.string();
  if (o.condition.bad())
    throw NetworkError(what + " broke off (" + o.condition.text() + "): partial, " + arrived + why +
                       nothing);
  if (o.status != STATUS_Success || o.failed > 0 || o.warnings > 0 || !o.allArrived)
    throw NetworkError(what + " was partial (final status " + statusText(o.status) + ", " +
                       std::to_string(o.completed) + " done, " + std::to_string(o.failed) +
                       " failed, " + std::to_string(o.warnings) + " with warnings): " + arrived +
                       why + nothing);
  if (o.stored == 0)
    throw InputError("the PACS " + describe(peer) + " holds no images of study " + uid);
}

Association::Association(const PacsPeer& peer, const std::vector<PresentationContext>& contexts)
    : peer_(peer) {
  checkPeer(peer);
  prepareDcmtkNetwork();
  setAETitle(peer.callingAet.c_str());
  setPeerHostName(peer.host.c_str());
  setPeerPort(static_cast<Uint16>(peer.port));
  setPeerAETitle(peer.calledAet.c_str());
  setConnectionTimeout(peer.timeoutSeconds);
  setACSETimeout(static_cast<Uint32>(peer.timeoutSeconds));
  setDIMSETimeout(static_cast<Uint32>(peer.timeoutSeconds));
  setDIMSEBlockingMode(DIMSE_NONBLOCKING);
  for (const auto& c : contexts) {
    OFList<OFString> syntaxes;
    for (const auto& s : c.transferSyntaxes) syntaxes.push_back(s.c_str());
    addPresentationContext(c.abstractSyntax.c_str(), syntaxes, c.role);
  }
  OFCondition condition = initNetwork();
  if (condition.bad())
    throw NetworkError("cannot set up DICOM networking: " + std::string(condition.text()));
  condition = negotiateAssociation();
  if (condition.bad())
    throw NetworkError("the PACS " + describe(peer) + ": " + connectionProblem(peer, condition));
}

Association::~Association() {
  if (isConnected()) releaseAssociation();
}

T_ASC_PresentationContextID Association::contextFor(const std::string& abstractSyntax,
                                                    const char* service) {
  const T_ASC_PresentationContextID id = findAnyPresentationContextID(abstractSyntax.c_str(), "");
  if (id == 0)
    throw NetworkError("the PACS " + describe(peer_) + " does not offer " + service +
                       " to us (no presentation context accepted for " + abstractSyntax + ")");
  return id;
}

void Association::fail(const char* service, const OFCondition& condition) const {
  if (condition == DUL_PEERABORTEDASSOCIATION)
    throw NetworkError(std::string(service) + " to " + describe(peer_) +
                       ": the PACS aborted the association; check that it allows our AE title '" +
                       peer_.callingAet + "' to use " + service);
  throw NetworkError(std::string(service) + " to " + describe(peer_) +
                     " failed: " + condition.text());
}

}  // namespace flowlens::pacs::detail
