#include "experiments/design/design_job.h"

#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/design/chocolate.h"
#include "core/design/evostick.h"
#include "core/design/instance_list.h"
#include "experiments/design/run_ledger.h"
#include "core/design/vanilla.h"
#include "core/util/file_write.h"
#include "core/util/fnv1a.h"
#include "core/util/json_document.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"
#include "core/version.h"
#include "experiments/records/design_file.h"
#include "tasks/objectives/objective.h"
#include "tasks/task_file.h"

namespace automode {

namespace {

constexpr const char* kSettingsFormat = "automode-studio-design-settings/1";

nlohmann::json settings_json(const DesignSettings& s) {
  return {{"format", kSettingsFormat},
          {"method", s.method},
          {"task", s.task_name},
          {"task_file", parse_json_or_discarded(s.task_text)},
          {"budget", s.budget},
          {"seed", s.seed},
          {"version", s.version},
          {"options", {{"min_survival", s.min_survival}, {"post_selection", s.post_selection},
                       {"elitist", s.elitist}, {"uniform_mutation", s.uniform_mutation}}}};
}

// the start of the ledger's check chain: the settings, canonically, so a ledger resumed under
// edited settings is found at its first row
std::string chain_start(const DesignSettings& s) { return fnv1a64_hex(settings_json(s).dump()); }

// design.json's own check: over its content without it and the settings it was made under
// (tamper evidence, issue 14 F6). Not over the ledger's rows, which hold wall times: a resumed
// design's design.json stays byte-identical to an uninterrupted one's.
std::string design_check(nlohmann::json design, const DesignSettings& s) {
  design.erase("check");
  return fnv1a64_hex(design.dump() + "," + chain_start(s));
}

// one JSON object per line, flushed at once so the log is readable while the design runs
class LogWriter final : public DesignObserver {
 public:
  LogWriter(std::FILE* file, std::function<void(const DesignProgress&)> progress, long budget)
      : file_(file), progress_(std::move(progress)) {
    state_.budget = budget;
  }
  void write(const nlohmann::json& j) {
    const std::string line = j.dump() + "\n";
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
  }
  void on_iteration(int iteration, int candidates, long budget, int elites) override {
    write({{"event", "iteration"}, {"iteration", iteration}, {"candidates", candidates}, {"budget", budget}, {"elites", elites}});
    state_.iteration = iteration;
    state_.alive = candidates;
    report();
  }
  void on_race_step(const RaceStep& s) override {
    nlohmann::json j{{"event", "race_step"}, {"iteration", s.iteration}, {"task", s.task}, {"instance", s.instance},
                     {"seed", s.seed}, {"alive", s.alive_before}, {"tested", s.tested}, {"test", s.test},
                     {"eliminated", s.eliminated}, {"best", s.best}, {"best_mean_cost", s.best_mean_cost},
                     {"runs_used", s.runs_used}};
    j["statistic"] = std::isnan(s.statistic) ? nlohmann::json(nullptr) : nlohmann::json(s.statistic);
    j["p_value"] = std::isnan(s.p_value) ? nlohmann::json(nullptr) : nlohmann::json(s.p_value);
    write(j);
    state_.alive = s.alive_before - static_cast<int>(s.eliminated.size());
    state_.best_mean_cost = s.best_mean_cost;
    state_.has_best = true;
    report();
  }
  void on_race_end(int iteration, const RaceResult& r) override {
    write({{"event", "race_end"}, {"iteration", iteration}, {"runs_used", r.runs_used}, {"tasks", r.tasks},
           {"alive", r.ranking.size()}, {"elites", r.elites}, {"stop", r.stop_reason}});
  }
  void on_soft_restart(int iteration, int pairs) override {
    write({{"event", "soft_restart"}, {"iteration", iteration}, {"similar_pairs", pairs}});
  }
  void on_generation(const EvoStickGeneration& g) override {
    write({{"event", g.post_evaluation ? "post_evaluation" : "generation"}, {"generation", g.generation},
           {"best_fitness", g.best_fitness}, {"mean_fitness", g.mean_fitness}, {"best_index", g.best_index},
           {"runs_used", g.runs_used}});
    state_.iteration = g.generation;
    state_.best_mean_cost = -g.best_fitness;
    state_.has_best = true;
    report();
  }
  void set_runs(long runs) {
    state_.runs_done = runs;
    report();
  }

 private:
  void report() {
    if (progress_) progress_(state_);
  }
  std::FILE* file_;
  std::function<void(const DesignProgress&)> progress_;
  DesignProgress state_;
};

// counts every run, forwards to the ledger, and reports progress after each batch
class CountingEvaluator final : public RunEvaluator {
 public:
  CountingEvaluator(RunEvaluator& inner, LogWriter& log) : inner_(inner), log_(log) {}
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
    const auto start = std::chrono::steady_clock::now();
    auto out = inner_.run(batch, [&](size_t k, const RunOutcome& o) {
      log_.set_runs(++live_);
      if (on_done) on_done(k, o);
    });
    runs_ += static_cast<long>(batch.size());
    live_ = runs_;
    in_runs_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }
  long runs() const { return runs_; }
  double seconds_in_runs() const { return in_runs_s_; }

 private:
  RunEvaluator& inner_;
  LogWriter& log_;
  long runs_ = 0;
  long live_ = 0;  ///< runs finished, updated as they finish
  double in_runs_s_ = 0;
};

Expected<bool> ensure_task(const DesignSettings& s) {
  if (s.task_text.empty()) return Error{"the design has no task"};
  return true;
}

}  // namespace

Expected<bool> check_design_settings(const DesignSettings& s, int max_states, int max_edges) {
  if (s.method == "vanilla") {
    VanillaSettings v;
    v.budget = s.budget;
    if (s.budget < vanilla_minimum_budget(v))
      return Error{"budget " + std::to_string(s.budget) + " is below Vanilla's minimum of " +
                   std::to_string(vanilla_minimum_budget(v)) + " (two candidates raced on five instances)"};
  } else if (s.method == "chocolate") {
    ChocolateSettings c;
    c.budget = s.budget;
    c.elitist = s.elitist;
    if (s.min_survival > 0) c.min_survival = s.min_survival;
    const ParameterSpace space = ParameterSpace::pfsm(max_states, max_edges);
    const long minimum = chocolate_minimum_budget(c, space);
    if (s.budget < minimum)
      return Error{"budget " + std::to_string(s.budget) + " is below Chocolate's minimum of " + std::to_string(minimum) +
                   (s.elitist ? " (the elitist formula of design-methods.md §7.1)"
                              : " ((minSurvival + 1) · N_iter · (mu + 5·eachTest), design-methods.md §5.2)")};
  } else if (s.method == "evostick") {
    EvoStickSettings e;
    if (s.budget < evostick_minimum_budget(e))
      return Error{"budget " + std::to_string(s.budget) + " is below EvoStick's minimum of " +
                   std::to_string(evostick_minimum_budget(e)) + " (one generation of 100 × 10 runs plus the post-evaluation)"};
  } else {
    return Error{"unknown method \"" + s.method + "\": expected vanilla, chocolate or evostick"};
  }
  if (s.budget > 100000000) return Error{"budget " + std::to_string(s.budget) + ": expected at most 100 000 000 runs"};
  return true;
}

Expected<DesignJob> DesignJob::create(const std::string& dir, const DesignSettings& settings) {
  auto ok = check_design_settings(settings);
  if (!ok) return ok.error();
  auto task = ensure_task(settings);
  if (!task) return task.error();
  std::error_code ec;
  if (std::filesystem::exists(dir, ec))
    return Error{dir + ": already exists; resume it with --resume " + dir + " or choose another --out"};
  if (!std::filesystem::create_directories(dir, ec)) return Error{dir + ": cannot create: " + ec.message()};
  auto w = write_file_atomically(dir + "/settings.json", settings_json(settings).dump(2) + "\n");
  if (!w) return w.error();
  return DesignJob(dir, settings);
}

Expected<DesignJob> DesignJob::resume(const std::string& dir) {
  const std::string path = dir + "/settings.json";
  const auto text = read_text_file(path, path + ": cannot read: is " + dir + " a design directory?");
  if (!text) return text.error();
  const nlohmann::json j = parse_json_or_discarded(*text);
  if (j.is_discarded() || !j.is_object() || json_value_or(j, "format", "") != kSettingsFormat)
    return Error{path + ": corrupted settings: expected a JSON object of format " + std::string(kSettingsFormat)};
  DesignSettings s;
  try {
    s.method = j.at("method").get<std::string>();
    s.task_name = j.at("task").get<std::string>();
    s.task_text = j.at("task_file").dump();
    s.budget = j.at("budget").get<long>();
    s.seed = j.at("seed").get<uint64_t>();
    s.version = j.at("version").get<std::string>();
    const auto& o = j.at("options");
    s.min_survival = o.at("min_survival").get<int>();
    s.post_selection = o.at("post_selection").get<bool>();
    s.elitist = json_value_or(o, "elitist", false);
    s.uniform_mutation = o.at("uniform_mutation").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    return Error{path + ": corrupted settings: " + e.what()};
  }
  auto ok = check_design_settings(s);
  if (!ok) return Error{path + ": " + ok.error().message};
  if (s.version != kAutomodeVersion)
    return Error{path + ": the design was started by automode " + s.version + ", this is " + kAutomodeVersion +
                 ": resumed, it would mix the runs of two engines; resume it with automode " + s.version +
                 " or start the design again"};
  DesignJob job(dir, s);
  if (job.finished()) {
    // a finished design: design.json must be the one these settings led to
    const std::string result_path = dir + "/design.json";
    auto result_text = read_text_file(result_path);
    if (!result_text) return result_text.error();
    const nlohmann::json result = parse_json_or_discarded(*result_text);
    if (!result.is_object() || json_value_or(result, "check", "") != design_check(result, s))
      return Error{result_path + ": not the result of this directory's settings (edited, or copied from another "
                                 "design); delete it and resume to write it again from the ledger"};
  }
  return job;
}

bool DesignJob::finished() const {
  std::error_code ec;
  return std::filesystem::exists(dir_ + "/design.json", ec);
}

Expected<DesignResult> DesignJob::run(RunEvaluator& simulator, const std::function<void(const DesignProgress&)>& progress) {
  const DesignSettings& s = settings_;
  std::filesystem::path dir_path(dir_);
  if (dir_path.filename().empty()) dir_path = dir_path.parent_path();  // "runs/x/"
  const std::string design_id = dir_path.filename().string();
  auto ledger = LedgerEvaluator::open(dir_ + "/evaluations.csv", simulator, design_id, s.method, s.version, chain_start(s));
  if (!ledger) return ledger.error();
  // the log is regenerated from the start: the replay reproduces it line for line
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log_file(std::fopen((dir_ + "/log.jsonl").c_str(), "wb"), std::fclose);
  if (!log_file) return Error{dir_ + "/log.jsonl: cannot write: " + std::strerror(errno)};
  LogWriter log(log_file.get(), progress, s.budget);
  CountingEvaluator counter(**ledger, log);
  InstanceList instances(s.seed);
  const ParameterSpace space = ParameterSpace::pfsm();

  const auto start = std::chrono::steady_clock::now();
  DesignResult result;
  // a row the ledger cannot write (a full disk) stops the design at once, with every earlier
  // row on disk to resume from (issue 14 F10: it was reported only by design.json at the end)
  try {
    if (s.method == "vanilla") {
      VanillaSettings v;
      v.budget = s.budget;
      v.seed = s.seed;
      if (s.min_survival > 0) v.min_survival = s.min_survival;
      result = run_vanilla(v, space, instances, counter, &log);
    } else if (s.method == "chocolate") {
      ChocolateSettings c;
      c.budget = s.budget;
      c.seed = s.seed;
      if (s.min_survival > 0) c.min_survival = s.min_survival;
      c.post_selection = s.post_selection;
      c.elitist = s.elitist;
      result = run_chocolate(c, space, instances, counter, &log);
    } else {
      EvoStickSettings e;
      e.budget = s.budget;
      e.seed = s.seed;
      e.uniform_mutation = s.uniform_mutation;
      const EvoStickResult r = run_evostick(e, instances, counter, [&](const EvoStickGeneration& g) { log.on_generation(g); });
      result.best = weights_design(r.best);
      result.best_mean_cost = -r.best_post_fitness;
      result.best_instances = e.post_runs;
      result.runs_used = r.runs_used;
      result.iterations = r.generations;
      result.stop_reason = "generations";
    }
  } catch (const LedgerWriteError& e) {
    return Error{e.what()};
  }
  log_file.reset();
  // the optimiser's own time: everything but waiting for batches of runs
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  optimiser_seconds_ = total - counter.seconds_in_runs();
  run_seconds_ = counter.seconds_in_runs();
  replayed_ = (*ledger)->replayed();
  simulated_ms_ = (*ledger)->simulated_ms();

  // the task's direction turns the mean cost back into a mean score
  const Direction direction = task_json_direction(s.task_text);
  nlohmann::json best;
  if (result.best.rfind(kWeightsPrefix, 0) == 0) {
    std::istringstream in(result.best.substr(kWeightsPrefix.size()));
    std::vector<double> w;
    for (double x; in >> x;) w.push_back(x);
    best["weights"] = w;
  } else {
    best["fsm"] = result.best;
  }
  best["mean_cost"] = result.best_mean_cost;
  best["mean_score"] = score_of_cost(result.best_mean_cost, direction);
  best["instances"] = result.best_instances;
  nlohmann::json out = settings_json(s);
  out["format"] = kDesignFormat;
  out["simulations_used"] = counter.runs();
  out["iterations"] = result.iterations;
  out["stop_reason"] = result.stop_reason;
  out["best"] = best;
  out["direction"] = direction == Direction::Max ? "max" : "min";
  out["check"] = design_check(out, s);
  auto w = write_file_atomically(dir_ + "/design.json", out.dump(2) + "\n");
  if (!w) return w.error();
  return result;
}

}  // namespace automode
