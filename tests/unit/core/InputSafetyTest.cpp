// The input walk (limits, what it skips) and the content hash that guards cache entries.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <random>

#include "TestSupport.h"
#include "flowlens/core/ContentHash.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/InputFiles.h"

namespace fs = std::filesystem;
using flowlens::ContentHash;

TEST(ContentHash, AnyChangedWordChangesTheHashAndChunkingDoesNot) {
  std::mt19937_64 random(3);
  std::vector<unsigned char> data(10007);
  for (auto& b : data) b = static_cast<unsigned char>(random());
  ContentHash whole;
  whole.add(data.data(), data.size());
  // The same bytes in uneven pieces.
  ContentHash pieces;
  for (std::size_t at = 0, step = 1; at < data.size(); at += step, step = step % 13 + 1)
    pieces.add(data.data() + at, std::min(step, data.size() - at));
  EXPECT_EQ(whole.value(), pieces.value());
  for (int trial = 0; trial < 2000; ++trial) {
    auto changed = data;
    const std::size_t at = random() % data.size();
    changed[at] = static_cast<unsigned char>(changed[at] ^ (1u << (random() % 8)));
    ContentHash h;
    h.add(changed.data(), changed.size());
    ASSERT_NE(h.value(), whole.value()) << "flip at byte " << at;
  }
  ContentHash shorter;
  shorter.add(data.data(), data.size() - 1);
  EXPECT_NE(shorter.value(), whole.value());
  ContentHash a, b;
  a.addField("ab");
  a.addField("c");
  b.addField("a");
  b.addField("bc");
  EXPECT_NE(a.value(), b.value());
}

TEST(InputFiles, SkipsFifosAndTooDeepDirectoriesWithAWarning) {
  flowlens::test::TempDir dir("inputfiles");
  fs::create_directories(dir / "a" / "b");
  std::ofstream(dir / "a" / "b" / "image.dcm") << "x";
  std::ofstream(dir / "top.dcm") << "y";
  ASSERT_EQ(::mkfifo((dir / "a" / "pipe").c_str(), 0644), 0);
  fs::create_directory_symlink(dir.path(), dir / "a" / "loop");  // a cycle, not followed
  fs::path deep = dir / "deep";
  for (int level = 0; level < flowlens::kMaxInputDirectoryDepth + 3; ++level) deep /= "d";
  fs::create_directories(deep);
  std::ofstream(deep / "unreached.dcm") << "z";

  const auto list = flowlens::listInputFiles(dir.path());
  ASSERT_EQ(list.files.size(), 2u);
  EXPECT_EQ(list.files[0], dir / "a" / "b" / "image.dcm");
  EXPECT_EQ(list.files[1], dir / "top.dcm");
  std::string warnings;
  for (const auto& w : list.warnings) warnings += w + "\n";
  EXPECT_NE(warnings.find((dir / "a" / "pipe").string() + " is a FIFO: skipped"), std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find("levels below the input: not read"), std::string::npos) << warnings;
  EXPECT_EQ(list.warnings.size(), 2u) << warnings;

  EXPECT_THROW(flowlens::listInputFiles(dir / "a" / "pipe"), flowlens::InputError);
  EXPECT_THROW(flowlens::listInputFiles(dir / "missing"), flowlens::InputError);
  EXPECT_EQ(flowlens::listInputFiles(dir / "top.dcm").files.size(), 1u);
}
