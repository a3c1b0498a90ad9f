#pragma once
// Background work (a case's run behind the workstation) at a lower CPU priority than the
// interactive thread: on a 2-core machine the run's threads compete with the GUI thread and the
// software rasteriser's threads it waits for (llvmpipe composes the whole window on the CPU).

namespace flowlens {

// The nice value background work runs at (Linux: 0 is normal, 19 the lowest priority).
inline constexpr int kBackgroundNice = 10;

// Lowers the calling thread's priority to kBackgroundNice; the threads it starts afterwards
// (parallelFor's, ITK's pool when first used there) inherit it. An unprivileged process cannot
// raise it again, so call it on threads that only do background work. No-op where threads have
// no nice value of their own.
void lowerThisThreadsPriority();

// The calling thread's nice value (0 where there is none).
int thisThreadsNice();

}  // namespace flowlens
