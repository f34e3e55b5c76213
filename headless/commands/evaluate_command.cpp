#include <iostream>
#include <memory>

#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"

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
  c->callback([&action, design, req] {
    action = [design, req] {
      auto design_task = task_of_design_file(design->design_file);
      if (req->task_name.empty() && !design_task) throw UsageError("--task is required (or --design DIR/design.json)");
      const TaskDefinition task = req->task_name.empty() ? *design_task : load_task(req->task_name);
      LoadedDesign d = load_design(*design);
      for (const auto& w : d.warnings) std::cerr << "warning: " << w << "\n";
      const World world(task);
      auto results = run_seeds(world, d.design, req->seed, req->runs, req->jobs, true, "evaluate " + task.id);
      std::cout << format_evaluation(task, d.text, req->seed, results, req->format);
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
