#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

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

  {
    flowlens::StagedDirectory staged(target);
    std::ofstream(staged.path() / "old.txt") << "x";
    staged.commit();
  }
  {  // an earlier result (it carries the marker) is replaced as a whole
    flowlens::StagedDirectory staged(target);
    std::ofstream(staged.path() / "new.txt") << "y";
    staged.commit();
  }
  EXPECT_TRUE(fs::exists(target / "new.txt"));
  EXPECT_TRUE(fs::exists(target / flowlens::kResultMarkerFile));
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, DirectoriesFlowLensDidNotWriteAreNeverReplaced) {
  flowlens::test::TempDir dir("staged-foreign");
  const fs::path target = dir / "out";
  fs::create_directories(target);
  std::ofstream(target / "thesis.tex") << "mine";
  EXPECT_THROW(flowlens::StagedDirectory{target}, flowlens::InputError);
  EXPECT_TRUE(fs::exists(target / "thesis.tex"));
  // Nor one that the run's own input lies in.
  fs::create_directories(dir / "empty");
  EXPECT_THROW(flowlens::StagedDirectory(dir / "empty", {{dir / "empty" / "dicom", "input"}}),
               flowlens::InputError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(AtomicOutput, ResultMovedAsideByAKilledCommitIsRestored) {
  flowlens::test::TempDir dir("staged-restore");
  const fs::path target = dir / "out";
  // A run (pid 9999999 cannot exist) was killed between moving the old result aside and renaming
  // the new one in: the target is missing and only the ".old" copy holds the result.
  const fs::path aside = dir / "out.partial-9999999-4.old";
  fs::create_directories(aside);
  std::ofstream(aside / "result.txt") << "previous";
  std::ofstream(aside / flowlens::kResultMarkerFile) << "";
  { flowlens::StagedDirectory staged(target); }  // this run fails too
  EXPECT_EQ(flowlens::test::readFile(target / "result.txt"), "previous");
  EXPECT_FALSE(fs::exists(aside));
}
