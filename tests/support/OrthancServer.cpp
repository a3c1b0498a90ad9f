#include "OrthancServer.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "TestSupport.h"

namespace fs = std::filesystem;

namespace flowlens::test {
namespace {

constexpr const char* kOrthanc = "/usr/sbin/Orthanc";

bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(s);
  return ok;
}

}  // namespace

int freeLoopbackPort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(s);
    throw std::runtime_error("no free loopback port");
  }
  socklen_t length = sizeof address;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(s);
  return ntohs(address.sin_port);
}

SilentPeer::SilentPeer() : socket_(::socket(AF_INET, SOCK_STREAM, 0)) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(socket_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(socket_, 8) != 0)
    throw std::runtime_error("cannot listen on loopback");
  socklen_t length = sizeof address;
  ::getsockname(socket_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

SilentPeer::~SilentPeer() { ::close(socket_); }

OrthancServer::OrthancServer(const fs::path& dir, std::string aet,
                             const std::vector<KnownModality>& modalities)
    : dir_(dir), aet_(std::move(aet)) {
  if (!fs::exists(kOrthanc))
    throw std::runtime_error(std::string(kOrthanc) +
                             " is missing: .ci/install-deps.sh installs Debian's orthanc");
  fs::create_directories(dir_ / "storage");
  dicomPort_ = freeLoopbackPort();
  httpPort_ = freeLoopbackPort();
  nlohmann::json known = nlohmann::json::object();
  for (const auto& m : modalities)
    known[m.name] = {{"AET", m.aet},      {"Host", "127.0.0.1"}, {"Port", m.port},
                     {"AllowEcho", true}, {"AllowFind", true},   {"AllowGet", true},
                     {"AllowMove", true}, {"AllowStore", true}};
  const nlohmann::json configuration = {
      {"Name", "FlowLens test PACS"},
      {"StorageDirectory", (dir_ / "storage").string()},
      {"IndexDirectory", (dir_ / "storage").string()},
      {"DicomAet", aet_},
      {"DicomPort", dicomPort_},
      {"HttpPort", httpPort_},
      {"RemoteAccessAllowed", false},
      {"AuthenticationEnabled", false},
      {"DicomCheckCalledAet", true},
      {"DicomCheckModalityHost", false},
      {"DicomAlwaysAllowEcho", true},
      {"DicomAlwaysAllowStore", true},
      {"DicomModalities", known},
      {"StorageCompression", false},
      {"Plugins", nlohmann::json::array()},
  };
  std::ofstream(dir_ / "orthanc.json") << configuration.dump(2);
  pid_ = ::fork();
  if (pid_ == 0) {
    // Nagle's algorithm off, as a PACS should run (docs/pacs.md): Debian's DCMTK, which Orthanc
    // links, leaves it on otherwise and every image then waits for a delayed ACK.
    ::setenv("TCP_NODELAY", "1", 1);
    const std::string logFile = "--logfile=" + (dir_ / "orthanc.log").string();
    const std::string config = (dir_ / "orthanc.json").string();
    ::execl(kOrthanc, kOrthanc, logFile.c_str(), config.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!accepts(dicomPort_) || !accepts(httpPort_)) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw std::runtime_error("Orthanc stopped at start: " + readFile(dir_ / "orthanc.log"));
    }
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("Orthanc did not listen within 30 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

OrthancServer::~OrthancServer() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  for (int i = 0; i < 100 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (::waitpid(pid_, &status, WNOHANG) == 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
  }
}

void OrthancServer::killNow() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

std::string OrthancServer::rest(const std::string& path) const {
  std::string body;
  if (runCommand("curl -sf http://127.0.0.1:" + std::to_string(httpPort_) + "/" + path, &body) != 0)
    return "";
  return body;
}

}  // namespace flowlens::test
