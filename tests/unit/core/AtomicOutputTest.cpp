#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/core/AtomicOutput.h"

namespace fs = std::filesystem;

TEST(AtomicOutput, FailedWriteLeavesTargetUntouchedAndNoTemporary) {
  flowlens::test::TempDir dir("atomic");
  const fs::path target = dir / "result.txt";
  flowlens::writeTextFileAtomically(target, "old");
  EXPECT_THROW(flowlens::writeFileAtomically(target,
                                             [](const fs::path& temp) {
                                               std::ofstream(temp) << "half written";
                                               throw std::runtime_error("disk full");
                                             }),
               std::runtime_error);
  std::ifstream in(target);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, StagedDirectoryAppearsOnlyOnCommit) {
  flowlens::test::TempDir dir("staged");
  const fs::path target = dir / "out";
  {
    flowlens::StagedDirectory staged(target);
    std::ofstream(staged.path() / "a.txt") << "x";
    EXPECT_FALSE(fs::exists(target));
  }  // destroyed without commit: a failed run
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0);

  fs::create_directories(target);
  std::ofstream(target / "stale.txt") << "old";
  {
    flowlens::StagedDirectory staged(target);
    std::ofstream(staged.path() / "new.txt") << "y";
    staged.commit();
  }
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_FALSE(fs::exists(target / "stale.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}
