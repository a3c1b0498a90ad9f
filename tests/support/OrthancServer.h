#pragma once
// A real PACS for tests: Debian's Orthanc (/usr/sbin/Orthanc) on 127.0.0.1 with a temporary
// configuration, storage and free ports of its own, started by the constructor (which waits
// until it answers) and stopped by the destructor.

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace flowlens::test {

// A DICOM peer the Orthanc knows (DicomModalities), allowed every service.
struct KnownModality {
  std::string name, aet;
  int port = 104;  // where Orthanc reaches it for C-MOVE
};

class OrthancServer {
 public:
  OrthancServer(const std::filesystem::path& dir, std::string aet,
                const std::vector<KnownModality>& modalities);
  ~OrthancServer();
  OrthancServer(const OrthancServer&) = delete;
  OrthancServer& operator=(const OrthancServer&) = delete;

  const std::string& aet() const { return aet_; }
  int dicomPort() const { return dicomPort_; }
  int httpPort() const { return httpPort_; }
  // The body of GET http://127.0.0.1:httpPort/PATH (curl); empty when it fails.
  std::string rest(const std::string& path) const;
  // Kills it at once (SIGKILL), as a crash or a pulled cable would end its associations.
  void killNow();

 private:
  std::filesystem::path dir_;
  std::string aet_;
  int dicomPort_ = 0, httpPort_ = 0;
  pid_t pid_ = -1;
};

// A TCP port on 127.0.0.1 that nothing listens on now (bound and released).
int freeLoopbackPort();

// A peer that takes TCP connections on 127.0.0.1 (the kernel completes them) and never says a
// word: a PACS that hangs.
class SilentPeer {
 public:
  SilentPeer();
  ~SilentPeer();
  SilentPeer(const SilentPeer&) = delete;
  SilentPeer& operator=(const SilentPeer&) = delete;
  int port() const { return port_; }

 private:
  int socket_ = -1, port_ = 0;
};

}  // namespace flowlens::test
