// automode fidelity --reference FILE.csv: runs the reference's (task, FSM) pairs here on as many
// seeds (1…N) and compares the distributions (issue 13). The scatter plots are drawn by
// headless/drawing/ (Qt painters, or nothing in the engine build).
#include <filesystem>
#include <iostream>
#include <memory>

#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/drawing/report_drawing.h"
#include "headless/evaluation_report.h"
#include "headless/fidelity_report.h"
#include "simulation/world.h"

namespace automode::cli {

namespace {

struct FidelityArgs {
  ReferenceInput input;
  std::string out_dir;
  std::string reference_label = "reference";
  double tolerance = 0.15;
  int jobs = 0;
};

void write_outputs(const FidelityRun& run, const FidelityArgs& args) {
  namespace fs = std::filesystem;
  make_directory(args.out_dir);
  auto path = [&](const std::string& file) { return (fs::path(args.out_dir) / file).string(); };
  write_file_atomically(path("pairs.csv"), fidelity_pairs_csv(run));
  write_file_atomically(path("tasks.csv"), fidelity_tasks_csv(run));
  write_file_atomically(path("runs.csv"), fidelity_runs_csv(run));
  write_fidelity_scatters(run, args.out_dir, args.reference_label);
  if (const std::string why = drawing_unavailable(); !why.empty()) std::cerr << "automode: fidelity: no scatter plots: " << why << "\n";
  // last, so a complete fidelity.json means a complete directory
  write_file_atomically(path("fidelity.json"), fidelity_json(run));
}

int fidelity(const FidelityArgs& args) {
  const ReferenceSet reference = read_reference(args.input);
  std::vector<std::unique_ptr<World>> worlds;
  for (const ReferenceTask& t : reference.tasks) worlds.push_back(std::make_unique<World>(t.definition));
  FidelityRun run;
  run.reference = &reference;
  run.input = &args.input;
  run.jobs = args.jobs;
  std::vector<FidelityPairInput> inputs;
  for (size_t i = 0; i < reference.pairs.size(); ++i) {
    const ReferencePair& pair = reference.pairs[i];
    const ReferenceTask& task = reference.tasks[pair.task];
    const std::string label = "fidelity " + task.name + " " + pair.id + " (" + std::to_string(i + 1) + "/" +
                              std::to_string(reference.pairs.size()) + ")";
    // seeds 1…N: the streams differ from the reference's, so only the count matters
    auto results = run_seeds(*worlds[pair.task], pair.design, 1, static_cast<int>(pair.scores.size()), args.jobs, true, label);
    std::vector<double> here;
    for (const EvaluationResult& r : results) here.push_back(r.score);
    inputs.push_back({task.name, pair.id, pair.fsm, pair.scores, here});
    run.here.push_back(std::move(here));
  }
  run.analysis = analyze_fidelity(inputs, args.tolerance);
  std::cout << fidelity_table(run);
  if (!args.out_dir.empty()) {
    write_outputs(run, args);
    std::cout << "written: " << args.out_dir << " (pairs.csv, tasks.csv, runs.csv, fidelity.json, scatter-*.svg/png)\n";
  }
  return kExitOk;
}

}  // namespace

void register_fidelity(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("fidelity",
                               "run another simulator's (or robots') (task, FSM) pairs here and compare the medians");
  auto args = std::make_shared<FidelityArgs>();
  c->add_option("--reference", args->input.reference,
                "CSV of task,fsm,seed,score (or task,id,seed,score with --fsm-list)")
      ->required();
  c->add_option("--fsm-list", args->input.fsm_list, "CSV of id,fsm naming the reference's FSM ids");
  c->add_option("--task-file", args->input.task_files,
                "ID=PATH: run the reference's task ID on this task file or built-in id (repeatable); "
                "other task names are built-in ids, case-insensitive");
  c->add_option("--only-task", args->input.only_tasks, "compare only this reference task (repeatable)");
  c->add_option("--tolerance", args->tolerance, "a pair is within when |here − ref| ≤ tolerance·|ref| (default 0.15)")
      ->check(CLI::Range(0.0, 10.0));
  c->add_option("--reference-name", args->reference_label, "names the reference on the plots (default \"reference\")");
  c->add_option("--jobs", args->jobs, "worker threads (default: one per core)")->check(CLI::Range(1, 1024));
  c->add_option("--out", args->out_dir, "directory for pairs.csv, tasks.csv, runs.csv, fidelity.json and the scatter plots");
  c->callback([&action, args] { action = [args] { return fidelity(*args); }; });
}

}  // namespace automode::cli
