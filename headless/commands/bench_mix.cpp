#include "headless/commands/bench_mix.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/design/parameter_space.h"
#include "core/util/csv.h"
#include "core/util/json_document.h"
#include "core/version.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/commands/bench_resources.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"
#include "headless/progress_bar.h"
#include "simulation/run_evaluator_threads.h"

namespace automode::cli {

namespace {

constexpr const char* kMixFile = "mix.csv";
constexpr const char* kMixProvenance = "mix.json";

// "sampled" or "designed": the first word of a listed FSM's source
std::string source_kind(const ListedFsm& f) { return f.source.substr(0, f.source.find(' ')); }

// user + system CPU seconds of the whole process so far (every thread)
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

struct MixRow {
  std::string task;
  int runs = 0;
  double wall_s = 0;
  double cpu_s = 0;  // CPU time of the batch: robust to other processes sharing the cores
  double ms_median = 0, ms_mean = 0;
  std::map<std::string, std::pair<double, int>> ms_mean_by_kind;  // kind → (mean ms, runs)
  double evaluations_per_second = 0;
  double per_core = 0;
};

MixRow mix_one(const TaskDefinition& task, const std::vector<ListedFsm>& sample, int runs, int jobs) {
  std::vector<RunRequest> batch;
  for (int k = 0; k < runs; ++k) {
    const auto& f = sample[static_cast<size_t>(k) % sample.size()];
    RunRequest r;
    r.candidate = k + 1;
    r.design = f.fsm;
    r.seed = 1 + static_cast<uint64_t>(k) / sample.size();
    r.phase = "bench-mix";
    batch.push_back(std::move(r));
  }
  const World world(task);
  ThreadedRunEvaluator evaluator(world, jobs);
  ProgressBar bar("bench --mix " + task.id, runs);
  int done = 0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  // the batch goes through the evaluator a design uses: each distinct string parsed once per batch
  const auto outcomes = evaluator.run(batch, [&](size_t, const RunOutcome&) { bar.update(++done); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = process_cpu_seconds() - cpu_start;
  bar.finish();
  MixRow row;
  row.task = task.id;
  row.runs = runs;
  row.wall_s = wall;
  row.cpu_s = cpu;
  std::vector<double> ms;
  std::map<std::string, std::vector<double>> by_kind;
  for (size_t k = 0; k < outcomes.size(); ++k) {
    const auto& f = sample[k % sample.size()];
    if (outcomes[k].failed)
      throw UsageError(task.id + ": " + f.id + " on seed " + std::to_string(batch[k].seed) + ": " + outcomes[k].error);
    ms.push_back(outcomes[k].wall_ms);
    by_kind[source_kind(f)].push_back(outcomes[k].wall_ms);
  }
  row.ms_median = median_of(ms);
  row.ms_mean = mean_of(ms);
  for (const auto& [kind, v] : by_kind) row.ms_mean_by_kind[kind] = {mean_of(v), static_cast<int>(v.size())};
  row.evaluations_per_second = runs / wall;
  row.per_core = row.evaluations_per_second / std::min(jobs, runs);
  return row;
}

nlohmann::json mix_row_json(const MixRow& r) {
  nlohmann::json by_kind = nlohmann::json::object();
  for (const auto& [kind, m] : r.ms_mean_by_kind) by_kind[kind] = {{"ms_per_evaluation_mean", m.first}, {"runs", m.second}};
  return {{"task", r.task},
          {"runs", r.runs},
          {"wall_s", r.wall_s},
          {"cpu_s", r.cpu_s},
          {"evaluations_per_cpu_second", r.cpu_s > 0 ? r.runs / r.cpu_s : 0.0},
          {"ms_per_evaluation", {{"median", r.ms_median}, {"mean", r.ms_mean}}},
          {"evaluations_per_second", r.evaluations_per_second},
          {"evaluations_per_second_per_core", r.per_core},
          {"by_source", by_kind}};
}

void print_mix_row(const MixRow& r) {
  std::printf("%-12s %5d runs  %7.1f eval/s per core (%7.1f eval/s, %7.1f per CPU-s)  ms/eval median %6.2f mean %6.2f",
              r.task.c_str(), r.runs, r.per_core, r.evaluations_per_second, r.cpu_s > 0 ? r.runs / r.cpu_s : 0.0,
              r.ms_median, r.ms_mean);
  for (const auto& [kind, m] : r.ms_mean_by_kind) std::printf("  %s %.2f", kind.c_str(), m.first);
  std::printf("\n");
}

}  // namespace

int run_mix(const std::vector<std::string>& tasks, int runs, int jobs, bool json) {
  const auto sample = parse_fsm_list(bench_resource(kMixFile), std::string("resources/bench/") + kMixFile);
  nlohmann::json out{{"version", kAutomodeVersion},
                     {"jobs", jobs},
                     {"physics", physics_settings_json(SimulationOptions{})},
                     {"mix", {{"pfsms", sample.size()},
                              {"runs", "run k: PFSM k mod " + std::to_string(sample.size()) + " on seed 1 + k div " +
                                           std::to_string(sample.size())},
                              {"provenance", nlohmann::json::parse(bench_resource(kMixProvenance))}}},
                     {"tasks", nlohmann::json::array()}};
  std::vector<MixRow> rows;
  for (const auto& name : tasks) rows.push_back(mix_one(load_task(name), sample, runs, jobs));
  for (const auto& r : rows) out["tasks"].push_back(mix_row_json(r));
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& r : rows) print_mix_row(r);
  }
  return kExitOk;
}

namespace {

// a design string of a Chocolate ledger with the last iteration it was raced in
struct LedgerCandidate {
  std::string design;
  int last_iteration = 0;
  long first_candidate = 0;
};

int column(const std::vector<std::string>& header, const std::string& name, const std::string& where) {
  auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw UsageError(where + ": no column '" + name + "' (not a design's evaluations.csv)");
  return static_cast<int>(it - header.begin());
}

std::vector<LedgerCandidate> read_ledger(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<std::string> header, fields;
  if (!std::getline(in, line) || !split_csv_line(line, header)) throw UsageError(path + ":1: no header");
  const int c_method = column(header, "method", path + ":1"), c_iteration = column(header, "iteration", path + ":1"),
            c_phase = column(header, "phase", path + ":1"), c_candidate = column(header, "candidate", path + ":1"),
            c_design = column(header, "design", path + ":1");
  std::map<std::string, LedgerCandidate> by_design;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::string where = path + ":" + std::to_string(line_no);
    if (!split_csv_line(line, fields) || fields.size() != header.size()) throw UsageError(where + ": malformed row");
    if (fields[c_method] != "chocolate") throw UsageError(where + ": method '" + fields[c_method] + "', expected chocolate");
    if (fields[c_phase] != "race") continue;  // post-selection and assessment runs are not design work
    int iteration = 0;
    long candidate = 0;
    try {
      iteration = std::stoi(fields[c_iteration]);
      candidate = std::stol(fields[c_candidate]);
    } catch (const std::exception&) {
      throw UsageError(where + ": iteration '" + fields[c_iteration] + "' or candidate '" + fields[c_candidate] +
                       "' is not an integer");
    }
    auto [it, fresh] = by_design.try_emplace(fields[c_design], LedgerCandidate{fields[c_design], iteration, candidate});
    if (!fresh) {
      it->second.last_iteration = std::max(it->second.last_iteration, iteration);
      it->second.first_candidate = std::min(it->second.first_candidate, candidate);
    }
  }
  std::vector<LedgerCandidate> out;
  for (auto& [_, c] : by_design) out.push_back(std::move(c));
  // latest iterations first; within one, in the order the design created them
  std::sort(out.begin(), out.end(), [](const LedgerCandidate& a, const LedgerCandidate& b) {
    return a.last_iteration != b.last_iteration ? a.last_iteration > b.last_iteration
                                                : a.first_candidate < b.first_candidate;
  });
  return out;
}

// settings.json beside the ledger: method, task, budget, seed and version of the design
nlohmann::json design_settings(const std::string& ledger) {
  const auto path = (std::filesystem::path(ledger).parent_path() / "settings.json").string();
  auto document = parse_json_document(read_file(path), path);
  if (!document) throw UsageError(document.error().message);
  const nlohmann::json& s = *document;
  nlohmann::json kept = nlohmann::json::object();
  for (const char* key : {"method", "task", "budget", "seed", "version", "options"})
    if (s.contains(key)) kept[key] = s[key];
  return kept;
}

std::string numbered(char prefix, int k) {
  char id[16];
  std::snprintf(id, sizeof id, "%c%03d", prefix, k);
  return id;
}

}  // namespace

int generate_mix(const MixGenerateOptions& o) {
  if (o.ledgers.empty() && o.designed > 0)
    throw UsageError("--mix-generate needs at least one --mix-ledger DIR/evaluations.csv");
  std::string csv = "id,source,fsm\n";
  nlohmann::json provenance{{"format", "automode-studio-bench-mix/1"},
                            {"version", kAutomodeVersion},
                            {"made_by", "automode bench --mix-generate (tools/make_bench_mix.sh)"}};
  // the uniform sampler of Chocolate's first iteration, on its own stream: `design --method
  // chocolate --seed S` draws these same PFSMs first (duplicates kept, as the design keeps them)
  const ParameterSpace space = ParameterSpace::pfsm();
  RandomStream rng(o.seed, StreamKind::Design, 1);
  std::set<std::string> taken;
  for (int k = 1; k <= o.sampled; ++k) {
    const std::string fsm = space.to_fsm_string(space.sample_uniform(rng));
    taken.insert(fsm);
    csv += numbered('S', k) + ",sampled," + csv_field(fsm) + "\n";
  }
  provenance["sampled"] = {{"count", o.sampled},
                           {"ids", numbered('S', 1) + ".." + numbered('S', o.sampled)},
                           {"seed", o.seed},
                           {"sampler", "ParameterSpace::pfsm().sample_uniform on RandomStream(seed, Design, 1): the first "
                                       "candidates of `automode design --method chocolate --seed <seed>`"}};
  provenance["designed"] = nlohmann::json::array();
  const int ledgers = std::max<int>(1, static_cast<int>(o.ledgers.size()));
  const int per_ledger = o.designed / ledgers;
  int next = 1;
  for (size_t l = 0; l < o.ledgers.size(); ++l) {
    const int quota = per_ledger + (l == 0 ? o.designed % ledgers : 0);
    const auto candidates = read_ledger(o.ledgers[l]);
    const nlohmann::json settings = design_settings(o.ledgers[l]);
    const std::string task = json_value_or(settings, "task", "?");
    int count = 0, lowest = 0, highest = 0;
    const int first_id = next;
    for (const auto& c : candidates) {
      if (count == quota) break;
      if (!taken.insert(c.design).second) continue;  // distinct over the whole sample
      if (count++ == 0) highest = c.last_iteration;
      lowest = c.last_iteration;
      csv += numbered('D', next++) + ",designed " + task + " iteration " + std::to_string(c.last_iteration) + "," +
             csv_field(c.design) + "\n";
    }
    if (count < quota)
      throw UsageError(o.ledgers[l] + ": only " + std::to_string(count) + " distinct candidates, " +
                       std::to_string(quota) + " wanted");
    provenance["designed"].push_back({{"design", settings},
                                      {"count", count},
                                      {"ids", numbered('D', first_id) + ".." + numbered('D', next - 1)},
                                      {"last_iterations", {lowest, highest}},
                                      {"rule", "distinct race candidates by the last iteration they ran in, latest "
                                               "first, then by candidate id"}});
  }
  make_directory(o.out_dir);
  write_file_atomically((std::filesystem::path(o.out_dir) / kMixFile).string(), csv);
  write_file_atomically((std::filesystem::path(o.out_dir) / kMixProvenance).string(), provenance.dump(2) + "\n");
  std::cout << "wrote " << o.out_dir << "/" << kMixFile << " (" << o.sampled << " sampled, " << o.designed
            << " designed) and " << kMixProvenance << "\n";
  return kExitOk;
}

}  // namespace automode::cli
