#include "flowlens/core/BackgroundPriority.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace flowlens {

#ifdef __linux__
namespace {

// On Linux the nice value belongs to the thread: PRIO_PROCESS with a thread id sets only it.
id_t thisThreadId() { return static_cast<id_t>(syscall(SYS_gettid)); }

}  // namespace

void lowerThisThreadsPriority() {
  if (thisThreadsNice() < kBackgroundNice)
    setpriority(PRIO_PROCESS, thisThreadId(), kBackgroundNice);
}

int thisThreadsNice() {
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, thisThreadId());
  return errno == 0 ? nice : 0;
}
#else
void lowerThisThreadsPriority() {}
int thisThreadsNice() { return 0; }
#endif

}  // namespace flowlens
