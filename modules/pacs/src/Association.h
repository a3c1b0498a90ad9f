#pragma once
// Internal: a DCMTK SCU for one PACS, its presentation contexts proposed and its association
// negotiated, with DCMTK's conditions turned into NetworkErrors that say what to check.

#include <dcmtk/dcmnet/scu.h>

#include <filesystem>
#include <string>
#include <vector>

#include "flowlens/pacs/PacsPeer.h"

namespace flowlens::pacs::detail {

struct PresentationContext {
  std::string abstractSyntax;
  std::vector<std::string> transferSyntaxes;
  T_ASC_SC_ROLE role = ASC_SC_ROLE_DEFAULT;
};

// The uncompressed transfer syntaxes every SCP takes: explicit VR little endian first.
std::vector<std::string> uncompressedTransferSyntaxes();
// The storage classes of a 4D flow study and of FlowLens' results, which a PACS may send us
// (C-GET's and C-MOVE's sub-operations), and the transfer syntaxes we take them in: uncompressed
// first, then the lossless compressed ones FlowLens imports.
std::vector<std::string> storageClasses();
std::vector<std::string> storageTransferSyntaxes();
// "0xb000", for messages.
std::string statusText(Uint16 status);

// InputError for a study instance UID that is empty or malformed; `what` needs it ("a retrieve").
void checkStudyUid(const std::string& uid, const char* what);
// The identifier of a retrieve of one whole study.
void putStudyRetrieveKeys(DcmDataset& keys, const std::string& uid);

// How a C-GET or a C-MOVE ended.
struct RetrieveOutcome {
  OFCondition condition;                         // of the exchange with the PACS
  Uint16 status = 0;                             // the PACS' final status
  long completed = 0, failed = 0, warnings = 0;  // its sub-operations
  std::size_t stored = 0;                        // images we wrote
  bool allArrived = true;                        // as many as the PACS says it sent
};
// Returns when the retrieve of `uid` into `out` is complete. Otherwise NetworkError saying it is
// partial, what arrived, `why` and that nothing was written; InputError when the PACS holds no
// image of the study.
void requireComplete(const char* service, const PacsPeer& peer, const std::string& uid,
                     const std::filesystem::path& out, const RetrieveOutcome& outcome,
                     const std::string& why = "");

class Association : public DcmSCU {
 public:
  // Connects and negotiates (NetworkError when the PACS cannot be reached or refuses).
  Association(const PacsPeer& peer, const std::vector<PresentationContext>& contexts);
  ~Association() override;
  Association(const Association&) = delete;
  Association& operator=(const Association&) = delete;

  // The accepted context for `abstractSyntax` (NetworkError naming the service when the PACS
  // accepted none).
  T_ASC_PresentationContextID contextFor(const std::string& abstractSyntax, const char* service);
  // NetworkError for a failed DIMSE exchange: "C-FIND to ORTHANC at host:port: <what>".
  [[noreturn]] void fail(const char* service, const OFCondition& condition) const;
  const PacsPeer& peer() const { return peer_; }

 private:
  PacsPeer peer_;
};

}  // namespace flowlens::pacs::detail
