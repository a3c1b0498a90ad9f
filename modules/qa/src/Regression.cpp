#include "flowlens/qa/Regression.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/ContentHash.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/InputFiles.h"
#include "flowlens/io/FrameCollection.h"
#include "flowlens/io/ImageDifference.h"
#include "flowlens/io/JsonFile.h"
#include "flowlens/io/StudyExport.h"
#include "flowlens/io/StudyJson.h"
#include "flowlens/io/VtiFile.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/pipeline/CaseMetrics.h"
#include "flowlens/report/SvgPlot.h"  // htmlEscaped: the same five characters as XML needs

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace flowlens::qa {
namespace {

constexpr const char* kFormat = "FlowLens regression baseline";

// Every input file (listInputFiles: the walk every reader of an input makes), by path relative
// to the input: its content hash.
Json inputHashes(const fs::path& input) {
  Json out = Json::object();
  const fs::path root = fs::is_directory(input) ? input : input.parent_path();
  for (const auto& file : listInputFiles(input).files)
    out[fs::relative(file, root).generic_string()] = fileContentHash(file);
  return out;
}

std::size_t peakEnergyFrame(const Json& metrics) {
  const Json::json_pointer p("/flow/kinetic_energy_mJ_per_frame");
  if (!metrics.contains(p) || metrics[p].empty()) return 0;
  const auto& e = metrics[p];
  return static_cast<std::size_t>(std::max_element(e.begin(), e.end()) - e.begin());
}

// The velocity frame a baseline keeps, as the case folder (an exported study) names it.
std::string frameFile(std::size_t frame) { return io::frameFile(io::kStudyFramesFolder, frame); }

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

RegressionCheck compareInput(const Json& description, const fs::path& input) {
  const Json now = inputHashes(input);
  const Json& then = description.at("input_files");
  std::vector<std::string> changed, missing, added;
  for (const auto& [file, hash] : then.items()) {
    if (!now.contains(file))
      missing.push_back(file);
    else if (now[file] != hash)
      changed.push_back(file);
  }
  for (const auto& [file, hash] : now.items())
    if (!then.contains(file)) added.push_back(file);
  RegressionCheck c{"input", "input files", changed.empty() && missing.empty() && added.empty(),
                    ""};
  if (c.passed) {
    c.message = "the " + std::to_string(then.size()) + " input files are those of the baseline";
    return c;
  }
  c.message = "the baseline is stale: it was made from other input files (" +
              std::to_string(changed.size()) + " changed, " + std::to_string(missing.size()) +
              " missing, " + std::to_string(added.size()) + " new";
  for (const auto* list : {&changed, &missing, &added})
    if (!list->empty()) {
      c.message += "; e.g. " + list->front();
      break;
    }
  c.message += "); update it with --update-baseline once the change is meant";
  return c;
}

RegressionCheck compareParameters(const Json& then, const Json& now) {
  std::map<std::string, Json> a, b;
  for (auto& [key, value] : io::flattenedJson(then)) a[key] = value;
  for (auto& [key, value] : io::flattenedJson(now)) b[key] = value;
  std::vector<std::string> differences;
  for (const auto& [key, value] : a)
    if (!b.count(key) || b[key] != value)
      differences.push_back(key + ": baseline " + value.dump() + ", now " +
                            (b.count(key) ? b[key].dump() : std::string("absent")));
  for (const auto& [key, value] : b)
    if (!a.count(key)) differences.push_back(key + ": baseline absent, now " + value.dump());
  RegressionCheck c{"parameters", "parameters", differences.empty(), ""};
  if (c.passed) c.message = "the parameters are the baseline's";
  for (const auto& d : differences) c.message += (c.message.empty() ? "" : "; ") + d;
  return c;
}

std::vector<RegressionCheck> compareMetrics(const Json& then, const Json& now,
                                            const RegressionTolerances& tolerances) {
  const auto a = pipeline::caseMetrics(then), b = pipeline::caseMetrics(now);
  std::vector<RegressionCheck> out;
  for (const auto& m : a) {
    const auto found = std::find_if(
        b.begin(), b.end(), [&](const pipeline::CaseMetric& x) { return x.name == m.name; });
    RegressionCheck c{"metric", m.name, true, ""};
    const auto own = tolerances.perMetric.find(m.name);
    const Tolerance t = own == tolerances.perMetric.end() ? tolerances.metrics : own->second;
    if (found == b.end()) {
      c.passed = false;
      c.message = "baseline " + number(m.value) + ", now absent";
    } else if (std::isnan(m.value) || std::isnan(found->value)) {
      c.passed = std::isnan(m.value) && std::isnan(found->value);
      c.message = "baseline " + number(m.value) + ", now " + number(found->value);
    } else {
      const double difference = std::abs(found->value - m.value);
      const double allowed = t.absolute + t.relative * std::abs(m.value);
      c.passed = difference <= allowed;
      c.message = "baseline " + number(m.value) + ", now " + number(found->value) +
                  " (difference " + number(difference) + ", tolerance " + number(allowed) + ")";
    }
    out.push_back(c);
  }
  for (const auto& m : b)
    if (std::none_of(a.begin(), a.end(),
                     [&](const pipeline::CaseMetric& x) { return x.name == m.name; }))
      out.push_back({"metric", m.name, false, "baseline absent, now " + number(m.value)});
  return out;
}

std::vector<RegressionCheck> compareFields(const BaselineLayout& baseline, const fs::path& result,
                                           std::size_t frame,
                                           const RegressionTolerances& tolerances) {
  std::vector<RegressionCheck> out;
  const auto maskThen = io::readVti(baseline.caseFile(pipeline::case_files::kSegmentation));
  const auto maskNow = io::readVti(result / pipeline::case_files::kSegmentation);
  const auto& a = maskThen.array("vessel_mask")[0];
  const auto& b = maskNow.array("vessel_mask")[0];
  if (a.size() != b.size()) {
    out.push_back({"field", "vessel mask", false,
                   "the grids differ: baseline " + std::to_string(a.size()) + " voxels, now " +
                       std::to_string(b.size())});
    return out;
  }
  std::size_t both = 0, inA = 0, inB = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    inA += a[i] > 0.5f;
    inB += b[i] > 0.5f;
    both += a[i] > 0.5f && b[i] > 0.5f;
  }
  const double dice = inA + inB ? 2.0 * double(both) / double(inA + inB) : 1.0;
  out.push_back({"field", "vessel mask", dice >= tolerances.minVesselDice,
                 "Dice " + number(dice) + " (at least " + number(tolerances.minVesselDice) +
                     "); baseline " + std::to_string(inA) + " voxels, now " + std::to_string(inB)});
  const auto vThen = io::readVti(baseline.caseFile(frameFile(frame))).array("velocity");
  const auto vNow = io::readVti(result / frameFile(frame)).array("velocity");
  for (const auto* v : {&vThen, &vNow})
    if (v->size() != 3 || (*v)[0].size() != a.size()) {
      out.push_back({"field", "velocity", false,
                     "the velocity of frame " + std::to_string(frame) +
                         " is not a 3-component field on the mask's grid"});
      return out;
    }
  double sum = 0.0, largest = 0.0;
  std::size_t voxels = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0.5f || b[i] > 0.5f)) continue;
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(double(vNow[c][i]) - double(vThen[c][i]), 2);
    sum += d2;
    largest = std::max(largest, std::sqrt(d2));
    ++voxels;
  }
  const double rms = voxels ? std::sqrt(sum / double(voxels)) : 0.0;
  const std::string where = " over the " + std::to_string(voxels) +
                            " voxels of either vessel mask, frame " + std::to_string(frame) +
                            " (peak kinetic energy)";
  out.push_back({"field", "velocity RMS difference", rms <= tolerances.maxVelocityRmsCmS,
                 "RMS |v_now - v_baseline| " + number(rms) + " cm/s (at most " +
                     number(tolerances.maxVelocityRmsCmS) + ")" + where});
  out.push_back({"field", "velocity largest difference",
                 largest <= tolerances.maxVelocityDifferenceCmS,
                 "largest |v_now - v_baseline| " + number(largest) + " cm/s (at most " +
                     number(tolerances.maxVelocityDifferenceCmS) + ")" + where});
  return out;
}

}  // namespace

RegressionTolerances readTolerances(const fs::path& file) {
  const Json j = io::readJsonFile(file);
  RegressionTolerances t;
  const std::string where = "tolerance file " + file.string();
  const auto tolerance = [&](const Json& v, const std::string& key) {
    if (!v.is_object()) throw InputError(where + ": " + key + " must be an object");
    Tolerance out;
    for (const auto& [k, x] : v.items()) {
      if (!x.is_number() || x.get<double>() < 0.0)
        throw InputError(where + ": " + key + "." + k + " must be a number, 0 or more");
      if (k == "absolute")
        out.absolute = x.get<double>();
      else if (k == "relative")
        out.relative = x.get<double>();
      else
        throw InputError(where + ": unknown key " + key + "." + k);
    }
    return out;
  };
  if (!j.is_object()) throw InputError(where + " must hold a JSON object");
  for (const auto& [key, v] : j.items()) {
    if (key == "metrics") {
      t.metrics = tolerance(v, key);
    } else if (key == "per_metric") {
      if (!v.is_object()) throw InputError(where + ": per_metric must be an object");
      for (const auto& [name, x] : v.items())
        t.perMetric[name] = tolerance(x, "per_metric." + name);
    } else if (key == "min_vessel_dice" || key == "max_velocity_rms_cm_per_s" ||
               key == "max_velocity_difference_cm_per_s") {
      if (!v.is_number() || v.get<double>() < 0.0)
        throw InputError(where + ": " + key + " must be a number, 0 or more");
      (key == "min_vessel_dice"             ? t.minVesselDice
       : key == "max_velocity_rms_cm_per_s" ? t.maxVelocityRmsCmS
                                            : t.maxVelocityDifferenceCmS) = v.get<double>();
    } else {
      throw InputError(where + ": unknown key " + key);
    }
  }
  return t;
}

Json toJson(const RegressionTolerances& t) {
  Json perMetric = Json::object();
  for (const auto& [name, x] : t.perMetric)
    perMetric[name] = {{"absolute", x.absolute}, {"relative", x.relative}};
  return {{"metrics", {{"absolute", t.metrics.absolute}, {"relative", t.metrics.relative}}},
          {"per_metric", perMetric},
          {"min_vessel_dice", t.minVesselDice},
          {"max_velocity_rms_cm_per_s", t.maxVelocityRmsCmS},
          {"max_velocity_difference_cm_per_s", t.maxVelocityDifferenceCmS}};
}

void writeBaseline(const fs::path& baseline, const fs::path& input, const fs::path& result,
                   const std::optional<fs::path>& image) {
  const Json metrics = io::readJsonFile(result / pipeline::case_files::kMetrics);
  const std::size_t frame = peakEnergyFrame(metrics);
  // Only a baseline is replaced: a case result or a cohort folder carries FlowLens' marker too.
  std::error_code ec;
  if (fs::exists(baseline, ec) && fs::is_directory(baseline, ec) && !fs::is_empty(baseline, ec)) {
    const BaselineLayout earlier{baseline};
    bool isBaseline = false;
    try {
      isBaseline = io::readJsonFile(earlier.description()).value("format", "") == kFormat;
    } catch (const std::exception&) {
    }
    if (!isBaseline)
      throw InputError(baseline.string() +
                       " is not a regression baseline (no baseline.json): "
                       "it is not replaced; give a new or empty folder");
  }
  StagedDirectory out(baseline, {{input, "the input"}, {result, "the result"}});
  const BaselineLayout layout{out.path()};
  for (const std::string& name :
       {std::string(pipeline::case_files::kMetrics), std::string(pipeline::case_files::kParameters),
        std::string(pipeline::case_files::kSegmentation), frameFile(frame)}) {
    fs::create_directories(layout.caseFile(name).parent_path());
    fs::copy_file(result / name, layout.caseFile(name));
  }
  const Json description{{"format", kFormat},
                         {"flowlens_version", FLOWLENS_VERSION},
                         {"input", fs::absolute(input).string()},
                         {"input_files", inputHashes(input)},
                         {"peak_energy_frame", frame}};
  writeTextFileAtomically(layout.description(), io::jsonText(description) + "\n");
  if (image) fs::copy_file(*image, layout.image());
  const BaselineLayout earlier{baseline};
  if (fs::is_regular_file(earlier.tolerances(), ec))
    fs::copy_file(earlier.tolerances(), layout.tolerances());
  out.commit();
}

Json baselineParameters(const fs::path& baseline) {
  const BaselineLayout layout{baseline};
  if (!fs::is_regular_file(layout.description()))
    throw InputError(baseline.string() +
                     " holds no baseline (no baseline.json): make one with "
                     "--update-baseline");
  return io::readJsonFile(layout.caseFile(pipeline::case_files::kParameters));
}

std::vector<RegressionCheck> compareWithBaseline(const fs::path& baseline, const fs::path& input,
                                                 const fs::path& result,
                                                 const std::optional<fs::path>& image,
                                                 const RegressionTolerances& tolerances) {
  const BaselineLayout layout{baseline};
  const Json description = io::readJsonFile(layout.description());
  if (description.value("format", "") != kFormat)
    throw InputError(layout.description().string() + " is not a FlowLens regression baseline");
  std::vector<RegressionCheck> checks{compareInput(description, input)};
  checks.push_back(
      compareParameters(io::readJsonFile(layout.caseFile(pipeline::case_files::kParameters)),
                        io::readJsonFile(result / pipeline::case_files::kParameters)));
  for (auto& c :
       compareMetrics(io::readJsonFile(layout.caseFile(pipeline::case_files::kMetrics)),
                      io::readJsonFile(result / pipeline::case_files::kMetrics), tolerances))
    checks.push_back(std::move(c));
  for (auto& c :
       compareFields(layout, result, description.value("peak_energy_frame", 0u), tolerances))
    checks.push_back(std::move(c));
  if (fs::exists(layout.image())) {
    RegressionCheck c{"image", "render", false, "no render of the new run to compare"};
    if (image) {
      const auto d = io::imageDifference(io::readPng(*image), io::readPng(layout.image()));
      c.passed = d.matches();
      c.message = number(100.0 * d.fractionOver) + " % of the pixels differ by more than " +
                  std::to_string(io::ImageDifference::kPixelThreshold) + " (at most " +
                  number(100.0 * io::ImageDifference::kMaxFractionOver) + " %), mean difference " +
                  number(d.meanDifference) + " (at most " +
                  number(io::ImageDifference::kMaxMeanDifference) + ")";
    }
    checks.push_back(c);
  }
  return checks;
}

std::string junitXml(const std::vector<RegressionCheck>& checks, const std::string& suite,
                     double seconds) {
  const auto failures = std::count_if(checks.begin(), checks.end(),
                                      [](const RegressionCheck& c) { return !c.passed; });
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites tests=\"" << checks.size() << "\" failures=\"" << failures << "\">\n"
    << "  <testsuite name=\"" << report::htmlEscaped(suite) << "\" tests=\"" << checks.size()
    << "\" failures=\"" << failures << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds
    << "\">\n";
  for (const auto& c : checks) {
    x << "    <testcase classname=\"flowlens.regress." << c.kind << "\" name=\""
      << report::htmlEscaped(c.name) << "\" time=\"0\">";
    if (c.passed)
      x << "<system-out>" << report::htmlEscaped(c.message) << "</system-out>";
    else
      x << "<failure message=\"" << report::htmlEscaped(c.message) << "\" type=\"" << c.kind
        << "\">" << report::htmlEscaped(c.name + ": " + c.message) << "</failure>";
    x << "</testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string regressionSummary(const std::vector<RegressionCheck>& checks) {
  std::string out;
  int failed = 0;
  for (const auto& c : checks)
    if (!c.passed) {
      out += "FAIL " + c.kind + " " + c.name + ": " + c.message + "\n";
      ++failed;
    }
  out += std::to_string(checks.size() - std::size_t(failed)) + " of " +
         std::to_string(checks.size()) + " checks passed\n";
  return out;
}

}  // namespace flowlens::qa
