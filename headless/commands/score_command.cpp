#include <iostream>
#include <memory>

#include "core/util/number_format.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "tasks/tracking_import.h"

namespace automode::cli {

void register_score(CLI::App& app, Action& action) {
  auto* c = app.add_subcommand("score", "score a recorded run or a tracking log (t,robot,x,y,theta) with the task's objective");
  auto task_name = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  auto metadata = std::make_shared<std::string>();
  c->add_option("--task", *task_name, "task id or task file")->required();
  c->add_option("--trajectory", *file, "CSV pose log")->required();
  c->add_option("--metadata", *metadata,
                "tracking metadata JSON (task, method, design, run_index, date, optional camera-to-arena transform)");
  c->callback([&action, task_name, file, metadata] {
    action = [task_name, file, metadata] {
      const TaskDefinition task = load_task(*task_name);
      auto run = import_tracking_log(*file, *metadata, task);
      if (!run) throw UsageError(run.error().message);
      // a robot lost for longer than the spec interpolates: the run cannot be scored
      if (run->incomplete) throw UsageError(run->incomplete_reason + " (the run is incomplete)");
      std::string flags;
      for (const auto& f : run->flags) flags += " " + f;
      if (run->metadata)
        std::cout << "method " << run->metadata->method << ", design " << run->metadata->design << ", run "
                  << run->metadata->run_index << ", " << run->metadata->date
                  << (run->metadata->transform ? ", camera frame transformed" : "") << "\n";
      std::cout << "task " << task.id << ", " << run->ticks << " ticks, " << run->interpolated_samples
                << " interpolated samples" << (flags.empty() ? "" : ", flags:" + flags) << "\n";
      std::cout << format_shortest(run->score) << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
