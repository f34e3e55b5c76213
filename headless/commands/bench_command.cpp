#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "headless/cli_error.h"
#include "headless/command.h"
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

}  // namespace

void register_bench(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("bench", "benchmark evaluations: ms per evaluation, real-time factor, contact accuracy");
  auto o = std::make_shared<BenchOptions>();
  auto design = std::make_shared<DesignInput>();
  c->add_option("--task", o->task, "one task (default: the seven tasks of the paper and Vanilla)");
  add_design_options(c, *design);
  c->add_option("--runs", o->runs, "runs per task (seeds 1..N)")->check(CLI::Range(1, 100000));
  c->add_option("--jobs", o->jobs, "worker threads (default 1, for clean per-run timings)")->check(CLI::Range(1, 1024));
  c->add_flag("--json", o->json, "print JSON");
  c->add_flag("--penetration", o->penetration,
              "the contact-accuracy benchmark of robot-model.md §11: 100 seeds in SCA, exploration and dense attraction");
  c->callback([&action, o, design] {
    action = [o, design] {
      nlohmann::json out{{"version", AUTOMODE_VERSION},
                         {"jobs", o->jobs},
                         {"physics", physics_settings_json(SimulationOptions{})},
                         {"tasks", nlohmann::json::array()}};
      std::vector<BenchRow> rows;
      if (o->penetration) {
        const TaskDefinition sca = load_task("sca");
        for (const char* fsm : {"--nstates 1 --s0 0 --rwm0 50", "--nstates 1 --s0 4 --att0 5"}) {
          DesignInput in;
          in.fsm = fsm;
          rows.push_back(bench_one(sca, load_design(in), o->runs == 20 ? 100 : o->runs, o->jobs, 1));
        }
      } else {
        LoadedDesign d = load_design(*design, kF4Fsm);
        std::vector<std::string> names;
        if (!o->task.empty()) names.push_back(o->task);
        else names = {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging"};
        for (const auto& name : names) rows.push_back(bench_one(load_task(name), d, o->runs, o->jobs, 1));
      }
      for (const auto& r : rows) out["tasks"].push_back(row_json(r));
      if (o->json) {
        std::cout << out.dump(2) << "\n";
      } else {
        for (const auto& r : rows) print_row(r);
      }
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
