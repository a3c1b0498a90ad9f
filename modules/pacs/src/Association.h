#pragma once
// Internal: a DCMTK SCU for one PACS, its presentation contexts proposed and its association
// negotiated, with DCMTK's conditions turned into NetworkErrors that say what to check.

#include <dcmtk/dcmnet/scu.h>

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
