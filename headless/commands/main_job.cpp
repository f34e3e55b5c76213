#include <iostream>

#include "headless/command.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"

namespace automode::cli {

int run_main_job() {
  std::cout << "AutoMoDe Studio engine: the paper's Fig. 2 FSM on AAC over 10 seeds (automode --help for the commands)\n";
  const TaskDefinition task = load_task("aac");
  LoadedDesign d = load_design({}, kFig2Fsm);
  const World world(task);
  auto results = run_seeds(world, d.design, 1, 10, 0, true, "AAC");
  std::cout << format_evaluation(task, d.text, 1, results, "table");
  return 0;
}

}  // namespace automode::cli
