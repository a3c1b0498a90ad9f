#include "flowlens/pacs/PacsCommandOptions.h"

namespace flowlens::pacs {

std::vector<OptionSpec> pacsCommandOptions() {
  const PacsPeer d;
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
