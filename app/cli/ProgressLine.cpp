#include "ProgressLine.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

namespace flowlens::cli {

namespace {

// The flag of the Progress the signal handler cancels; set once, before the handler is installed.
std::atomic<bool>* gCancelFlag = nullptr;

extern "C" void requestCancelFromSignal(int) {
  if (gCancelFlag) gCancelFlag->store(true);  // lock-free atomic store: async-signal-safe
}

Progress withCancelOnSignal(Progress progress) {
  static std::shared_ptr<std::atomic<bool>> flag;
  flag = progress.cancelFlag();
  gCancelFlag = flag.get();
  std::signal(SIGINT, requestCancelFromSignal);
  std::signal(SIGTERM, requestCancelFromSignal);
  return progress;
}

}  // namespace

Progress makeProgressLine(bool quiet) {
  if (quiet) return withCancelOnSignal(Progress());
  struct State {
    std::string stage;
    int lastDecile = -1;
  };
  auto state = std::make_shared<State>();
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  return withCancelOnSignal(Progress([state, tty](std::string_view stage, double fraction) {
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (tty) {
      std::fprintf(stderr, "\r%-32.*s %3d%%%s", static_cast<int>(stage.size()), stage.data(),
                   percent, percent >= 100 ? "\n" : "");
      return;
    }
    if (stage != state->stage) {
      state->stage = std::string(stage);
      state->lastDecile = -1;
    }
    const int decile = percent / 10;
    if (decile > state->lastDecile) {
      state->lastDecile = decile;
      std::fprintf(stderr, "%s: %d%%\n", state->stage.c_str(), percent);
    }
  }));
}

}  // namespace flowlens::cli
