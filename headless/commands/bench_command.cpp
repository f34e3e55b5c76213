#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/version.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/commands/bench_mix.h"
#include "headless/commands/bench_scores.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"
#include "simulation/simulation_options.h"
#include "tasks/task_catalog.h"

namespace automode::cli {

namespace {

struct BenchOptions {
  std::string task;
  int runs = 20;
  int jobs = 1;
  bool json = false;
  bool penetration = false;
  bool mix = false;
  bool scores = false;
};

struct BenchRow {
  std::string task;
  std::string fsm;
  int runs = 0;
  double ms_median = 0, ms_min = 0, ms_max = 0;
  double real_time_factor = 0;
  double evaluations_per_second = 0;
  double box2d_tick_fraction = 0;
  PenetrationStats pen;  ///< maxima and worst p99 over the runs
};

BenchRow bench_one(const TaskDefinition& task, const LoadedDesign& d, int runs, int jobs, uint64_t first_seed) {
  const World world(task);
  const auto start = std::chrono::steady_clock::now();
  auto results = run_seeds(world, d.design, first_seed, runs, jobs, true, "bench " + task.id);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BenchRow row;
  row.task = task.id;
  row.fsm = d.text;
  row.runs = runs;
  std::vector<double> ms;
  long box2d = 0, ticks = 0;
  for (const auto& r : results) {
    ms.push_back(r.cpu_ms);
    box2d += r.box2d_steps;
    ticks += r.ticks;
    const PenetrationStats& p = r.penetration;
    row.pen.max_robot_robot = std::max(row.pen.max_robot_robot, p.max_robot_robot);
    row.pen.max_robot_static = std::max(row.pen.max_robot_static, p.max_robot_static);
    row.pen.p99_robot_robot = std::max(row.pen.p99_robot_robot, p.p99_robot_robot);
    row.pen.p99_robot_static = std::max(row.pen.p99_robot_static, p.p99_robot_static);
    row.pen.ticks_above_robot_robot += p.ticks_above_robot_robot;
    row.pen.ticks_above_robot_static += p.ticks_above_robot_static;
    row.pen.contact_ticks_robot_robot += p.contact_ticks_robot_robot;
    row.pen.contact_ticks_robot_static += p.contact_ticks_robot_static;
  }
  row.ms_median = median_of(ms);
  row.ms_min = *std::min_element(ms.begin(), ms.end());
  row.ms_max = *std::max_element(ms.begin(), ms.end());
  row.real_time_factor = task.duration_s * 1000.0 / row.ms_median;
  row.evaluations_per_second = runs / wall;
  row.box2d_tick_fraction = ticks ? static_cast<double>(box2d) / ticks : 0;
  return row;
}

nlohmann::json penetration_json(const PenetrationStats& p) {
  return {{"max_robot_robot_mm", p.max_robot_robot * 1000},
          {"max_robot_static_mm", p.max_robot_static * 1000},
          {"p99_robot_robot_mm", p.p99_robot_robot * 1000},
          {"p99_robot_static_mm", p.p99_robot_static * 1000},
          {"ticks_above_robot_robot_bound", p.ticks_above_robot_robot},
          {"ticks_above_robot_static_bound", p.ticks_above_robot_static},
          {"contact_ticks_robot_robot", p.contact_ticks_robot_robot},
          {"contact_ticks_robot_static", p.contact_ticks_robot_static},
          {"bound_mm", {{"robot_robot", kRobotRobotBound * 1000}, {"robot_static", kRobotStaticBound * 1000}}},
          {"bound_met", p.max_robot_robot <= kRobotRobotBound && p.max_robot_static <= kRobotStaticBound}};
}

nlohmann::json row_json(const BenchRow& r) {
  return {{"task", r.task},
          {"fsm", r.fsm},
          {"runs", r.runs},
          {"ms_per_evaluation", {{"median", r.ms_median}, {"min", r.ms_min}, {"max", r.ms_max}}},
          {"real_time_factor", r.real_time_factor},
          {"evaluations_per_second", r.evaluations_per_second},
          {"box2d_tick_fraction", r.box2d_tick_fraction},
          {"penetration", penetration_json(r.pen)}};
}

void print_row(const BenchRow& r) {
  std::printf("%-12s %5d runs  ms/eval median %7.2f (min %6.2f, max %6.2f)  RTF %7.0f  %7.1f eval/s  "
              "pen max rr %.2f mm, rs %.2f mm  box2d ticks %.1f%%\n",
              r.task.c_str(), r.runs, r.ms_median, r.ms_min, r.ms_max, r.real_time_factor, r.evaluations_per_second,
              r.pen.max_robot_robot * 1000, r.pen.max_robot_static * 1000, r.box2d_tick_fraction * 100);
}

std::vector<std::string> bench_tasks(const std::string& task) {
  if (!task.empty()) return {task};
  return {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging"};
}

int run_bench(const BenchOptions& o, const DesignInput& design, int runs) {
  nlohmann::json out{{"version", kAutomodeVersion},
                     {"jobs", o.jobs},
                     {"physics", physics_settings_json(SimulationOptions{})},
                     {"tasks", nlohmann::json::array()}};
  std::vector<BenchRow> rows;
  if (o.penetration) {
    const TaskDefinition sca = load_task("sca");
    for (const char* fsm : {"--nstates 1 --s0 0 --rwm0 50", "--nstates 1 --s0 4 --att0 5"}) {
      DesignInput in;
      in.fsm = fsm;
      rows.push_back(bench_one(sca, load_design(in), runs, o.jobs, 1));
    }
  } else {
    LoadedDesign d = load_design(design, kF4Fsm);
    for (const auto& name : bench_tasks(o.task)) rows.push_back(bench_one(load_task(name), d, runs, o.jobs, 1));
  }
  for (const auto& r : rows) out["tasks"].push_back(row_json(r));
  if (o.json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const auto& r : rows) print_row(r);
  }
  return kExitOk;
}

bool has_design(const DesignInput& d) {
  return !d.design_file.empty() || !d.fsm.empty() || !d.fsm_file.empty() || !d.weights.empty() ||
         !d.weights_file.empty() || !d.controller.empty();
}

}  // namespace

void register_bench(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("bench",
                               "benchmark evaluations: ms per evaluation, real-time factor, contact accuracy, "
                               "throughput on design work (--mix), score distributions (--scores, --compare)");
  auto o = std::make_shared<BenchOptions>();
  auto design = std::make_shared<DesignInput>();
  auto scores = std::make_shared<ScoresOptions>();
  auto compare = std::make_shared<CompareOptions>();
  auto generate = std::make_shared<MixGenerateOptions>();
  auto compare_files = std::make_shared<std::vector<std::string>>();
  c->add_option("--task", o->task, "one task (default: the seven tasks of the paper and Vanilla)");
  add_design_options(c, *design);
  auto* runs = c->add_option("--runs", o->runs,
                             "runs per task: seeds 1..N (default 20; --penetration 100; --mix 400, run k being PFSM k "
                             "mod 400 on seed 1 + k div 400; --scores 100 per FSM)")
                   ->check(CLI::Range(1, 100000));
  c->add_option("--jobs", o->jobs, "worker threads (default 1, for clean per-run timings)")->check(CLI::Range(1, 1024));
  c->add_flag("--json", o->json, "print JSON");
  auto* penetration = c->add_flag("--penetration", o->penetration,
              "the contact-accuracy benchmark of robot-model.md §11: 100 seeds in SCA, exploration and dense attraction");
  auto* mix = c->add_flag("--mix", o->mix,
                          "throughput on the PFSMs a design evaluates (resources/bench/mix.csv: 200 uniform samples, "
                          "200 late Chocolate candidates): evaluations per second per core, ms/eval");
  auto* score_flag = c->add_flag("--scores", o->scores,
                                 "per-run scores of the FSM suite on each task, as CSV task,fsm_id,seed,score (seeds 1..runs)");
  c->add_option("--fsm-list", scores->fsm_list, "--scores: an id,source,fsm CSV (default: resources/bench/scores-suite.csv)")
      ->check(CLI::ExistingFile);
  c->add_option("--out", scores->out, "--scores: the CSV to write (atomically, with OUT.json beside it; default: stdout)");
  auto* compare_opt = c->add_option("--compare", *compare_files,
                                    "BEFORE.csv AFTER.csv: per task and FSM the medians, their change and the Mann-Whitney "
                                    "p; exit 1 when a median moves more than the tolerance or p < alpha")
                          ->expected(2);
  c->add_option("--median-tolerance", compare->median_tolerance, "--compare: largest relative median change (default 0.02)")
      ->check(CLI::Range(0.0, 1.0));
  c->add_option("--alpha", compare->alpha, "--compare: a p-value below it fails (default 0.01)")->check(CLI::Range(0.0, 1.0));
  // regenerates resources/bench/mix.csv (tools/make_bench_mix.sh); not for everyday use
  auto* gen = c->add_option("--mix-generate", generate->out_dir, "write DIR/mix.csv and DIR/mix.json")->group("");
  c->add_option("--mix-seed", generate->seed, "sampler seed")->group("");
  c->add_option("--mix-ledger", generate->ledgers, "a Chocolate design's evaluations.csv")->group("");
  c->add_option("--mix-sampled", generate->sampled, "uniform samples")->group("")->check(CLI::Range(1, 100000));
  c->add_option("--mix-designed", generate->designed, "late-iteration candidates")->group("")->check(CLI::Range(0, 100000));
  for (const char* name : {"--fsm-list", "--out"}) c->get_option(name)->needs(score_flag);
  for (const char* name : {"--median-tolerance", "--alpha"}) c->get_option(name)->needs(compare_opt);
  for (const char* name : {"--mix-seed", "--mix-ledger", "--mix-sampled", "--mix-designed"}) c->get_option(name)->needs(gen);
  penetration->excludes(mix)->excludes(score_flag)->excludes(compare_opt)->excludes(gen);
  mix->excludes(score_flag)->excludes(compare_opt)->excludes(gen);
  score_flag->excludes(compare_opt)->excludes(gen);
  compare_opt->excludes(gen);
  c->callback([&action, o, design, scores, compare, generate, compare_files, runs] {
    const bool explicit_runs = runs->count() > 0;
    action = [o, design, scores, compare, generate, compare_files, explicit_runs] {
      if ((o->mix || o->scores || o->penetration || !compare_files->empty() || !generate->out_dir.empty()) &&
          has_design(*design))
        throw UsageError("bench: --fsm and the other design options go with the plain benchmark; "
                         "--penetration, --mix and --scores bring their own FSMs (--scores takes --fsm-list)");
      if (!generate->out_dir.empty()) return generate_mix(*generate);
      if (!compare_files->empty()) {
        compare->before = (*compare_files)[0];
        compare->after = (*compare_files)[1];
        compare->json = o->json;
        return compare_scores(*compare);
      }
      if (o->mix) return run_mix(bench_tasks(o->task), explicit_runs ? o->runs : kMixDefaultRuns, o->jobs, o->json);
      if (o->scores) {
        scores->tasks = bench_tasks(o->task);
        scores->runs = explicit_runs ? o->runs : kScoresDefaultRuns;
        scores->jobs = o->jobs;
        return run_scores(*scores);
      }
      return run_bench(*o, *design, explicit_runs ? o->runs : o->penetration ? 100 : 20);
    };
  });
}

}  // namespace automode::cli
