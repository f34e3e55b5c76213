#include <iostream>
#include <memory>

#include "core/util/number_format.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "simulation/evaluation.h"

namespace automode::cli {

void register_target_runner(CLI::App& app, Action& action) {
  auto* irace = app.add_subcommand("irace", "run the studio's engine under real irace");
  irace->require_subcommand(1);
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
      // irace minimises: cost = −F for maximised objectives, F for minimised ones
      const double cost = task.objective.direction == Direction::Max ? -r->score : r->score;
      std::cout << format_shortest(cost) << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
