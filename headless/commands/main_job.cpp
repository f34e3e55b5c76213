#include <ctime>
#include <iostream>

#include "headless/command.h"
#include "headless/design_cli.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"

namespace automode::cli {

int run_main_job() {
  // a short Chocolate design on AAC, then its best design re-evaluated on 10 fresh seeds
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  DesignArgs args;
  args.method = "chocolate";
  args.task = "aac";
  args.budget = 5000;
  args.seed = 1;
  args.out = std::string("runs/chocolate-aac-") + stamp;
  std::cout << "AutoMoDe Studio: a short Chocolate design on AAC (budget " << args.budget << " simulations, seed "
            << args.seed << ") into " << args.out << "\n(automode --help lists the commands)\n";
  DesignJob job = open_design_job(args);
  const int code = run_design_job(job, 0, false, nullptr);
  if (code != 0) return code;
  DesignInput in;
  in.design_file = args.out + "/design.json";
  LoadedDesign d = load_design(in);
  const TaskDefinition task = load_task("aac");
  const World world(task);
  // assessment seeds far from the design's instance seeds
  auto results = run_seeds(world, d.design, 1000001, 10, 0, true, "assessment");
  std::cout << "\nassessment of the best design on 10 new seeds:\n" << format_evaluation(task, d.text, 1000001, results, "table");
  return 0;
}

}  // namespace automode::cli
