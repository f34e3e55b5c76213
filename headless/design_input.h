#pragma once
/// How a command receives its design and task: `--fsm STRING`, `--fsm-file F`, the FSM as the
/// remaining tokens (as automode_main and irace pass it), or EvoStick weights.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/fsm/reference_fsms.h"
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
  std::string controller;  ///< a U-Human controller library (.so)
  double controller_timeout_s = 2.0;
  bool lenient = false;
  bool legacy_targets = false;
};

/// Registers --design, --fsm, --fsm-file, --weights, --weights-file, --controller, --controller-timeout,
/// --lenient, --legacy-absolute-targets.
void add_design_options(CLI::App* command, DesignInput& input);

struct LoadedDesign {
  Design design;
  std::string text;  ///< canonical FSM string, the weights as text, or "controller:" + the library path
  std::vector<std::string> warnings;
};

/// Reads the design; throws UsageError naming the token or file. `fallback_fsm` is used when no
/// design option was given (empty: an error).
LoadedDesign load_design(const DesignInput& input, const std::string& fallback_fsm = "");

/// The task stored in a design.json (its task_file), or nothing when `design_file` is empty.
std::optional<TaskDefinition> task_of_design_file(const std::string& design_file);

/// Reads a task by built-in id (case-insensitive) or file path; throws UsageError.
TaskDefinition load_task(const std::string& name_or_file);

using automode::kF4Fsm;
using automode::kFig2Fsm;

}  // namespace automode::cli
