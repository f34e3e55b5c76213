// automode: the headless client of the AutoMoDe Studio engine.
#include <cstdio>
#include <iostream>

#include "core/version.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_input.h"

using namespace automode::cli;

int main(int argc, char** argv) {
  CLI::App app{"automode — AutoMoDe Studio's engine: evaluate, record, score and benchmark robot-swarm designs"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("automode ") + automode::kAutomodeVersion);
  Action action;
  register_evaluate(app, action);
  register_fsm(app, action);
  register_modules(app, action);
  register_tasks(app, action);
  register_record(app, action);
  register_score(app, action);
  register_bench(app, action);
  register_target_runner(app, action);
  register_design(app, action);
  register_quality(app, action);
  register_export(app, action);
  register_study(app, action);
  register_controller(app, action);
  register_fidelity(app, action);

  std::vector<std::string> args = normalise_arguments(argc, argv);
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);  // CLI11 takes them reversed, without argv[0]
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (!action) return run_main_job();
    return action();
  } catch (const UsageError& e) {
    std::fflush(stdout);
    std::cerr << "automode: " << e.what() << "\n";
    return kExitBadInput;
  }
}
