// Header text in every Specific Character Set a hospital export uses (issue 34, item 1): a
// study written by the independent pydicom writer, its patient name and study description
// rewritten by pydicom in another character set (tests/integration/recode_text.py), imported:
// study.json and `info --json` parse, and hold what pydicom decodes from the same files.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "TestSupport.h"

namespace fs = std::filesystem;
using namespace flowlens;
using Json = nlohmann::json;

namespace {

struct CharacterSetCase {
  const char* label;
  const char* charset;
  const char* name;
  const char* description;
  const char* declared;  // another set written into the files; "" = the one encoded in
};

class CharacterSets : public ::testing::TestWithParam<CharacterSetCase> {};

const std::string kPython = "/usr/bin/python3 " + std::string(FLOWLENS_TEST_SCRIPTS);

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A small study by the independent writer in dir/study/dicom.
void writeStudy(const fs::path& dir) {
  std::string output;
  ASSERT_EQ(test::runCommand(kPython +
                                 "/vendor_studies/make_vendor_study.py --style "
                                 "siemens-inplane --size 12x10x4 --frames 2 --out " +
                                 (dir / "study").string(),
                             &output),
            0)
      << output;
}

// writeStudy, each file then edited by pydicom: `edit` is Python run for every file with `ds`
// read from path `f` (it saves what it changes).
void writeEditedStudy(const fs::path& dir, const std::string& edit) {
  ASSERT_NO_FATAL_FAILURE(writeStudy(dir));
  std::string output;
  const std::string script = "import glob, pydicom\nfor f in glob.glob(\"" +
                             (dir / "study" / "dicom").string() +
                             "/*.dcm\"):\n    ds = pydicom.dcmread(f)\n" + edit;
  ASSERT_EQ(test::runCommand("/usr/bin/python3 -c " + quoted(script), &output), 0) << output;
}

}  // namespace

TEST_P(CharacterSets, TextReadsAsPydicomDecodesItAndEveryJsonParses) {
  const auto& c = GetParam();
  test::TempDir dir("charset");
  ASSERT_NO_FATAL_FAILURE(writeStudy(dir.path()));
  std::string output;
  ASSERT_EQ(
      test::runCommand(kPython + "/recode_text.py " + (dir / "study" / "dicom").string() + " " +
                           quoted(c.charset) + " " + quoted(c.name) + " " + quoted(c.description) +
                           (*c.declared ? " --declare " + quoted(c.declared) : "") + " 2>/dev/null",
                       &output),
      0)
      << output;
  const Json expected = Json::parse(output.substr(output.find('{')));
  ASSERT_EQ(test::runCli("import " + (dir / "study" / "dicom").string() + " --out " +
                             (dir / "imported").string() + " --quiet",
                         &output),
            0)
      << output;
  const Json study = Json::parse(test::readFile(dir / "imported" / "study.json"));
  EXPECT_EQ(study["patient"]["name"], expected["name"]);
  EXPECT_EQ(study["study"]["description"], expected["description"]);
  ASSERT_EQ(test::runCli("info " + (dir / "study" / "dicom").string() + " --json", &output), 0)
      << output;
  EXPECT_NO_THROW((void)Json::parse(output.substr(output.find('{')))) << output;
  // What could not be decoded is said.
  const std::string notes = study["provenance"].dump();
  if (*c.declared)
    EXPECT_NE(notes.find("not valid in Specific Character Set"), std::string::npos) << notes;
  else
    EXPECT_EQ(notes.find("Specific Character Set"), std::string::npos) << notes;
}

INSTANTIATE_TEST_SUITE_P(
    HospitalExports, CharacterSets,
    ::testing::Values(
        CharacterSetCase{"latin1", "ISO_IR 100", "Müller^Jürgen", "Aorta Fluß", ""},
        CharacterSetCase{"utf8", "ISO_IR 192", "Müller^Jürgen", "Ärzte 心臓", ""},
        // PS3.5 H.3.1's example: the alphabetic, ideographic and phonetic groups.
        CharacterSetCase{"japanese", "\\ISO 2022 IR 87", "Yamada^Tarou=山田^太郎=やまだ^たろう",
                         "心臓 4D", ""},
        // Latin-1 bytes declared as UTF-8: what cannot be decoded is U+FFFD, as pydicom reads it.
        CharacterSetCase{"wrongly_declared", "ISO_IR 100", "Müller^Jürgen", "Aorta Fluß",
                         "ISO_IR 192"}),
    [](const auto& info) { return std::string(info.param.label); });

// Header text comes only from elements with a string VR and of bounded length (issue 34, item 4):
// a description whose VR a damaged file made OB reads as absent, not as its bytes printed as
// numbers, and a patient name of 100,000 characters is not read (nor does it slow the scan down).
TEST(HeaderText, OnlyStringElementsOfBoundedLengthAreRead) {
  test::TempDir dir("header-text");
  ASSERT_NO_FATAL_FAILURE(writeEditedStudy(dir.path(),
                                           "    del ds.StudyDescription\n"
                                           "    ds.add_new(0x00081030, \"OB\", b\"Aorta\")\n"
                                           "    ds.PatientName = \"A\" * 100000\n"
                                           "    ds.save_as(f)\n"));
  std::string output;
  ASSERT_EQ(test::runCli("import " + (dir / "study" / "dicom").string() + " --out " +
                             (dir / "imported").string() + " --quiet",
                         &output),
            0)
      << output;
  const Json study = Json::parse(test::readFile(dir / "imported" / "study.json"));
  EXPECT_EQ(study["study"].value("description", ""), "");
  EXPECT_EQ(study["patient"].value("name", "").size(), 0u) << "the 100,000-character name was read";
}

// What `info` prints for people (not --json) is valid UTF-8 without terminal controls, whatever
// bytes the headers hold: here a Specific Character Set with a Latin-1 byte and a patient name with
// ISO 2022 escapes under a set that has none (each once went to the terminal raw).
TEST(HeaderText, InfoPrintsValidUtf8WithoutTerminalControls) {
  test::TempDir dir("terminal-text");
  // pydicom refuses such bytes: placeholders of the same length are swapped in the file.
  ASSERT_NO_FATAL_FAILURE(writeEditedStudy(
      dir.path(),
      "    ds.SpecificCharacterSet = \"ISO_IR 1Z0\"\n"
      "    ds.PatientName = \"Yamada#$B;3ED#(B^@31m\"\n"
      "    ds.save_as(f)\n"
      "    data = open(f, \"rb\").read().replace(b\"ISO_IR 1Z0\", b\"ISO_IR 1\\xa60\")\n"
      "    data = data.replace(b\"Yamada#$B;3ED#(B^@31m\", "
      "b\"Yamada\\x1b$B;3ED\\x1b(B^\\x9b31m\")\n"
      "    open(f, \"wb\").write(data)\n"));
  std::string output;
  const fs::path printed = dir / "printed.txt";
  test::runCommand(std::string(FLOWLENS_CLI) + " info " + (dir / "study" / "dicom").string() +
                       " > " + printed.string() + " 2>&1",
                   &output);
  // Python decides what valid UTF-8 is; no ESC (0x1B) or C1 control (U+0080-U+009F) may remain.
  EXPECT_EQ(test::runCommand("/usr/bin/python3 -c " +
                                 quoted("import sys, re; t = open(sys.argv[1], \"rb\").read()"
                                        ".decode(\"utf-8\"); sys.exit(1 if re.search("
                                        "\"[\\x1b\\x80-\\x9f]\", t) else 0)") +
                                 " " + printed.string(),
                             &output),
            0)
      << output << test::readFile(printed);
  EXPECT_NE(test::readFile(printed).find("Yamada"), std::string::npos);
}
