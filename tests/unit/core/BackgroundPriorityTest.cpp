// Background work's priority: lowered on its own thread only, and inherited by the threads it
// starts (parallelFor's), which is what keeps a whole stage behind the interactive thread.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "flowlens/core/BackgroundPriority.h"
#include "flowlens/core/ParallelFor.h"

using namespace flowlens;

#ifdef __linux__
TEST(BackgroundPriority, LowersItsThreadAndTheThreadsItStartsButNoOther) {
  const int before = thisThreadsNice();
  int inWorker = -1;
  std::atomic<int> lowestInLoop{100}, highestInLoop{-100};
  std::thread worker([&] {
    lowerThisThreadsPriority();
    inWorker = thisThreadsNice();
    parallelFor(
        0, 64,
        [&](std::size_t) {
          const int n = thisThreadsNice();
          lowestInLoop = std::min(lowestInLoop.load(), n);
          highestInLoop = std::max(highestInLoop.load(), n);
        },
        4);
  });
  worker.join();
  EXPECT_EQ(inWorker, std::max(before, kBackgroundNice));
  EXPECT_EQ(lowestInLoop.load(), inWorker);
  EXPECT_EQ(highestInLoop.load(), inWorker);
  EXPECT_EQ(thisThreadsNice(), before);  // the calling (interactive) thread keeps its own
}
#endif
