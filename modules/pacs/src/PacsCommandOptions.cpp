#include "flowlens/pacs/PacsCommandOptions.h"

#include <algorithm>

namespace flowlens::pacs {

std::vector<OptionSpec> pacsCommandOptions() {
  const PacsPeer d;
  const ReceiverOptions r;
  return {
      withoutDefault(textOption("host", "HOST", "the PACS' host name or address"), d.host),
      integerOption("port", "PORT", d.port, 1, 65535, "", "the PACS' DICOM port"),
      withoutDefault(textOption("called-aet", "AET", "the PACS' AE title"), "required"),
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
      numberOption("max-mb", "MB", double(r.maxBytes >> 20), 0.01, 1e7, "MiB",
                   "`move`: the study's size beyond which our SCP refuses images"),
  };
}

PacsPeer peerFrom(const OptionValues& v) {
  PacsPeer peer;
  peer.host = v.has("host") ? v.text("host") : peer.host;
  peer.port = v.integer("port");
  if (v.has("called-aet")) peer.calledAet = v.text("called-aet");
  if (v.has("aet")) peer.callingAet = v.text("aet");
  peer.timeoutSeconds = v.integer("timeout");
  checkPeer(peer);
  return peer;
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

ReceiverOptions receiverFrom(const OptionValues& v) {
  ReceiverOptions r;
  r.port = v.integer("move-port");
  if (v.has("allow-aet")) r.allowedAets = commaList(v.text("allow-aet"));
  if (v.has("allow-host")) r.allowedHosts = commaList(v.text("allow-host"));
  r.maxBytes = static_cast<std::size_t>(v.number("max-mb") * 1024.0 * 1024.0);
  return r;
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
