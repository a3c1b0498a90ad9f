#include "flowlens/pacs/PacsCommandOptions.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flowlens/core/Error.h"

namespace fs = std::filesystem;

namespace flowlens::pacs {

std::vector<OptionSpec> pacsCommandOptions() {
  const PacsPeer d;
  const ReceiverOptions r;
  return {
      withoutDefault(textOption("host", "HOST", "the PACS' host name or address"), d.host),
      integerOption("port", "PORT", d.port, 1, 65535, "", "the PACS' DICOM port"),
      withoutDefault(textOption("called-aet", "AET", "the PACS' AE title"),
                     "the profile's; required without one"),
      withoutDefault(textOption("aet", "AET", "our AE title, which the PACS must know"),
                     d.callingAet),
      integerOption("timeout", "S", d.timeoutSeconds, 1, 3600, "s",
                    "how long to wait for the connection, the association and each message"),
      choiceOption("level", {"study", "series"}, "study",
                   "`find`: one line per study, or per series of --study"),
      withoutDefault(textOption("patient-id", "ID", "`find`: the patient ID (* and ? match)")),
      withoutDefault(textOption("patient-name", "NAME",
                                "`find`: the patient's name, FAMILY^GIVEN (* and ? match)")),
      withoutDefault(textOption("study-date", "DATE",
                                "`find`: YYYYMMDD, or a range YYYYMMDD-YYYYMMDD, YYYYMMDD- or "
                                "-YYYYMMDD")),
      withoutDefault(textOption("modality", "MOD", "`find`: a modality of the study, e.g. MR")),
      withoutDefault(textOption("description", "TEXT", "`find`: the study description")),
      withoutDefault(textOption("accession", "NUMBER", "`find`: the accession number")),
      withoutDefault(textOption("study", "UID",
                                "`get`: the study to retrieve; `find --level series`: whose "
                                "series")),
      withoutDefault(textOption("out", "DIR", "`get`: the study's folder, written atomically")),
      flagOption("json", "`find`: prints the matches as JSON"),
      integerOption("move-port", "PORT", r.port, 1, 65535, "",
                    "`move`: the port of our storage SCP, which the PACS sends the images to (it "
                    "must know our AE title at this host and port)"),
      withoutDefault(
          textOption("allow-aet", "AET,...", "`move`: the AE titles allowed to store into our SCP"),
          "the PACS' --called-aet only"),
      withoutDefault(textOption("allow-host", "ADDRESS,...",
                                "`move`: the addresses allowed to connect to our SCP"),
                     "127.0.0.1 only"),
      withoutDefault(textOption("profile", "NAME",
                                "the PACS (and `move`'s SCP) as the settings file's profile "
                                "NAME has it; the options above override it"),
                     "none: the options alone"),
      withoutDefault(textOption("pacs-settings", "FILE", "the settings file of the profiles"),
                     "$XDG_CONFIG_HOME/flowlens/pacs.json, else ~/.config/flowlens/pacs.json"),
      numberOption("max-mb", "MB", double(r.maxBytes >> 20), 0.01, 1e7, "MiB",
                   "`move`: the study's size beyond which our SCP refuses images"),
  };
}

namespace {

// "A,B,C" as its non-empty parts.
std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

fs::path defaultPacsSettingsFile() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return fs::path(xdg) / "flowlens" / "pacs.json";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : ".") / ".config" / "flowlens" / "pacs.json";
}

namespace {

// The profile `name` of the settings file, applied to `s`.
void applyProfile(const fs::path& file, const std::string& name, PacsSettings& s) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the PACS settings file");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not JSON (" + e.what() + ")");
  }
  const auto profiles = root.find("profiles");
  if (profiles == root.end() || !profiles->is_object())
    throw InputError(file.string() + ": has no \"profiles\" object");
  const auto profile = profiles->find(name);
  if (profile == profiles->end() || !profile->is_object()) {
    std::string known;
    for (const auto& [key, value] : profiles->items()) known += (known.empty() ? "" : ", ") + key;
    throw InputError(file.string() + ": has no profile '" + name +
                     "' (it has: " + (known.empty() ? "none" : known) + ")");
  }
  const auto where = [&](const char* key) {
    return file.string() + ": profile '" + name + "': " + key;
  };
  try {
    for (const auto& [key, value] : profile->items()) {
      if (key == "host")
        s.peer.host = value.get<std::string>();
      else if (key == "port")
        s.peer.port = value.get<int>();
      else if (key == "called_aet")
        s.peer.calledAet = value.get<std::string>();
      else if (key == "aet")
        s.peer.callingAet = value.get<std::string>();
      else if (key == "timeout_s")
        s.peer.timeoutSeconds = value.get<int>();
      else if (key == "move_port")
        s.receiver.port = value.get<int>();
      else if (key == "allow_aet")
        s.receiver.allowedAets = value.get<std::vector<std::string>>();
      else if (key == "allow_host")
        s.receiver.allowedHosts = value.get<std::vector<std::string>>();
      else if (key == "max_mb")
        s.receiver.maxBytes = static_cast<std::size_t>(value.get<double>() * 1024.0 * 1024.0);
      else
        throw InputError(where(key.c_str()) +
                         " is not a setting (host, port, called_aet, aet, timeout_s, move_port, "
                         "allow_aet, allow_host, max_mb)");
    }
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() + ": profile '" + name +
                     "': a value of the wrong type (numbers for port, timeout_s, move_port and "
                     "max_mb, text for host and AE titles, lists of text for allow_aet and "
                     "allow_host)");
  }
}

}  // namespace

PacsSettings pacsSettingsFrom(const OptionValues& v) {
  PacsSettings s;
  if (v.has("profile"))
    applyProfile(
        v.has("pacs-settings") ? fs::path(v.text("pacs-settings")) : defaultPacsSettingsFile(),
        v.text("profile"), s);
  if (v.has("host")) s.peer.host = v.text("host");
  if (v.has("port")) s.peer.port = v.integer("port");
  if (v.has("called-aet")) s.peer.calledAet = v.text("called-aet");
  if (v.has("aet")) s.peer.callingAet = v.text("aet");
  if (v.has("timeout")) s.peer.timeoutSeconds = v.integer("timeout");
  if (v.has("move-port")) s.receiver.port = v.integer("move-port");
  if (v.has("allow-aet")) s.receiver.allowedAets = commaList(v.text("allow-aet"));
  if (v.has("allow-host")) s.receiver.allowedHosts = commaList(v.text("allow-host"));
  if (v.has("max-mb"))
    s.receiver.maxBytes = static_cast<std::size_t>(v.number("max-mb") * 1024.0 * 1024.0);
  return s;
}

StudyQuery studyQueryFrom(const OptionValues& v) {
  StudyQuery q;
  const auto take = [&](const char* option, std::string& field) {
    if (v.has(option)) field = v.text(option);
  };
  take("patient-id", q.patientId);
  take("patient-name", q.patientName);
  take("study-date", q.studyDate);
  take("modality", q.modality);
  take("description", q.studyDescription);
  take("accession", q.accessionNumber);
  take("study", q.studyInstanceUid);
  checkQuery(q);
  return q;
}

}  // namespace flowlens::pacs
