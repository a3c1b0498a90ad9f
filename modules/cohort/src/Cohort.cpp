#include "flowlens/cohort/Cohort.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

#include "CohortData.h"
#include "flowlens/analysis/Statistics.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/OutputSafety.h"
#include "flowlens/io/CsvTable.h"
#include "flowlens/io/JsonFile.h"
#include "flowlens/pipeline/Case.h"
#include "flowlens/pipeline/CaseFiles.h"

namespace fs = std::filesystem;

namespace flowlens::cohort {
namespace {

// What a case's log says went wrong: its process' error line ("flowlens-cli: error: ..."),
// else its last line.
std::string errorInLog(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("flowlens-cli: ", 0) == 0 && line.find("warning") == std::string::npos)
      return line.substr(14);
    if (!line.empty()) last = line;
  }
  return last;
}

void addNumber(io::CsvTable& table, double v) {
  if (std::isfinite(v))
    table.add(v);
  else
    table.add(std::string());
}

// The groups in the order they first appear in the manifest.
std::vector<std::string> groupsOf(const CohortManifest& manifest) {
  std::vector<std::string> groups;
  for (const auto& c : manifest.cases)
    if (std::find(groups.begin(), groups.end(), c.group) == groups.end()) groups.push_back(c.group);
  return groups;
}

std::vector<cohort::ComparisonRow> comparisonRows(const cohort::CohortData& data) {
  std::vector<cohort::ComparisonRow> rows;
  const auto& groups = data.groups;
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t j = i + 1; j < groups.size(); ++j)
      for (std::size_t m = 0; m < data.metricNames.size(); ++m) {
        const auto a = cohort::groupValues(data, groups[i], m);
        const auto b = cohort::groupValues(data, groups[j], m);
        rows.push_back({data.metricNames[m], groups[i], groups[j], analysis::summarise(a),
                        analysis::summarise(b), analysis::welchTTest(a, b),
                        analysis::mannWhitneyU(a, b)});
      }
  std::vector<double> welchP, mwP;
  for (const auto& r : rows) welchP.push_back(r.welch.p), mwP.push_back(r.mw.p);
  const auto welchHolm = analysis::holmAdjusted(welchP), mwHolm = analysis::holmAdjusted(mwP);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].welchHolm = welchHolm[k];
    rows[k].mwHolm = mwHolm[k];
  }
  return rows;
}

void writeComparison(const CohortLayout& layout, const std::vector<cohort::ComparisonRow>& rows) {
  io::CsvTable table({"metric",
                      "group_a",
                      "group_b",
                      "n_a",
                      "n_b",
                      "mean_a",
                      "sd_a",
                      "median_a",
                      "q1_a",
                      "q3_a",
                      "mean_b",
                      "sd_b",
                      "median_b",
                      "q1_b",
                      "q3_b",
                      "welch_t",
                      "welch_df",
                      "welch_p",
                      "welch_p_holm",
                      "welch_method",
                      "mann_whitney_u",
                      "mann_whitney_p",
                      "mann_whitney_p_holm",
                      "mann_whitney_method"});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    table.newRow();
    table.add(r.metric);
    table.add(r.a);
    table.add(r.b);
    table.add(static_cast<long long>(r.sa.n));
    table.add(static_cast<long long>(r.sb.n));
    for (const analysis::Summary* s : {&r.sa, &r.sb})
      for (double v : {s->mean, s->sd, s->median, s->q1, s->q3}) addNumber(table, v);
    for (double v : {r.welch.statistic, r.welch.df, r.welch.p, r.welchHolm}) addNumber(table, v);
    table.add(r.welch.method);
    for (double v : {r.mw.statistic, r.mw.p, r.mwHolm}) addNumber(table, v);
    table.add(r.mw.method);
  }
  table.write(layout.comparisonTable());
}

}  // namespace

void prepareCohortFolder(const CohortLayout& layout, const CohortManifest& manifest) {
  const fs::path& root = layout.root;
  std::error_code ec;
  if (fs::is_symlink(root, ec))
    throw InputError("cohort folder " + root.string() + " is a symbolic link");
  if (fs::exists(root, ec)) {
    if (!fs::is_directory(root, ec))
      throw InputError("cohort folder " + root.string() + " exists and is not a folder");
    if (!fs::is_empty(root, ec) && !fs::exists(root / kCohortMarkerFile, ec))
      throw InputError("cohort folder " + root.string() +
                       " is not empty and was not written by flowlens-cli cohort: nothing is "
                       "written there");
  }
  requireApart({root, "cohort folder"}, {manifest.file, "the manifest"});
  for (const auto& c : manifest.cases)
    requireApart({root, "cohort folder"}, {c.input, "the input of case " + c.id});
  for (const char* sub : {"cases", "parameters", "logs"}) {
    fs::create_directories(root / sub, ec);
    if (ec) throw InputError("cannot create " + (root / sub).string() + ": " + ec.message());
  }
  writeTextFileAtomically(root / kCohortMarkerFile, "FlowLens cohort folder\n");
}

std::vector<std::vector<std::string>> writeCaseJobs(
    const CohortLayout& layout, const CohortManifest& manifest,
    const nlohmann::json& cohortParameters, const std::vector<std::string>& extraArguments) {
  std::vector<std::vector<std::string>> jobs;
  for (const auto& c : manifest.cases) {
    const fs::path parameters = layout.parametersFile(c.id);
    const std::string text = caseParameters(cohortParameters, c).dump(2) + "\n";
    std::ifstream earlier(parameters);
    const std::string before{std::istreambuf_iterator<char>(earlier), {}};
    if (before != text) writeTextFileAtomically(parameters, text);
    std::vector<std::string> job{
        "process",  c.input.string(),    "--out",  layout.caseDirectory(c.id).string(),
        "--params", parameters.string(), "--quiet"};
    job.insert(job.end(), extraArguments.begin(), extraArguments.end());
    jobs.push_back(std::move(job));
  }
  return jobs;
}

bool caseIsDone(const CohortLayout& layout, const CohortCase& c) {
  try {
    const fs::path metrics = layout.caseDirectory(c.id) / pipeline::case_files::kMetrics;
    if (!fs::is_regular_file(metrics)) return false;
    const auto parameters = pipeline::parametersFromJson(
        io::readJsonFile(layout.parametersFile(c.id)), layout.parametersFile(c.id).string());
    const std::string expected =
        pipeline::stageKeys(pipeline::inputFingerprint(c.input), parameters).analysis;
    return io::readJsonFile(metrics).at("stages").at("analysis").at("cache_key") == expected;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<CaseRun> runCohortCases(const CohortLayout& layout, const CohortManifest& manifest,
                                    const std::vector<std::vector<std::string>>& jobs,
                                    int parallelJobs, const CaseRunner& runCase,
                                    const Progress& progress) {
  const std::size_t n = manifest.cases.size();
  std::vector<CaseRun> runs(n, CaseRun::Reused);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (!caseIsDone(layout, manifest.cases[i])) todo.push_back(i);
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t next = 0, ended = 0;
  const auto work = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard lock(mutex);
        if (next == todo.size() || progress.cancelRequested()) {
          finished.notify_all();  // the reporting loop may be waiting for a cancel
          return;
        }
        i = todo[next++];
      }
      const CohortCase& c = manifest.cases[i];
      std::string error;
      try {
        error = runCase(jobs[i], layout.logFile(c.id));
      } catch (const std::exception& e) {
        error = e.what();
      }
      // The call's own end goes into the log too: a crash writes no error line of its own.
      if (!error.empty())
        std::ofstream(layout.logFile(c.id), std::ios::app)
            << "flowlens-cli: error: the case's process call ended with " << error << "\n";
      // A call that says it succeeded but left no matching result failed too.
      const bool ok = error.empty() && caseIsDone(layout, c);
      std::lock_guard lock(mutex);
      runs[i] = ok ? CaseRun::Processed : CaseRun::Failed;
      ++ended;
      finished.notify_one();
    }
  };
  std::vector<std::thread> workers;
  const std::size_t count = std::min<std::size_t>(std::max(parallelJobs, 1), todo.size());
  for (std::size_t w = 0; w < count; ++w) workers.emplace_back(work);
  {
    std::unique_lock lock(mutex);
    for (std::size_t reported = 0; reported < todo.size();) {
      finished.wait(lock, [&] { return ended > reported || progress.cancelRequested(); });
      if (progress.cancelRequested()) break;
      reported = ended;
      lock.unlock();
      progress.report("cohort cases", double(reported) / double(todo.size()));
      lock.lock();
    }
  }
  for (auto& w : workers) w.join();
  progress.throwIfCancelled();
  return runs;
}

std::string snakemakeWorkflow(const CohortLayout& layout, const CohortManifest& manifest,
                              const std::vector<std::vector<std::string>>& jobs,
                              const fs::path& program) {
  // JSON strings and lists are Python literals. The shell commands are quoted by shlex and
  // {output:q}. Snakemake reads braces in file patterns as wildcards (escaping them does not
  // hold in every rule), so a folder with braces is refused.
  nlohmann::json byCase = nlohmann::json::object();
  for (std::size_t i = 0; i < manifest.cases.size(); ++i) byCase[manifest.cases[i].id] = jobs[i];
  const auto quoted = [](const fs::path& p) { return nlohmann::json(p.string()).dump(); };
  const std::string root = fs::absolute(layout.root).string();
  if (root.find_first_of("{}") != std::string::npos)
    throw InputError("the cohort folder " + root +
                     " holds a brace, which snakemake reads as a wildcard: choose another for "
                     "--emit snakemake");
  std::string s =
      R"(# Written by flowlens-cli cohort --emit snakemake (docs/cohorts.md): one job per case,
# each one `flowlens-cli process` call; a failing case makes its log too, and the last rule
# lists it in failures.csv. Run: snakemake --snakefile )" +
      root + "/" + kSnakefile + R"( --cores N
import shlex

)";
  s += "FLOWLENS = " + quoted(program) + "\n";
  s += "MANIFEST = " + quoted(fs::absolute(manifest.file)) + "\n";
  s += "COHORT = " + quoted(root) + "\n";
  s += "CASES = " + byCase.dump() + "\n";
  s += R"(
rule all:
    input: COHORT + "/cases.csv"

rule case:
    input: COHORT + "/parameters/{case}.json"
    output: COHORT + "/logs/{case}.log"
    params: command=lambda w: shlex.join([FLOWLENS] + CASES[w.case])
    shell: "{params.command} > {output:q} 2>&1 || true"

rule tables:
    input: expand(COHORT + "/logs/{case}.log", case=CASES)
    output: COHORT + "/cases.csv", COHORT + "/comparison.csv", COHORT + "/failures.csv",
            COHORT + "/agreement.csv", COHORT + "/report.html"
    params: command=shlex.join([FLOWLENS, "cohort", MANIFEST, "--out", COHORT, "--tables-only", "--quiet"])
    # exit 1: the tables are written and a case failed (in failures.csv)
    shell: "{params.command} || test $? -eq 1"
)";
  return s;
}

CohortTables writeCohortTables(const CohortLayout& layout, const CohortManifest& manifest) {
  cohort::CohortData data;
  data.groups = groupsOf(manifest);
  for (const auto& c : manifest.cases) {
    if (!caseIsDone(layout, c)) {
      data.failed.push_back(&c);
      const std::string error = errorInLog(layout.logFile(c.id));
      data.failureErrors.push_back(error.empty() ? std::string("not processed") : error);
      continue;
    }
    cohort::DoneCase d{
        &c, {}, io::readJsonFile(layout.caseDirectory(c.id) / pipeline::case_files::kMetrics), {}};
    d.metrics = pipeline::caseMetrics(d.metricsJson);
    try {
      for (const auto& t :
           io::readJsonFile(layout.caseDirectory(c.id) / pipeline::case_files::kStudy)
               .at("trigger_times_ms"))
        d.triggerTimesMs.push_back(t.get<double>());
    } catch (const std::exception&) {
    }
    for (const auto& m : d.metrics)
      if (std::find(data.metricNames.begin(), data.metricNames.end(), m.name) ==
          data.metricNames.end())
        data.metricNames.push_back(m.name);
    data.done.push_back(std::move(d));
  }
  // Every case on every column, in the same order (a plane one case lacks is empty there).
  for (auto& d : data.done) {
    std::vector<pipeline::CaseMetric> aligned;
    for (const auto& name : data.metricNames) {
      const auto found =
          std::find_if(d.metrics.begin(), d.metrics.end(),
                       [&](const pipeline::CaseMetric& m) { return m.name == name; });
      aligned.push_back({name, found == d.metrics.end() ? std::nan("") : found->value});
    }
    d.metrics = std::move(aligned);
  }
  std::vector<std::string> header{"case_id", "group"};
  header.insert(header.end(), data.metricNames.begin(), data.metricNames.end());
  io::CsvTable cases(header);
  for (const auto& d : data.done) {
    cases.newRow();
    cases.add(d.c->id);
    cases.add(d.c->group);
    for (const auto& m : d.metrics) addNumber(cases, m.value);
  }
  cases.write(layout.caseTable());
  io::CsvTable failures({"case_id", "group", "input", "error"});
  for (std::size_t k = 0; k < data.failed.size(); ++k) {
    failures.newRow();
    failures.add(data.failed[k]->id);
    failures.add(data.failed[k]->group);
    failures.add(data.failed[k]->input.string());
    failures.add(data.failureErrors[k]);
  }
  failures.write(layout.failureTable());
  data.comparison = comparisonRows(data);
  writeComparison(layout, data.comparison);
  cohort::writeAgreement(layout, data);
  writeTextFileAtomically(layout.report(), cohort::cohortReportHtml(manifest, data));
  return {int(data.done.size()), int(data.failed.size())};
}

}  // namespace flowlens::cohort
