#pragma once
/// How a command receives its design and task: `--fsm STRING`, `--fsm-file F`, the FSM as the
/// remaining tokens (as automode_main and irace pass it), or EvoStick weights.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "simulation/design.h"
#include "tasks/task_definition.h"

namespace automode::cli {

/// Rewrites argv so that values beginning with "--" reach CLI11 intact: `--fsm V` becomes
/// `--fsm=V`, and `--fsm-config T…` or a bare `--nstates …` sequence becomes one `--fsm=…`.
std::vector<std::string> normalise_arguments(int argc, char** argv);

struct DesignInput {
  std::string design_file;  ///< a design.json written by `automode design`
  std::string fsm;
  std::string fsm_file;
  std::string weights;
  std::string weights_file;
  bool lenient = false;
  bool legacy_targets = false;
};

/// Registers --fsm, --fsm-file, --weights, --weights-file, --lenient, --legacy-absolute-targets.
void add_design_options(CLI::App* command, DesignInput& input);

struct LoadedDesign {
  Design design;
  std::string text;  ///< canonical FSM string, or the weights as text
  std::vector<std::string> warnings;
};

/// Reads the design; throws UsageError naming the token or file. `fallback_fsm` is used when no
/// design option was given (empty: an error).
LoadedDesign load_design(const DesignInput& input, const std::string& fallback_fsm = "");

/// The task stored in a design.json (its task_file), or nothing when `design_file` is empty.
std::optional<TaskDefinition> task_of_design_file(const std::string& design_file);

/// Reads a task by built-in id (case-insensitive) or file path; throws UsageError.
TaskDefinition load_task(const std::string& name_or_file);

/// The paper's Fig. 2 FSM in the canonical dialect (modules-and-fsm.md §6.1).
inline const std::string kFig2Fsm =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";

/// F4, the 4-state benchmark FSM of the engine's acceptance figures.
inline const std::string kF4Fsm =
    "--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5";

}  // namespace automode::cli
