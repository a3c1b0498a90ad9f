#include "flowlens/core/Progress.h"

#include "flowlens/core/Error.h"

namespace flowlens {

void Progress::report(std::string_view stage, double fraction) const {
  if (callback_) {
    callback_(stage, fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction));
  }
}

Progress Progress::part(double from, double to) const {
  Progress out;
  out.cancelled_ = cancelled_;
  if (callback_)
    out.callback_ = [callback = callback_, from, to](std::string_view stage, double fraction) {
      callback(stage, from + (to - from) * fraction);
    };
  return out;
}

void Progress::throwIfCancelled() const {
  if (cancelRequested()) {
    throw CancelledError();
  }
}

}  // namespace flowlens
