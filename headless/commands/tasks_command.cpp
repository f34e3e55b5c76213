#include <iostream>
#include <memory>

#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"
#include "tasks/task_validator.h"

namespace automode::cli {

void register_tasks(CLI::App& app, Action& action) {
  auto* tasks = app.add_subcommand("tasks", "list, show and check task files");
  tasks->require_subcommand(1);

  auto* list = tasks->add_subcommand("list", "list the built-in tasks");
  list->callback([&action] {
    action = [] {
      for (const auto& id : builtin_task_ids()) {
        auto t = find_task(id);
        std::cout << id << "\t" << (t ? t->name : t.error().message) << "\n";
      }
      return kExitOk;
    };
  });

  auto name = std::make_shared<std::string>();
  auto* show = tasks->add_subcommand("show", "describe a task: arena, patches, light, obstacles, objective");
  show->add_option("NAME", *name, "task id or task file")->required();
  show->callback([&action, name] {
    action = [name] {
      std::cout << describe_task(load_task(*name));
      return kExitOk;
    };
  });

  auto file = std::make_shared<std::string>();
  auto* check = tasks->add_subcommand("check", "validate a task file against the format and the paper's §4.1.1 constraints");
  check->add_option("FILE", *file, "task file (JSON)")->required();
  check->callback([&action, file] {
    action = [file] {
      auto task = load_task_file(*file);
      if (!task) throw UsageError(task.error().message);
      int errors = 0;
      for (const auto& issue : check_paper_constraints(*task)) {
        std::cout << *file << ": " << (issue.error ? "error" : "warning") << ": " << issue.field << ": " << issue.message << "\n";
        errors += issue.error;
      }
      std::cout << *file << ": task " << task->id << " (" << task->conformance << ") "
                << (errors ? "breaks the paper's constraints (reported, not enforced: legacy)" : "is valid") << "\n";
      return kExitOk;
    };
  });
}

}  // namespace automode::cli
