#pragma once
// Progress reporting and cooperative cancellation for long operations.

#include <atomic>
#include <functional>
#include <memory>
#include <string_view>

namespace flowlens {

// Handed to long operations. `report` forwards (stage, fraction in [0,1]) to the callback, if any;
// `throwIfCancelled` throws CancelledError once `requestCancel` was called (from any thread).
// Copies share the cancellation flag. Call report() from the thread that runs the operation.
class Progress {
 public:
  using Callback = std::function<void(std::string_view stage, double fraction)>;

  Progress() = default;
  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  void report(std::string_view stage, double fraction) const;
  // The same flag, with this operation's [0,1] mapped onto [from, to] of this one: a part of a
  // longer operation.
  Progress part(double from, double to) const;
  void requestCancel() const { cancelled_->store(true); }
  bool cancelRequested() const { return cancelled_->load(); }
  void throwIfCancelled() const;
  // The shared flag itself, for a signal handler (a lock-free atomic store is signal-safe).
  const std::shared_ptr<std::atomic<bool>>& cancelFlag() const { return cancelled_; }

 private:
  Callback callback_;
  std::shared_ptr<std::atomic<bool>> cancelled_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace flowlens
