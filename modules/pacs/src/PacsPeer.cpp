#include "flowlens/pacs/PacsPeer.h"

#include "flowlens/core/Error.h"

namespace flowlens::pacs {
namespace {

void checkAeTitle(const std::string& title, const char* what) {
  if (title.empty()) throw InputError(std::string(what) + " is empty");
  if (title.size() > 16)
    throw InputError(std::string(what) + " '" + title + "' is longer than 16 characters");
  for (const unsigned char c : title)
    if (c < 0x20 || c == '\\' || c >= 0x7f)
      throw InputError(std::string(what) + " '" + title +
                       "' holds a character an AE title cannot (a backslash, a control or a "
                       "non-ASCII character)");
}

}  // namespace

std::string describe(const PacsPeer& peer) {
  return peer.calledAet + " at " + peer.host + ":" + std::to_string(peer.port);
}

void checkPeer(const PacsPeer& peer) {
  checkAeTitle(peer.calledAet, "the called AE title (the PACS')");
  checkAeTitle(peer.callingAet, "the calling AE title (ours)");
  if (peer.host.empty()) throw InputError("the PACS' host is empty");
  if (peer.port < 1 || peer.port > 65535)
    throw InputError("the PACS' port " + std::to_string(peer.port) + " is not in 1-65535");
  if (peer.timeoutSeconds < 1 || peer.timeoutSeconds > 3600)
    throw InputError("the timeout " + std::to_string(peer.timeoutSeconds) + " s is not in 1-3600");
}

}  // namespace flowlens::pacs
