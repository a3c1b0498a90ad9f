// flowlens-cli pacs echo|find|get|move: the PACS client (modules/pacs, docs/pacs.md).

#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.h"
#include "ProgressLine.h"
#include "flowlens/core/Error.h"
#include "flowlens/pacs/DimseClient.h"
#include "flowlens/pacs/PacsCommandOptions.h"

namespace flowlens::cli {
namespace {

// A count the PACS may not have given (-1).
std::string countText(long n) { return n < 0 ? "?" : std::to_string(n); }
nlohmann::json countJson(long n) { return n < 0 ? nlohmann::json() : nlohmann::json(n); }

int runFind(const OptionValues& options, const pacs::PacsPeer& peer) {
  pacs::StudyQuery query;
  try {
    query = pacs::studyQueryFrom(options);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const bool json = options.has("json");
  nlohmann::json out = nlohmann::json::array();
  if (options.text("level") == "series") {
    if (query.studyInstanceUid.empty()) throw UsageError("find --level series needs --study UID");
    for (const auto& s : pacs::findSeries(peer, query.studyInstanceUid)) {
      if (json) {
        out.push_back({{"series_instance_uid", s.seriesInstanceUid},
                       {"modality", s.modality},
                       {"series_number", s.seriesNumber},
                       {"series_description", s.seriesDescription},
                       {"instances", countJson(s.instanceCount)}});
      } else {
        std::cout << s.seriesInstanceUid << "  " << s.modality << "  #" << s.seriesNumber << "  "
                  << s.seriesDescription << "  (" << countText(s.instanceCount) << " images)\n";
      }
    }
  } else {
    for (const auto& m : pacs::findStudies(peer, query)) {
      if (json) {
        out.push_back({{"study_instance_uid", m.studyInstanceUid},
                       {"patient_id", m.patientId},
                       {"patient_name", m.patientName},
                       {"study_date", m.studyDate},
                       {"study_time", m.studyTime},
                       {"study_description", m.studyDescription},
                       {"accession_number", m.accessionNumber},
                       {"modalities", m.modalities},
                       {"series", countJson(m.seriesCount)},
                       {"instances", countJson(m.instanceCount)}});
      } else {
        std::cout << m.studyInstanceUid << "  " << m.studyDate << "  " << m.patientId << "  "
                  << m.patientName << "  " << m.modalities << "  " << m.studyDescription << "  ("
                  << countText(m.seriesCount) << " series, " << countText(m.instanceCount)
                  << " images)\n";
      }
    }
  }
  if (json) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int runPacs(const CommandLine& line) {
  const OptionValues& options = line.options;
  const std::string& verb = line.operands.front();
  if (verb != "echo" && verb != "find" && verb != "get" && verb != "move")
    throw UsageError("pacs: unknown verb '" + verb + "' (echo, find, get or move)");
  // A settings file or profile that cannot be used is bad input (exit 1); a bad value on the
  // command line or a missing --called-aet is a bad command line (exit 2).
  const pacs::PacsSettings settings = pacs::pacsSettingsFrom(options);
  const pacs::PacsPeer& peer = settings.peer;
  if (peer.calledAet.empty())
    throw UsageError("pacs needs --called-aet (the PACS' AE title) or a --profile that has it");
  try {
    pacs::checkPeer(peer);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  if (verb == "echo") {
    pacs::echo(peer);
    std::cout << "C-ECHO: " << pacs::describe(peer) << " answered\n";
    return 0;
  }
  if (verb == "find") return runFind(options, peer);
  if (!options.has("study") || !options.has("out"))
    throw UsageError("pacs " + verb + " needs --study UID and --out DIR");
  const std::string out = options.text("out");
  const auto progress = makeProgressLine(options.has("quiet"));
  const auto summary = verb == "get" ? pacs::getStudy(peer, options.text("study"), out, progress)
                                     : pacs::moveStudy(peer, options.text("study"), out,
                                                       settings.receiver, progress);
  std::cout << "retrieved " << summary.images << " images (" << summary.bytes / 1024 << " KiB) of "
            << options.text("study") << " from " << pacs::describe(peer) << " into " << out << "\n";
  return 0;
}

}  // namespace flowlens::cli
