// flowlens-cli under hostile inputs and locations (issue 9): every case gives its documented exit
// code and a message naming the path or option, and no input file is ever changed or removed.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "TestSupport.h"

using namespace flowlens;
namespace fs = std::filesystem;

namespace {

// Every file below `root` (relative path -> content), links as their target text, so that any
// change, removal or addition shows.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string relative = fs::relative(e.path(), root).string();
    if (e.is_symlink())
      files[relative] = "link:" + fs::read_symlink(e.path()).string();
    else if (e.is_regular_file())
      files[relative] = test::readFile(e.path());
    else
      files[relative] = "dir";
  }
  return files;
}

struct Outcome {
  int code;
  std::string output;
};

Outcome cli(const std::string& arguments) {
  Outcome o;
  o.code = test::runCli(arguments, &o.output);
  return o;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A small study in `dir`/dicom, as a user would have it.
fs::path writeStudy(const test::TempDir& dir) {
  test::SmallStudySpec spec;
  spec.size = {20, 16, 4};
  spec.frames = 2;
  test::writeSmallStudy(spec, dir / "dicom");
  return dir / "dicom";
}

// The argument lists that run `command` from `input` into `out`.
std::string runInto(const std::string& command, const fs::path& input, const fs::path& out) {
  return command + " " + q(input) + " --out " + q(out) + " --quiet" +
         (command == "process" ? " --no-cache" : "");
}

}  // namespace

TEST(Safety, OutputThatOverlapsTheInputIsRefusedAndTheInputStaysIntact) {
  test::TempDir dir("safety-overlap");
  const fs::path input = writeStudy(dir);
  const auto before = snapshot(dir.path());
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path());  // relative spellings, as a user types them
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dicom", "is the same place as the input"},
      {"./dicom/../dicom", "is the same place as the input"},
      {".", "contains the input"},
      {"dicom/results", "lies inside the input"},
  };
  for (const std::string command : {"import", "process"}) {
    for (const auto& [out, reason] : cases) {
      const Outcome o = cli(runInto(command, "dicom", out));
      EXPECT_EQ(o.code, 1) << command << " --out " << out << "\n" << o.output;
      EXPECT_NE(o.output.find("output directory " + out + " " + reason), std::string::npos)
          << o.output;
      EXPECT_EQ(snapshot(dir.path()), before) << command << " --out " << out;
    }
  }
  // A processed study given as both input and output.
  fs::current_path(cwd);
  ASSERT_EQ(cli(runInto("import", input, dir / "imported")).code, 0);
  const auto imported = snapshot(dir / "imported");
  const Outcome o = cli(runInto("process", dir / "imported", dir / "imported"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_EQ(snapshot(dir / "imported"), imported);
}

TEST(Safety, OutputThatIsNotAFlowLensDirectoryIsNeverReplaced) {
  test::TempDir dir("safety-foreign");
  const fs::path input = writeStudy(dir);
  fs::create_directories(dir / "thesis");
  std::ofstream(dir / "thesis" / "chapter1.tex") << "my only copy";
  std::ofstream(dir / "notes.txt") << "a regular file";
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  const auto before = snapshot(dir.path());
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {dir / "thesis", "was not written by FlowLens"},
      {dir / "notes.txt", "exists and is not a directory"},
      {dir / "dangling", "is a symbolic link"},
      {dir / std::string(300, 'x'), "File name too long"},
  };
  for (const std::string command : {"import", "process", "phantom"}) {
    for (const auto& [out, reason] : cases) {
      const std::string args = command == "phantom"
                                   ? "phantom --quiet --size 8x8x2 --frames 2 --out " + q(out)
                                   : runInto(command, input, out);
      const Outcome o = cli(args);
      EXPECT_EQ(o.code, 1) << args << "\n" << o.output;
      EXPECT_NE(o.output.find(reason), std::string::npos) << args << "\n" << o.output;
      EXPECT_NE(o.output.find(out.filename().string().substr(0, 40)), std::string::npos);
      EXPECT_EQ(snapshot(dir.path()), before) << args;
    }
  }
  // render --out must name a file, and replaces only a PNG.
  ASSERT_EQ(cli(runInto("process", input, dir / "case") + " --eddy-order -1 --last-stage "
                                                          "segmentation")
                .code,
            0);
  for (const fs::path& out : {dir / "thesis", dir / "notes.txt", dir / "case/vessel_surface.vtp"}) {
    const auto caseBefore = snapshot(dir.path());
    const Outcome o = cli("render " + q(dir / "case") + " --quiet --out " + q(out));
    EXPECT_EQ(o.code, 1) << out << "\n" << o.output;
    EXPECT_NE(o.output.find("output file " + out.string()), std::string::npos) << o.output;
    EXPECT_EQ(snapshot(dir.path()), caseBefore);
  }
}

TEST(Safety, CacheInsideTheInputOrOutputIsRefused) {
  test::TempDir dir("safety-cache");
  const fs::path input = writeStudy(dir);
  const auto before = snapshot(dir.path());
  for (const fs::path& cache : {input / "cache", input, dir / "out" / "cache"}) {
    const Outcome o =
        cli("process " + q(input) + " --quiet --out " + q(dir / "out") + " --cache " + q(cache));
    EXPECT_EQ(o.code, 1) << cache << "\n" << o.output;
    EXPECT_NE(o.output.find("cache directory"), std::string::npos) << o.output;
    EXPECT_EQ(snapshot(dir.path()), before) << cache;
  }
}

TEST(Safety, StaleStagingOfKilledRunsIsRemovedAndOtherEntriesKept) {
  test::TempDir dir("safety-stale");
  const fs::path input = writeStudy(dir);
  // pid_max is at most 4194304 on Linux: these processes cannot exist.
  for (const char* name : {"out.partial-9999999-0", "out.partial-9999999-3.old"}) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "frame.vti") << "half written";
    std::ofstream(dir / name / ".flowlens-output") << "";
  }
  fs::create_directories(dir / "out.partial-mine");  // not our pattern: a user's
  const std::string live = "out.partial-" + std::to_string(::getppid()) + "-0";  // alive
  fs::create_directories(dir / live);
  ASSERT_EQ(cli(runInto("import", input, dir / "out")).code, 0);
  EXPECT_FALSE(fs::exists(dir / "out.partial-9999999-0"));
  EXPECT_FALSE(fs::exists(dir / "out.partial-9999999-3.old"));
  EXPECT_TRUE(fs::exists(dir / "out.partial-mine"));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / "out" / "study.pvd"));
}

// Runs as an unprivileged user where the tests run as root (CI), since root may write anywhere.
TEST(Safety, UnwritableLocationsFailCleanlyWithTheOldResultIntact) {
  test::TempDir dir("safety-perm");
  const fs::path input = writeStudy(dir);
  std::string asUser;
  const std::string cliPath = FLOWLENS_CLI;
  if (::geteuid() == 0) {
    if (!test::toolAvailable("setpriv")) GTEST_SKIP() << "setpriv missing";
    asUser = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    // A checkout below a private home directory is out of nobody's reach.
    if (test::runCommand(asUser + "test -x " + cliPath) != 0)
      GTEST_SKIP() << "user nobody cannot run " << cliPath << " (a folder above it is private)";
    ::chmod(dir.path().c_str(), 0777);
  }
  auto run = [&](const std::string& args) {
    Outcome o;
    o.code = test::runCommand(asUser + cliPath + " " + args, &o.output);
    return o;
  };
  // An earlier result that holds a directory nobody may empty.
  ASSERT_EQ(run(runInto("import", input, dir / "old")).code, 0);
  fs::create_directories(dir / "old" / "locked");
  std::ofstream(dir / "old" / "locked" / "keep.txt") << "x";
  if (::geteuid() == 0) {
    ASSERT_EQ(test::runCommand("chown -R 65534:65534 " + q(dir / "old")), 0);
  }
  ::chmod((dir / "old" / "locked").c_str(), 0555);
  const auto oldResult = snapshot(dir / "old");
  Outcome o = run(runInto("import", input, dir / "old"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("cannot be replaced"), std::string::npos) << o.output;
  EXPECT_EQ(snapshot(dir / "old"), oldResult);
  // A folder whose parent may not be written.
  fs::create_directories(dir / "readonly");
  ::chmod((dir / "readonly").c_str(), 0555);
  o = run(runInto("import", input, dir / "readonly" / "out"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find((dir / "readonly" / "out").string()), std::string::npos) << o.output;
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
  ::chmod((dir / "old" / "locked").c_str(), 0755);
}

TEST(Safety, CraftedDicomFilesAreSkippedQuicklyWithTheReason) {
  test::TempDir dir("safety-dicom");
  std::string log;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/craft_bad_inputs.py " + q(dir.path()),
                             &log),
            0)
      << log;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"deep_sequences.dcm", "sequences nested more than"},
      {"deep_implicit.dcm", "sequences nested more than"},
      {"sparse_preamble.dcm", "elements"},
      {"huge_pixel_data.dcm", "Pixel Data at byte"},
      {"deep_tree", "levels below the input: not read"},
  };
  const std::string deepBefore = test::readFile(dir / "deep_sequences.dcm");
  const auto sparseTime = fs::last_write_time(dir / "sparse_preamble.dcm");
  for (const auto& [name, reason] : cases) {
    for (const std::string command : {"info", "import", "process"}) {
      const std::string args =
          command == "info" ? "info " + q(dir / name) : runInto(command, dir / name, dir / "out");
      // `timeout` turns a hang into exit 124, and a crash shows as -1 (a signal).
      const int code =
          test::runCommand("timeout 120 " + std::string(FLOWLENS_CLI) + " " + args, &log);
      EXPECT_EQ(code, 1) << args << "\n" << log.substr(0, 2000);
      EXPECT_NE(log.find(reason), std::string::npos) << args << "\n" << log.substr(0, 2000);
      EXPECT_LT(log.size(), 20000u) << "unbounded output for " << args;
    }
  }
  EXPECT_EQ(test::readFile(dir / "deep_sequences.dcm"), deepBefore);
  EXPECT_EQ(fs::last_write_time(dir / "sparse_preamble.dcm"), sparseTime);
  EXPECT_EQ(fs::file_size(dir / "sparse_preamble.dcm"), 8ull << 30);
  EXPECT_FALSE(fs::exists(dir / "out"));
  test::runCommand("rm -rf " + q(dir / "deep_tree"));  // deeper than remove_all can name
}

TEST(Safety, FifosAreSkippedNotRead) {
  test::TempDir dir("safety-fifo");
  const fs::path input = writeStudy(dir);
  ASSERT_EQ(::mkfifo((input / "pipe").c_str(), 0644), 0);
  ASSERT_EQ(::mkfifo((dir / "params.json").c_str(), 0644), 0);
  Outcome o = cli("info " + q(input));
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find((input / "pipe").string() + " is a FIFO: skipped"), std::string::npos)
      << o.output;
  o = cli("process " + q(input) + " --out " + q(dir / "out") + " --params " +
          q(dir / "params.json"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(
      o.output.find("parameter file " + (dir / "params.json").string() + " is not a regular file"),
      std::string::npos)
      << o.output;
  o = cli("info " + q(dir / "params.json"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("is a FIFO"), std::string::npos) << o.output;
}

TEST(Safety, ParameterFilesThatAreNotObjectsAreBadInput) {
  test::TempDir dir("safety-params");
  const fs::path input = writeStudy(dir);
  fs::create_directories(dir / "folder.json");
  for (const std::string text : {"[1, 2]", "\"pod\"", "null", "42", "{\"filter\": [] }"}) {
    std::ofstream(dir / "p.json") << text;
    const Outcome o = cli("process " + q(input) + " --quiet --no-cache --out " + q(dir / "out") +
                          " --params " + q(dir / "p.json"));
    EXPECT_EQ(o.code, 1) << text << "\n" << o.output;
    EXPECT_NE(o.output.find((dir / "p.json").string()), std::string::npos) << o.output;
  }
  Outcome o = cli("process " + q(input) + " --quiet --no-cache --out " + q(dir / "out") +
                  " --params " + q(dir / "folder.json"));
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_NE(o.output.find("folder.json is not a regular file"), std::string::npos) << o.output;
  // nlohmann's parser ends the text at a NUL byte: "{}" and zeros must not read as "{}".
  std::ofstream(dir / "zeros.json") << "{}" << std::string(1000, '\0');
  // An 80 MB sparse file is not a parameter file.
  std::ofstream(dir / "sparse.json") << "{}";
  fs::resize_file(dir / "sparse.json", 80 << 20);
  std::ofstream(dir / "overflow.json") << R"({"segmentation": {"threshold_parameter": 1e400}})";
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {"zeros.json", "is not JSON text: a NUL byte at offset 2"},
           {"sparse.json", "holds 83886080 bytes, more than the 1048576"},
           {"overflow.json",
            "number overflow parsing '1e400' (at or after key "
            "'threshold_parameter')"}}) {
    o = cli("process " + q(input) + " --quiet --no-cache --out " + q(dir / "out") + " --params " +
            q(dir / file));
    EXPECT_EQ(o.code, 1) << file << "\n" << o.output;
    EXPECT_NE(o.output.find("parameter file " + (dir / file).string()), std::string::npos)
        << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << o.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Safety, NumericOptionsRefuseNanInfAndValuesOutOfRange) {
  test::TempDir dir("safety-options");
  std::ofstream(dir / "a.vtp") << "unused: options are checked first";
  const std::vector<std::string> renderCases = {
      "--zoom -1",       "--zoom 0",     "--zoom nan",       "--zoom inf",    "--azimuth nan",
      "--elevation nan", "--opacity 2",  "--opacity -1",     "--opacity nan", "--iterations 1e9",
      "--s 1.5",         "--size 10x10", "--lambda-beta -1", "--p 0",         "--frame -1",
  };
  for (const auto& option : renderCases) {
    const Outcome o =
        cli("render " + q(dir / "a.vtp") + " --out " + q(dir / "x.png") + " " + option);
    EXPECT_EQ(o.code, 2) << option << "\n" << o.output;
    EXPECT_NE(o.output.find(option.substr(0, option.find(' '))), std::string::npos) << o.output;
  }
  const std::vector<std::string> otherCases = {
      "phantom --out " + q(dir / "p") + " --venc nan",
      "phantom --out " + q(dir / "p") + " --snr -1",
      "phantom --out " + q(dir / "p") + " --spacing 0x1x1",
      "phantom --out " + q(dir / "p") + " --frames 0",
      "info " + q(dir.path()) + " --venc inf",
      "process " + q(dir.path()) + " --out " + q(dir / "o") + " --false-alarm-rate nan",
      "process " + q(dir.path()) + " --out " + q(dir / "o") + " --cache-max-gb -1",
      "process " + q(dir.path()) + " --out " + q(dir / "o") + " --plane 0,0,0,0,0,1,inf",
  };
  for (const auto& args : otherCases) {
    const Outcome o = cli(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
  }
  EXPECT_FALSE(fs::exists(dir / "p"));
}

TEST(Safety, DamagedSurfaceFilesAreBadInput) {
  test::TempDir dir("safety-vtp");
  const std::string header =
      R"(<?xml version="1.0"?><VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">)"
      R"(<PolyData><Piece NumberOfPoints="POINTS" NumberOfVerts="0" NumberOfLines="0" )"
      R"(NumberOfStrips="0" NumberOfPolys="1"><PointData Normals="Normals">)"
      R"(<DataArray type="Float32" Name="Normals" NumberOfComponents="3" format="ascii">)"
      R"(0 0 1 0 0 1 0 0 1</DataArray></PointData><Points><DataArray type="Float32" )"
      R"(NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys>)"
      R"(<DataArray type="Int64" Name="connectivity" format="ascii">IDS</DataArray>)"
      R"(<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray></Polys>)"
      R"(</Piece></PolyData></VTKFile>)";
  auto write = [&](const std::string& name, std::string points, std::string ids) {
    std::string text = header;
    text.replace(text.find("POINTS"), 6, points);
    text.replace(text.find("IDS"), 3, ids);
    std::ofstream(dir / name) << text;
  };
  write("good.vtp", "3", "0 1 2");
  write("index.vtp", "3", "0 1 7");
  write("lies.vtp", "300000000000", "0 1 2");
  write("lies_a_little.vtp", "5000000", "0 1 2");
  std::ofstream(dir / "empty.vtp");
  const std::string good = test::readFile(dir / "good.vtp");
  std::ofstream(dir / "truncated.vtp") << good.substr(0, good.size() / 2);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"index.vtp", "refers to point 7 of 3"},
      {"lies.vtp", "declares NumberOfPoints"},
      {"lies_a_little.vtp", "declares NumberOfPoints"},
      {"empty.vtp", "is not a VTK XML poly data file"},
      {"truncated.vtp", "truncated.vtp"},
  };
  for (const auto& [name, reason] : cases) {
    const Outcome o = cli("render " + q(dir / name) + " --quiet --out " + q(dir / "x.png"));
    EXPECT_EQ(o.code, 1) << name << "\n" << o.output;
    EXPECT_NE(o.output.find(reason), std::string::npos) << name << "\n" << o.output;
  }
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Safety, ImplausibleGeometryIsRefusedOrNoted) {
  if (!test::toolAvailable("dcmodify")) GTEST_SKIP() << "dcmodify (dcmtk) missing";
  test::TempDir dir("safety-geometry");
  const fs::path input = writeStudy(dir);
  // dcmodify (DCMTK's tool, not our writer) edits copies of the study.
  const std::vector<std::tuple<std::string, std::string, int, std::string>> cases = {
      {"zero", "(0028,0030)=0\\0", 1,
       "PixelSpacing (0028,0030) 0.00\\0.00 mm is not a plausible spacing"},
      {"nan", "(0028,0030)=NaN\\NaN", 1, "PixelSpacing"},
      {"negative", "(0018,0088)=-3", 0, "SpacingBetweenSlices -3.00 mm in"},
  };
  for (const auto& [name, assignment, code, message] : cases) {
    const fs::path copy = dir / name;
    fs::copy(input, copy);
    std::string log;
    ASSERT_EQ(test::runCommand("dcmodify -nb -m '" + assignment + "' " + q(copy) + "/*.dcm", &log),
              0)
        << log;
    const Outcome o = cli(runInto("import", copy, dir / (name + "-out")));
    EXPECT_EQ(o.code, code) << name << "\n" << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << name << "\n" << o.output;
  }
}

TEST(Safety, DamagedCacheEntriesAreDiscardedAndRecomputed) {
  test::TempDir dir("safety-cachehash");
  test::SmallStudySpec spec;
  spec.size = {36, 30, 8};
  spec.frames = 3;
  spec.eddyOrder = 1;
  test::writeSmallStudy(spec, dir / "dicom");
  const std::string base = "process " + q(dir / "dicom") + " --quiet --eddy-order 1 --cache " +
                           q(dir / "cache") + " --last-stage segmentation --out ";
  ASSERT_EQ(cli(base + q(dir / "first")).code, 0);
  const std::string reference = test::readFile(dir / "first" / "segmentation.json");
  fs::path frame;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache"))
    if (e.path().extension() == ".vti" &&
        e.path().string().find("correction-") != std::string::npos)
      frame = e.path();
  ASSERT_FALSE(frame.empty());
  // Flip bytes in the middle of the data (the file is a hard link of first/: copy it first).
  std::string bytes = test::readFile(frame);
  fs::remove(frame);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  std::ofstream(frame, std::ios::binary) << bytes;
  Outcome o = cli(base + q(dir / "second"));
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("was damaged (" + frame.string() + " changed content)"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("correction: computed"), std::string::npos) << o.output;
  EXPECT_EQ(test::readFile(dir / "second" / "segmentation.json"), reference);
  // A file removed from the entry.
  fs::path removed;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache"))
    if (e.path().filename() == "segmentation.vti") removed = e.path();
  ASSERT_FALSE(removed.empty());
  fs::remove(removed);
  o = cli(base + q(dir / "third"));
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find(removed.string() + " is missing"), std::string::npos) << o.output;
  EXPECT_EQ(test::readFile(dir / "third" / "segmentation.json"), reference);
  // Eviction removes only cache entries, never what else is in the directory.
  fs::create_directories(dir / "cache" / "my-notes");
  std::ofstream(dir / "cache" / "my-notes" / "a.txt") << "mine";
  ASSERT_EQ(cli(base + q(dir / "fourth") + " --cache-max-gb 0").code, 0);
  EXPECT_TRUE(fs::exists(dir / "cache" / "my-notes" / "a.txt"));
}

// Inputs the fuzz targets found (fuzz/regressions/): each is refused, quickly, with its name.
TEST(Safety, InputsFoundByFuzzingAreRefused) {
  const fs::path regressions = fs::path(FLOWLENS_SOURCE_DIR) / "fuzz" / "regressions";
  test::TempDir dir("safety-fuzz");
  int checked = 0;
  for (const auto& e : fs::directory_iterator(regressions)) {
    const std::string ext = e.path().extension().string();
    std::string command;
    if (ext == ".dcm") command = "info " + q(e.path());
    if (ext == ".vtp") command = "render " + q(e.path()) + " --quiet --out " + q(dir / "x.png");
    if (ext == ".json")
      command = "process " + q(dir.path()) + " --quiet --no-cache --params " + q(e.path()) +
                " --out " + q(dir / "out");
    ASSERT_FALSE(command.empty()) << "no replay for " << e.path();
    std::string log;
    const int code =
        test::runCommand("timeout 60 " + std::string(FLOWLENS_CLI) + " " + command, &log);
    // The parameters file is valid (its finding was a round trip): the run fails on the input.
    EXPECT_EQ(code, 1) << command << "\n" << log;
    if (ext != ".json") {
      EXPECT_NE(log.find(e.path().filename().string()), std::string::npos) << log;
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);
}
