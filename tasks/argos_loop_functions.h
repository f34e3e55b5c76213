#pragma once
/// The demiurge loop functions that reproduce the paper's five tasks in ARGoS
/// (demiurge-project/experiments-loop-functions, loop-functions/chocolate/*), and the known
/// differences between each of them and a task of ours (tasks.md §4).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tasks/task_definition.h"

namespace automode {

/// One loop function: what the .argos file names, where it comes from, what it does on its own.
struct ArgosLoopFunction {
  std::string_view task_id;  ///< the paper task it implements, e.g. "SCA"
  std::string_view label;    ///< REGISTER_LOOP_FUNCTIONS label, e.g. "chocolate_sca_loop_functions"
  std::string_view library;  ///< shared library built by the repository, e.g. "libchocolate_sca_loopfunc.so"
  std::string_view source;   ///< owner/repository:path of its code
  bool adds_obstacles;       ///< it adds its own obstacle boxes in Init (SCA's shelter)
};

/// The five loop functions, in the paper's task order SCA, LCN, CFA, SPC, AAC.
std::span<const ArgosLoopFunction> argos_loop_functions();

/// The loop function for a task whose id is a paper task's (case-insensitive), or a variant named
/// "<id>-…" (e.g. "SCA-walls-0.2"); nullptr for every other task.
const ArgosLoopFunction* find_argos_loop_function(const TaskDefinition& task);

/// Every known difference between what the loop function does and the task (floor, obstacles,
/// objective, placement, the light of the public scenario file); one sentence each, no "--".
std::vector<std::string> loop_function_differences(const ArgosLoopFunction& loop, const TaskDefinition& task);

/// "black circle r 0.3 @ (0.8, -0.1)" and the like, for comments and notes.
std::string describe_patch(const FloorPatch& patch);
std::string describe_obstacle(const Obstacle& obstacle);

/// The obstacles the loop function adds itself in Init (SCA's shelter, 0.2 m high); none for the others.
std::vector<Obstacle> loop_function_obstacles(const ArgosLoopFunction& loop);

/// True when the loop function adds this obstacle itself (same footprint; its height may differ).
bool added_by_loop_function(const ArgosLoopFunction& loop, const Obstacle& obstacle);

}  // namespace automode
