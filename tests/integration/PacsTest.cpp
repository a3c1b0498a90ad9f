// The PACS client against a real PACS: Debian's Orthanc on 127.0.0.1 (tests/support/
// OrthancServer), a phantom study sent into it by DCMTK's storescu, then found, echoed and
// retrieved by `flowlens-cli pacs`; the retrieved files compared with the sent ones by pydicom.
// Faults: a wrong called AE title, a closed port, a PACS that never answers, an AE title the
// PACS does not know, a folder that is not ours.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "OrthancServer.h"
#include "TestSupport.h"

namespace fs = std::filesystem;
using namespace flowlens;

namespace {

// The files of a folder, the result marker left out.
std::vector<std::string> fileNames(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".flowlens-output") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(Pacs, EchoFindAndGetAStudyFromOrthancWithIdenticalPixelData) {
  test::TempDir dir("pacs");
  std::string log;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                             " --size 24x20x6 --spacing 3x3x4 --frames 3 --quiet",
                         &log),
            0)
      << log;
  std::size_t sent = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "case" / "dicom"))
    sent += e.is_regular_file();
  ASSERT_GT(sent, 20u);
  // The patient's name in Latin-1 (ISO_IR 100), as a German hospital's export has it, set by
  // pydicom: the PACS answers in its own character set, and we print UTF-8.
  ASSERT_EQ(test::runCommand("/usr/bin/python3 -c \"import pydicom, pathlib, sys\n"
                             "for f in pathlib.Path(sys.argv[1]).rglob('*'):\n"
                             "  if f.is_file():\n"
                             "    d = pydicom.dcmread(f); d.SpecificCharacterSet = 'ISO_IR 100'\n"
                             "    d.PatientName = 'M\u00fcller^J\u00fcrgen'; d.save_as(f)\" " +
                                 (dir / "case" / "dicom").string(),
                             &log),
            0)
      << log;
  const int receiverPort = test::freeLoopbackPort();  // our storage SCP for C-MOVE
  const test::OrthancServer orthanc(dir / "orthanc", "ORTHANC",
                                    {{"flowlens", "FLOWLENS", receiverPort}});
  const std::string port = std::to_string(orthanc.dicomPort());
  ASSERT_EQ(test::runCommand("storescu -aec ORTHANC -aet STORESCU +sd +r 127.0.0.1 " + port + " " +
                                 (dir / "case" / "dicom").string(),
                             &log),
            0)
      << log;
  const std::string pacs = "pacs --port " + port + " --called-aet ORTHANC ";

  ASSERT_EQ(test::runCli(pacs + "echo", &log), 0) << log;
  EXPECT_NE(log.find("ORTHANC at 127.0.0.1:" + port + " answered"), std::string::npos) << log;

  // The PACS from a profile of a settings file; an option given overrides the profile's value.
  std::ofstream(dir / "pacs.json") << nlohmann::json{
      {"profiles",
       {{"test", {{"port", orthanc.dicomPort()}, {"called_aet", "ORTHANC"}, {"timeout_s", 5}}},
        {"other",
         {{"host", "pacs.example"}}}}}}.dump();
  const std::string profile = " --pacs-settings " + (dir / "pacs.json").string() + " --profile ";
  ASSERT_EQ(test::runCli("pacs echo" + profile + "test", &log), 0) << log;
  EXPECT_EQ(test::runCli("pacs echo" + profile + "test --called-aet WRONG", &log), 4);
  EXPECT_EQ(test::runCli("pacs echo" + profile + "nope", &log), 1);
  EXPECT_NE(log.find("has no profile 'nope' (it has: other, test)"), std::string::npos) << log;
  EXPECT_EQ(test::runCli("pacs echo" + profile + "other", &log), 2);  // no called AE title
  EXPECT_NE(log.find("--called-aet"), std::string::npos) << log;

  // One study, as Orthanc's REST API lists it, with every image.
  ASSERT_EQ(test::runCli(pacs + "find --json --quiet", &log), 0) << log;
  const auto studies = nlohmann::json::parse(log);
  ASSERT_EQ(studies.size(), 1u) << log;
  const std::string uid = studies[0]["study_instance_uid"];
  const auto orthancStudies = nlohmann::json::parse(orthanc.rest("studies?expand"));
  ASSERT_EQ(orthancStudies.size(), 1u);
  EXPECT_EQ(orthancStudies[0]["MainDicomTags"]["StudyInstanceUID"], uid);
  EXPECT_EQ(studies[0]["instances"], sent);
  EXPECT_EQ(studies[0]["modalities"], "MR");
  EXPECT_EQ(studies[0]["patient_name"], "M\u00fcller^J\u00fcrgen");
  // Query keys narrow it: a patient ID that is not there finds nothing, a date range around the
  // study's date finds it.
  ASSERT_EQ(test::runCli(pacs + "find --json --patient-id NOBODY", &log), 0) << log;
  EXPECT_TRUE(nlohmann::json::parse(log).empty()) << log;
  const std::string date = studies[0]["study_date"];
  ASSERT_EQ(test::runCli(pacs + "find --json --study-date " + date + "-", &log), 0) << log;
  EXPECT_EQ(nlohmann::json::parse(log).size(), 1u) << log;
  EXPECT_EQ(test::runCli(pacs + "find --study-date 2026-12-25", &log), 2);
  EXPECT_NE(log.find("study date"), std::string::npos) << log;
  // Its series, each with its images.
  ASSERT_EQ(test::runCli(pacs + "find --json --level series --study " + uid, &log), 0) << log;
  const auto series = nlohmann::json::parse(log);
  std::size_t inSeries = 0;
  for (const auto& s : series) inSeries += s["instances"].get<std::size_t>();
  EXPECT_GE(series.size(), 2u);
  EXPECT_EQ(inSeries, sent);

  // C-GET: every file, under names of our own, pixel data identical to what was sent (pydicom).
  ASSERT_EQ(
      test::runCli(pacs + "get --quiet --study " + uid + " --out " + (dir / "got").string(), &log),
      0)
      << log;
  const auto names = fileNames(dir / "got");
  ASSERT_EQ(names.size(), sent);
  EXPECT_EQ(names.front(), "image_00001.dcm");
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/compare_pixel_data.py " + (dir / "case" / "dicom").string() +
                                 " " + (dir / "got").string(),
                             &log),
            0)
      << log;
  // And the retrieved study imports.
  EXPECT_EQ(test::runCli("info " + (dir / "got").string() + " --quiet", &log), 0) << log;
  // C-MOVE to our own storage SCP: the same files.
  const std::string move = pacs + "move --quiet --study " + uid + " --move-port " +
                           std::to_string(receiverPort) + " --out ";
  ASSERT_EQ(test::runCli(move + (dir / "moved").string(), &log), 0) << log;
  EXPECT_EQ(fileNames(dir / "moved").size(), sent);
  ASSERT_EQ(test::runCommand("/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS) +
                                 "/compare_pixel_data.py " + (dir / "case" / "dicom").string() +
                                 " " + (dir / "moved").string(),
                             &log),
            0)
      << log;
  // A peer not allowed cannot store into our SCP: with only another AE title allowed, Orthanc's
  // sub-operations are refused, the move is partial and nothing is written.
  EXPECT_EQ(test::runCli(move + (dir / "refused").string() + " --allow-aet SOMEONE", &log), 4);
  EXPECT_NE(log.find("refused 1 association(s)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "refused"));
  // Nor from an address not allowed (Orthanc connects from 127.0.0.1).
  EXPECT_EQ(test::runCli(move + (dir / "refused").string() + " --allow-host 10.0.0.7", &log), 4);
  EXPECT_FALSE(fs::exists(dir / "refused"));
  // A port for our SCP that is taken: said before anything is asked of the PACS.
  {
    const test::SilentPeer taken;
    EXPECT_EQ(
        test::runCli(pacs + "move --quiet --study " + uid + " --move-port " +
                         std::to_string(taken.port()) + " --out " + (dir / "refused").string(),
                     &log),
        4);
    EXPECT_NE(log.find("cannot listen on port " + std::to_string(taken.port())), std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(dir / "refused"));
  }
  // Nor beyond the size allowed (the study holds about 180 KiB).
  EXPECT_EQ(test::runCli(move + (dir / "refused").string() + " --max-mb 0.05", &log), 4);
  EXPECT_NE(log.find("size limit"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "refused"));
  // A folder that is not a FlowLens result is never replaced.
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "keep";
  EXPECT_EQ(
      test::runCli(pacs + "get --quiet --study " + uid + " --out " + (dir / "mine").string(), &log),
      1);
  EXPECT_TRUE(fs::exists(dir / "mine" / "notes.txt"));

  // Faults, each a clear message and exit 4, within the timeout.
  EXPECT_EQ(test::runCli("pacs echo --port " + port + " --called-aet WRONG", &log), 4);
  EXPECT_NE(log.find("it refused the association"), std::string::npos) << log;
  EXPECT_NE(log.find("'WRONG'"), std::string::npos) << log;
  const std::string closed = std::to_string(test::freeLoopbackPort());
  EXPECT_EQ(test::runCli("pacs echo --port " + closed + " --called-aet ORTHANC", &log), 4);
  EXPECT_NE(log.find("nothing listens"), std::string::npos) << log;
  // A PACS that takes the connection and never answers: given up after the timeout.
  const test::SilentPeer silent;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(test::runCli("pacs echo --port " + std::to_string(silent.port()) +
                             " --called-aet ORTHANC --timeout 2",
                         &log),
            4);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(log.find("no answer within 2 s"), std::string::npos) << log;
  EXPECT_GE(seconds, 1.5) << log;
  EXPECT_LT(seconds, 6.0) << log;
  // An AE title the PACS does not know may not query it.
  EXPECT_EQ(test::runCli(pacs + "find --aet STRANGER", &log), 4);
  EXPECT_NE(log.find("allows our AE title 'STRANGER' to use C-FIND"), std::string::npos) << log;
  EXPECT_EQ(test::runCli("pacs get --study " + uid + " --called-aet ORTHANC", &log), 2);
  EXPECT_NE(log.find("--out"), std::string::npos) << log;
  EXPECT_EQ(test::runCli("pacs ping --called-aet ORTHANC", &log), 2);
  EXPECT_EQ(
      test::runCli("pacs echo --port " + port + " --called-aet ORTHANC --aet BAD\\\\AET", &log), 2);
}

// A retrieve the user cancels (Ctrl-C) mid-transfer, by C-GET and by C-MOVE: exit 130, nothing
// left. An association that breaks off mid-transfer (the PACS killed while it sends): the
// retrieve is reported as partial with what arrived, exit 4, and neither the folder nor its
// staging copy is left behind.
TEST(Pacs, ARetrieveCancelledOrCutOffMidTransferLeavesNothing) {
  test::TempDir dir("pacs_cut");
  std::string log;
  ASSERT_EQ(test::runCli("phantom --out " + (dir / "case").string() +
                             " --size 32x24x15 --spacing 3x3x4 --frames 10 --quiet",
                         &log),
            0)
      << log;
  const int receiverPort = test::freeLoopbackPort();
  test::OrthancServer orthanc(dir / "orthanc", "ORTHANC", {{"flowlens", "FLOWLENS", receiverPort}});
  const std::string port = std::to_string(orthanc.dicomPort());
  ASSERT_EQ(test::runCommand("TCP_NODELAY=1 storescu -aec ORTHANC -aet STORESCU +sd +r "
                             "127.0.0.1 " +
                                 port + " " + (dir / "case" / "dicom").string(),
                             &log),
            0)
      << log;
  const std::string pacs = "pacs --port " + port + " --called-aet ORTHANC ";
  ASSERT_EQ(test::runCli(pacs + "find --json", &log), 0) << log;
  const std::string uid = nlohmann::json::parse(log)[0]["study_instance_uid"];

  // Ctrl-C once some images are in the staging folder: exit 130, nothing left behind.
  const auto stagingImages = [&](const std::string& prefix) {
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (e.path().filename().string().rfind(prefix + ".partial", 0) == 0)
        return std::distance(fs::directory_iterator(e.path()), fs::directory_iterator{});
    return std::ptrdiff_t{0};
  };
  for (const std::string verb : {"get", "move"}) {
    const fs::path pidFile = dir / (verb + ".pid");
    int cancelled = -1;
    std::thread run([&] {
      cancelled =
          test::runCommand("sh -c 'echo $$ > " + pidFile.string() + "; exec " + FLOWLENS_CLI + " " +
                           pacs + verb + " --quiet --study " + uid + " --move-port " +
                           std::to_string(receiverPort) + " --out " + (dir / verb).string() + "'");
    });
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (stagingImages(verb) <= 20 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(std::stoi(test::readFile(pidFile)), SIGINT);
    run.join();
    EXPECT_EQ(cancelled, 130) << verb;
    EXPECT_FALSE(fs::exists(dir / verb)) << verb;
    EXPECT_EQ(stagingImages(verb), 0) << verb << ": the staging folder was left";
  }

  int status = -1;
  std::string getLog;
  std::thread get([&] {
    status = test::runCli(
        pacs + "get --quiet --timeout 5 --study " + uid + " --out " + (dir / "got").string(),
        &getLog);
  });
  // Once some images are in the staging folder, the PACS goes away.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool cut = false;
  while (!cut && std::chrono::steady_clock::now() < deadline) {
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (e.path().filename().string().rfind("got.partial", 0) == 0 &&
          std::distance(fs::directory_iterator(e.path()), fs::directory_iterator{}) > 20) {
        orthanc.killNow();
        cut = true;
        break;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  get.join();
  ASSERT_TRUE(cut) << "the retrieve ended before it could be cut: " << getLog;
  std::cout << getLog;
  EXPECT_EQ(status, 4) << getLog;
  EXPECT_NE(getLog.find("partial"), std::string::npos) << getLog;
  EXPECT_NE(getLog.find("image(s) arrived"), std::string::npos) << getLog;
  EXPECT_FALSE(fs::exists(dir / "got"));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().rfind("got", 0), std::string::npos)
        << e.path() << " was left behind";
}
