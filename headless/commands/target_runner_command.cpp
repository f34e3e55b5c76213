#include <filesystem>
#include <iostream>
#include <memory>

#include "core/design/parameter_space.h"
#include "headless/atomic_file.h"
#include "tasks/task_catalog.h"

#include "core/util/number_format.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "simulation/evaluation.h"

namespace automode::cli {

namespace {

// the irace scenario of a design by real irace: parameters, one instance (the task), the runner
void write_scenario(const std::string& dir, const std::string& task_name, long budget, uint64_t seed) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) throw UsageError(dir + ": already exists: choose another -o");
  auto text = find_task_text(task_name);
  if (!text) throw UsageError(text.error().message);
  if (!std::filesystem::create_directories(dir, ec)) throw UsageError(dir + ": cannot create: " + ec.message());
  const std::string abs = std::filesystem::absolute(dir).string();
  const std::string binary = std::filesystem::canonical("/proc/self/exe").string();
  write_file_atomically(abs + "/task.json", *text);
  write_file_atomically(abs + "/parameters.txt", ParameterSpace::pfsm().irace_parameters_file());
  write_file_atomically(abs + "/instances.txt", "task.json\n");
  write_file_atomically(abs + "/target-runner",
                        "#!/bin/sh\n# irace calls: CONFIG_ID INSTANCE_ID SEED INSTANCE [BOUND] switches…; prints the cost\n"
                        "exec \"" + binary + "\" irace target-runner \"$@\" 2>>\"" + abs + "/target-runner.log\"\n");
  std::filesystem::permissions(abs + "/target-runner", std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                                           std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                                                           std::filesystem::perms::others_exec);
  write_file_atomically(abs + "/scenario.txt",
                        "## irace scenario for the AutoMoDe Studio engine: a Chocolate design by real irace\n"
                        "parameterFile = \"" + abs + "/parameters.txt\"\n"
                        "trainInstancesDir = \"" + abs + "\"\n"
                        "trainInstancesFile = \"" + abs + "/instances.txt\"\n"
                        "targetRunner = \"" + abs + "/target-runner\"\n"
                        "execDir = \"" + abs + "\"\n"
                        "maxExperiments = " + std::to_string(budget) + "\n"
                        "digits = 2\n"
                        "seed = " + std::to_string(seed) + "\n"
                        "deterministic = 0\n");
}

}  // namespace

void register_target_runner(CLI::App& app, Action& action) {
  auto* irace = app.add_subcommand("irace", "run the studio's engine under real irace");
  irace->require_subcommand(1);

  auto parameters_out = std::make_shared<std::string>();
  auto* parameters = irace->add_subcommand("parameters", "write irace's parameter file of the PFSM space (modules-and-fsm.md §8)");
  parameters->add_option("-o,--output", *parameters_out, "file to write (default: standard output)");
  parameters->callback([&action, parameters_out] {
    action = [parameters_out] {
      const std::string text = ParameterSpace::pfsm().irace_parameters_file();
      if (parameters_out->empty()) std::cout << text;
      else write_file_atomically(*parameters_out, text);
      return kExitOk;
    };
  });

  struct ScenarioArgs {
    std::string task, out;
    long budget = 0;
    uint64_t seed = 1;
  };
  auto sc = std::make_shared<ScenarioArgs>();
  auto* scenario = irace->add_subcommand("scenario", "write a ready irace scenario: scenario.txt, parameters, instances, target-runner");
  scenario->add_option("--task", sc->task, "task id or task file")->required();
  scenario->add_option("--budget", sc->budget, "irace's maxExperiments")->required()->check(CLI::Range(1L, 100000000L));
  scenario->add_option("--seed", sc->seed, "irace's seed");
  scenario->add_option("-o,--output", sc->out, "directory to create")->required();
  scenario->callback([&action, sc] {
    action = [sc] {
      write_scenario(sc->out, sc->task, sc->budget, sc->seed);
      std::cout << "wrote " << sc->out << "/scenario.txt; run: cd " << sc->out << " && irace --scenario scenario.txt\n";
      return kExitOk;
    };
  });

  auto* c = irace->add_subcommand(
      "target-runner",
      "irace's targetRunner: CONFIG_ID INSTANCE_ID SEED INSTANCE [BOUND] followed by the candidate's FSM tokens; prints the cost");
  struct Args {
    std::string config_id, instance_id, instance;
    uint64_t seed = 1;
    double bound = 0;
    DesignInput design;
  };
  auto a = std::make_shared<Args>();
  c->add_option("CONFIG_ID", a->config_id, "irace configuration id (echoed nowhere; accepted for irace)")->required();
  c->add_option("INSTANCE_ID", a->instance_id, "irace instance id")->required();
  c->add_option("SEED", a->seed, "run seed")->required()->check(CLI::Range(1ULL, (1ULL << 31) - 1));
  c->add_option("INSTANCE", a->instance, "task id or task file")->required();
  c->add_option("BOUND", a->bound, "irace's time bound (ignored: runs are not capped)");
  add_design_options(c, a->design);
  c->callback([&action, a] {
    action = [a] {
      const TaskDefinition task = load_task(a->instance);
      LoadedDesign d = load_design(a->design);
      const World world(task);
      auto r = evaluate_run(world, d.design, a->seed);
      if (!r) throw UsageError(task.id + ": " + r.error().message);
      // irace minimises the cost
      const double cost = cost_of_score(r->score, task.objective.direction);
      std::cout << format_shortest(cost) << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
