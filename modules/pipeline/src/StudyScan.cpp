#include "flowlens/pipeline/StudyScan.h"

#include "flowlens/core/Error.h"
#include "flowlens/io/StudyJson.h"

namespace flowlens::pipeline {
namespace {

nlohmann::json seriesJson(const dicom::SeriesSummary& s, bool used) {
  return {{"series_number", s.seriesNumber},
          {"description", s.description},
          {"series_instance_uid", s.seriesInstanceUid},
          {"study_instance_uid", s.studyInstanceUid},
          {"modality", s.modality},
          {"manufacturer", s.manufacturer},
          {"vendor_style", s.vendorStyle},
          {"files", s.fileCount},
          {"magnitude_images", s.magnitudeImages},
          {"velocity_images", s.velocityImages},
          {"used", used},
          {"ignored_reason", s.ignoredReason},
          {"venc_source", s.vencSource}};
}

}  // namespace

StudyScanReport scanStudy(const std::filesystem::path& dir, const dicom::ImportOptions& options,
                          const Progress& progress) {
  StudyScanReport r;
  r.scan = dicom::scanDirectory(dir, progress);
  try {
    r.plan = dicom::planImport(r.scan, options);
  } catch (const InputError& e) {
    r.error = e.what();
    return r;
  }
  for (std::size_t s : dicom::seriesUsedBy(r.scan, *r.plan)) r.usedSeries.insert(s);
  // The encoding-direction check needs the velocities: decode them.
  try {
    r.encoding = analysis::checkEncoding(dicom::decodeImport(r.scan, *r.plan, options, progress));
  } catch (const InputError& e) {
    r.error = e.what();
  }
  return r;
}

nlohmann::json StudyScanReport::toJson() const {
  nlohmann::json j = {{"input", scan.root.string()},
                      {"files_seen", scan.filesSeen},
                      {"warnings", scan.warnings},
                      {"series", nlohmann::json::array()}};
  for (std::size_t s = 0; s < scan.series.size(); ++s)
    j["series"].push_back(seriesJson(scan.series[s], usedSeries.count(s) > 0));
  if (!error.empty()) {
    j["error"] = error;
    return j;
  }
  FlowSeries summary;
  summary.geometry = plan->geometry;
  summary.triggerTimesMs = plan->triggerTimesMs;
  summary.encoding = plan->encoding;
  summary.patient = scan.patient;
  j["flow_study"] = io::studyToJson(summary);
  j["flow_study"]["vendor_style"] = plan->vendorStyle;
  j["flow_study"]["notes"] = plan->notes;
  j["flow_study"]["encoding_check"] = encoding.toJson();
  return j;
}

}  // namespace flowlens::pipeline
