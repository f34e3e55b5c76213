#include <iostream>
#include <memory>

#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"
#include "simulation/pseudo_reality.h"

namespace automode::cli {

void register_evaluate(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("evaluate", "run a design on a task for N seeds and print the scores");
  auto design = std::make_shared<DesignInput>();
  auto req = std::make_shared<EvaluationRequest>();
  c->add_option("--task", req->task_name, "task id (sca lcn cfa spc aac aggregation foraging smoke) or task file (default with --design: the design's task)");
  add_design_options(c, *design);
  c->add_option("--runs", req->runs, "number of runs (seeds S, S+1, …)")->check(CLI::Range(1, 1000000));
  c->add_option("--seed", req->seed, "first seed")->check(CLI::Range(1ULL, (1ULL << 31) - 1));
  c->add_option("--jobs", req->jobs, "worker threads (default: one per core)")->check(CLI::Range(1, 1024));
  c->add_option("--format", req->format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
  c->add_option("--environment", req->environment,
                "simulation (the design model) or pseudo-reality (the perturbed model of docs/pseudo-reality.md)")
      ->check(CLI::IsMember({"simulation", "pseudo-reality"}));
  c->add_option("--profile", req->profile, "pseudo-reality profile file (default: the built-in profile)");
  c->callback([&action, design, req] {
    action = [design, req] {
      auto design_task = task_of_design_file(design->design_file);
      if (req->task_name.empty() && !design_task) throw UsageError("--task is required (or --design DIR/design.json)");
      const TaskDefinition task = req->task_name.empty() ? *design_task : load_task(req->task_name);
      LoadedDesign d = load_design(*design);
      for (const auto& w : d.warnings) std::cerr << "warning: " << w << "\n";
      const World world(task);
      SimulationOptions options;
      std::string profile_json;
      if (req->environment == "pseudo-reality") {
        auto profile = load_pseudo_reality_profile(req->profile.empty() ? "default" : req->profile);
        if (!profile) throw UsageError(profile.error().message);
        auto o = pseudo_reality_options(*profile, task);
        if (!o) throw UsageError(o.error().message);
        options = std::move(*o);
        profile_json = pseudo_reality_profile_json(*profile);
      } else if (!req->profile.empty()) {
        throw UsageError("--profile " + req->profile + ": a profile is only used with --environment pseudo-reality");
      }
      auto results = run_seeds(world, d.design, req->seed, req->runs, req->jobs, true,
                               "evaluate " + task.id + (req->environment == "simulation" ? "" : " in " + req->environment),
                               options);
      std::cout << format_evaluation(task, d.text, req->seed, results, req->format, req->environment, profile_json);
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
