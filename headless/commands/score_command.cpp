#include <iostream>
#include <memory>

#include "core/util/number_format.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "tasks/trajectory_log.h"

namespace automode::cli {

void register_score(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("score", "score a recorded run or a tracking log (t,robot,x,y,theta) with the task's objective");
  auto task_name = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  c->add_option("--task", *task_name, "task id or task file")->required();
  c->add_option("--trajectory", *file, "CSV pose log")->required();
  c->callback([&action, task_name, file] {
    action = [task_name, file] {
      const TaskDefinition task = load_task(*task_name);
      auto poses = read_pose_log(read_file(*file), *file, task);
      if (!poses) throw UsageError(poses.error().message);
      const ObjectiveResult r = score_poses(task, *poses);
      std::string flags;
      for (const auto& f : r.flags) flags += " " + f;
      std::cout << "task " << task.id << ", " << poses->ticks.size() << " ticks, " << poses->interpolated_samples
                << " interpolated samples" << (flags.empty() ? "" : ", flags:" + flags) << "\n";
      std::cout << format_shortest(r.value) << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
