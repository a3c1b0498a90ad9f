#include "flowlens/review/PatientBanner.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace flowlens::review {
namespace {

std::string scanner(const StudyInfo& study) {
  std::string out = study.manufacturer;
  if (!study.modelName.empty()) out += (out.empty() ? "" : " ") + study.modelName;
  if (study.fieldStrengthT > 0.0) {
    std::ostringstream t;
    t << study.fieldStrengthT << " T";
    out += (out.empty() ? "" : " ") + t.str();
  }
  return out;
}

}  // namespace

std::string isoDate(const std::string& d) {
  const bool digits = d.size() == 8 && std::all_of(d.begin(), d.end(), [](unsigned char c) {
                        return std::isdigit(c) != 0;
                      });
  return digits ? d.substr(0, 4) + "-" + d.substr(4, 2) + "-" + d.substr(6, 2) : d;
}

std::string personName(const std::string& dicomName) {
  std::vector<std::string> parts;
  std::stringstream in(dicomName.substr(0, dicomName.find('=')));  // the alphabetic form only
  for (std::string part; std::getline(in, part, '^');) parts.push_back(part);
  std::string out = parts.empty() ? std::string() : parts[0];
  std::string given;
  for (std::size_t i = 1; i < parts.size() && i < 3; ++i)
    if (!parts[i].empty()) given += (given.empty() ? "" : " ") + parts[i];
  if (!given.empty()) out += (out.empty() ? "" : ", ") + given;
  return out;
}

std::string sexInWords(const std::string& dicomSex) {
  if (dicomSex == "F") return "female";
  if (dicomSex == "M") return "male";
  if (dicomSex == "O") return "other";
  return "";
}

std::string patientBanner(const FlowSeries& series, bool anonymised) {
  std::vector<std::string> fields;
  const auto add = [&](const std::string& prefix, const std::string& value) {
    if (!value.empty()) fields.push_back(prefix + value);
  };
  if (anonymised) {
    fields.push_back("anonymised");
  } else {
    const PatientInfo& p = series.patient;
    add("", personName(p.name));
    add("ID ", p.id);
    add("born ", isoDate(p.birthDate));
    add("", sexInWords(p.sex));
    std::string study = isoDate(series.study.studyDate);
    if (!series.study.studyDescription.empty())
      study += (study.empty() ? "" : " ") + series.study.studyDescription;
    add("study ", study);
  }
  add("", scanner(series.study));
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : " · ") + f;
  return out;
}

}  // namespace flowlens::review
