#include "flowlens/core/Progress.h"

#include "flowlens/core/Error.h"

namespace flowlens {

void Progress::report(std::string_view stage, double fraction) const {
  if (callback_) {
    callback_(stage, fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction));
  }
}

void Progress::throwIfCancelled() const {
  if (cancelRequested()) {
    throw CancelledError();
  }
}

}  // namespace flowlens
