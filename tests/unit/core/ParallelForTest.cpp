#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/core/Progress.h"

TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
  std::vector<std::atomic<int>> visits(1003);
  flowlens::parallelFor(
      0, visits.size(), [&](std::size_t i) { ++visits[i]; }, 4);
  for (const auto& v : visits) EXPECT_EQ(v.load(), 1);
}

TEST(ParallelFor, RethrowsAWorkerException) {
  EXPECT_THROW(flowlens::parallelFor(
                   0, 100,
                   [](std::size_t i) {
                     if (i == 57) throw std::runtime_error("bad voxel");
                   },
                   3),
               std::runtime_error);
}

TEST(Progress, CancellationIsSharedBetweenCopies) {
  double last = -1.0;
  flowlens::Progress p([&](std::string_view, double f) { last = f; });
  const flowlens::Progress copy = p;
  copy.report("stage", 1.7);
  EXPECT_EQ(last, 1.0);  // clamped
  EXPECT_NO_THROW(p.throwIfCancelled());
  copy.requestCancel();
  EXPECT_THROW(p.throwIfCancelled(), flowlens::CancelledError);
}

TEST(Progress, APartMapsOntoItsShareOfTheWholeAndSharesTheCancel) {
  double last = -1.0;
  flowlens::Progress whole([&](std::string_view, double f) { last = f; });
  const flowlens::Progress third = whole.part(0.5, 0.75);
  third.report("stage", 0.0);
  EXPECT_DOUBLE_EQ(last, 0.5);
  third.report("stage", 0.5);
  EXPECT_DOUBLE_EQ(last, 0.625);
  third.report("stage", 2.0);  // clamped before it is mapped
  EXPECT_DOUBLE_EQ(last, 0.75);
  whole.requestCancel();
  EXPECT_THROW(third.throwIfCancelled(), flowlens::CancelledError);
  EXPECT_NO_THROW(flowlens::Progress().part(0.0, 1.0).report("no callback", 0.5));
}
