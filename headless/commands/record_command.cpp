#include <iostream>
#include <memory>
#include <sstream>

#include "core/util/number_format.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "simulation/evaluation.h"

namespace automode::cli {

namespace {
// t in seconds as tick / ticks-per-second, so that 0.3 prints as "0.3"
std::string tick_time(int tick, double tick_s) {
  const double per_second = 1.0 / tick_s;
  if (per_second == std::floor(per_second)) return format_shortest(tick / per_second);
  return format_shortest(tick * tick_s);
}
}  // namespace

void register_record(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("record", "run one seed and write the poses of every tick as CSV (t,robot,x,y,theta,state)");
  auto design = std::make_shared<DesignInput>();
  auto task_name = std::make_shared<std::string>();
  auto seed = std::make_shared<uint64_t>(1);
  auto output = std::make_shared<std::string>();
  c->add_option("--task", *task_name, "task id or task file")->required();
  add_design_options(c, *design);
  c->add_option("--seed", *seed, "run seed")->check(CLI::Range(1ULL, (1ULL << 31) - 1));
  c->add_option("-o,--output", *output, "CSV file to write")->required();
  c->callback([&action, design, task_name, seed, output] {
    action = [design, task_name, seed, output] {
      const TaskDefinition task = load_task(*task_name);
      LoadedDesign d = load_design(*design);
      const World world(task);
      std::string csv = "t,robot,x,y,theta,state\n";
      csv.reserve(static_cast<size_t>(task.ticks()) * task.robot_count * 64);
      auto result = evaluate_run(world, d.design, *seed, {}, [&](const Simulation& s) {
        const std::string t = tick_time(s.tick(), task.tick_s);
        for (size_t r = 0; r < s.poses().size(); ++r) {
          const Pose& p = s.poses()[r];
          csv += t + "," + std::to_string(r + 1) + "," + format_shortest(p.x) + "," + format_shortest(p.y) + "," +
                 format_shortest(p.theta) + "," + std::to_string(s.states()[r]) + "\n";
        }
      });
      if (!result) throw UsageError(task.id + ": " + result.error().message);
      write_file_atomically(*output, csv);
      std::cout << "wrote " << *output << ": " << result->ticks << " ticks x " << task.robot_count << " robots, task "
                << task.id << ", seed " << *seed << ", score " << format_shortest(result->score) << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
