#pragma once
/// Each CLI command registers itself on the app and leaves the action to run after parsing.
#include <functional>

#include <CLI/CLI.hpp>

namespace automode::cli {

/// The action chosen by the parsed command line; returns the exit code.
using Action = std::function<int()>;

void register_evaluate(CLI::App& app, Action& action);
void register_fsm(CLI::App& app, Action& action);
void register_modules(CLI::App& app, Action& action);
void register_tasks(CLI::App& app, Action& action);
void register_record(CLI::App& app, Action& action);
void register_score(CLI::App& app, Action& action);
void register_bench(CLI::App& app, Action& action);
void register_target_runner(CLI::App& app, Action& action);
void register_design(CLI::App& app, Action& action);
void register_quality(CLI::App& app, Action& action);
void register_export(CLI::App& app, Action& action);
/// `controller new` (a U-Human skeleton project) and `controller check LIB`
void register_controller(CLI::App& app, Action& action);
/// `study` with its subcommands run, check, schedule (study_command.cpp) and analyze
void register_study(CLI::App& app, Action& action);
/// `study analyze`, added to the `study` subcommand (study_analyze_command.cpp)
void register_study_analyze(CLI::App& study_app, Action& action);
/// `fidelity --reference FILE.csv`: another simulator's scores against this one's (fidelity_command.cpp)
void register_fidelity(CLI::App& app, Action& action);
/// the embedded default job run by `automode` with no command
int run_main_job();

}  // namespace automode::cli
