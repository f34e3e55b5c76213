#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "experiments/design/design_job.h"
#include "core/util/number_format.h"
#include "core/version.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "headless/design_progress.h"
#include "headless/design_cli.h"
#include "simulation/evaluation.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

namespace automode::cli {

namespace {

std::string default_out(const DesignArgs& a) {
  std::string task = a.task;
  for (char& c : task)
    if (c == '/' || c == '.') c = '_';
  return "design-" + a.method + "-" + task + "-s" + std::to_string(a.seed);
}

}  // namespace

DesignJob open_design_job(const DesignArgs& a) {
  Expected<DesignJob> job = Error{""};
  if (!a.resume.empty()) {
    if (!a.method.empty() || !a.task.empty() || a.budget)
      throw UsageError("--resume reads every setting from " + a.resume + ": give only --jobs (and --mpi)");
    job = DesignJob::resume(a.resume);
  } else {
    if (a.method.empty() || a.task.empty() || a.budget <= 0)
      throw UsageError("expected --method, --task and --budget (or --resume DIR)");
    DesignSettings s;
    s.method = a.method;
    s.task_name = a.task;
    auto text = find_task_text(a.task);
    if (!text) throw UsageError(text.error().message);
    auto task = parse_task_json(*text, a.task);
    if (!task) throw UsageError(task.error().message);
    s.task_text = *text;
    s.budget = a.budget;
    s.seed = a.seed;
    s.version = kAutomodeVersion;
    s.min_survival = a.min_survival;
    s.post_selection = a.post_selection;
    s.elitist = a.elitist;
    s.uniform_mutation = a.uniform_mutation;
    job = DesignJob::create(a.out.empty() ? default_out(a) : a.out, s);
  }
  if (!job) throw UsageError(job.error().message);
  return std::move(*job);
}

int run_design_job(DesignJob& job, int jobs, bool quiet, RunEvaluator* evaluator_override) {
  const DesignSettings& s = job.settings();
  auto task = parse_task_json(s.task_text, job.dir() + "/settings.json task_file");
  if (!task) throw UsageError(task.error().message);
  if (job.finished()) {
    std::cout << job.dir() << ": the design is finished (design.json)\n";
    return kExitOk;
  }
  const World world(*task);
  ThreadedRunEvaluator threads(world, jobs > 0 ? jobs : default_jobs());
  DesignProgressDisplay display(s.method + " " + task->id, task->objective.direction,
                                s.method == "evostick");
  RunEvaluator& evaluator = evaluator_override ? *evaluator_override : threads;
  const auto start = std::chrono::steady_clock::now();
  auto result = job.run(evaluator, quiet ? std::function<void(const DesignProgress&)>()
                                         : [&](const DesignProgress& p) { display.update(p); });
  if (!quiet) display.finish();
  if (!result) throw UsageError(result.error().message);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double score = score_of_cost(result->best_mean_cost, task->objective.direction);
  std::cout << "design " << job.dir() << ": " << s.method << " on " << task->id << ", budget " << s.budget << ", "
            << result->runs_used << " simulations (" << job.replayed() << " replayed from the ledger), seed " << s.seed
            << "\n";
  std::cout << "best (mean score " << format_shortest(score) << " over " << result->best_instances
            << " instances): " << result->best << "\n";
  const double sim_s = job.simulated_ms() / 1000.0;
  std::printf("wall %.1f s; simulation %.1f s of thread time; optimiser %.3f s = %.3f %% of the time in runs; %s\n", wall,
              sim_s, job.optimiser_seconds(), job.run_seconds() > 0 ? 100 * job.optimiser_seconds() / job.run_seconds() : 0.0,
              (job.dir() + "/design.json").c_str());
  return kExitOk;
}

void register_design(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("design", "design control software automatically: Vanilla, Chocolate or EvoStick");
  auto a = std::make_shared<DesignArgs>();
  c->add_option("--method", a->method, "vanilla, chocolate or evostick")->check(CLI::IsMember({"vanilla", "chocolate", "evostick"}));
  c->add_option("--task", a->task, "task id or task file");
  c->add_option("--budget", a->budget, "simulations to spend (the paper: 200000)")->check(CLI::Range(1L, 100000000L));
  c->add_option("--seed", a->seed, "master seed of the design")->check(CLI::Range(1ULL, (1ULL << 31) - 1));
  c->add_option("--jobs", a->jobs, "worker threads (default: one per core)")->check(CLI::Range(1, 1024));
  c->add_option("--out", a->out, "output directory (must not exist; default design-METHOD-TASK-sSEED)");
  c->add_option("--resume", a->resume, "finish an interrupted design in this directory (all settings are read back)");
  c->add_flag("--mpi", a->mpi, "distribute the runs over MPI ranks (launch with mpirun): rank 0 optimises and simulates on a second thread, every rank runs one simulation at a time (--jobs is not used); docs/cluster.md");
  c->add_option("--min-survival", a->min_survival, "race survivors (default: Vanilla 1, Chocolate floor(2 + log2 d))");
  c->add_flag("--post-selection", a->post_selection, "Chocolate: race the elites of all iterations at the end (irace 4.x)");
  c->add_flag("--elitist", a->elitist, "Chocolate: elitist racing of irace >= 2 (elites keep their runs, are protected)");
  c->add_flag("--uniform-mutation", a->uniform_mutation, "EvoStick: U(-1, 1) mutation as the reference code");
  c->add_flag("--quiet", a->quiet, "no progress display");
  c->callback([&action, a] {
    action = [a] {
      if (a->mpi) return run_design_mpi(*a);
      DesignJob job = open_design_job(*a);
      return run_design_job(job, a->jobs, a->quiet, nullptr);
    };
  });
}

}  // namespace automode::cli
