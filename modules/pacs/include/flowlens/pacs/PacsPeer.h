#pragma once
// A PACS as FlowLens talks to it over DICOM networking (DIMSE): where it listens, the AE titles
// on both ends and how long to wait (docs/pacs.md).

#include <string>

namespace flowlens::pacs {

inline constexpr const char* kDefaultCallingAet = "FLOWLENS";

struct PacsPeer {
  std::string host = "127.0.0.1";
  int port = 104;
  std::string calledAet;                        // the PACS' AE title
  std::string callingAet = kDefaultCallingAet;  // ours
  // For the TCP connection, the association's negotiation and each DIMSE message.
  int timeoutSeconds = 10;
};

// "ORTHANC at 127.0.0.1:4242", for messages.
std::string describe(const PacsPeer& peer);

// InputError naming the field when an AE title is empty, longer than 16 characters or holds a
// backslash or a control character (PS3.5's AE VR), the port is outside 1-65535 or the
// timeout outside 1-3600 s.
void checkPeer(const PacsPeer& peer);

}  // namespace flowlens::pacs
