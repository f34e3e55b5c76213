#pragma once
/// A task and an AutoMoDe FSM as an ARGoS experiment file (.argos) for `automode_controller`, laid
/// out as the demiurge scenario files (framework, loop_functions, controllers, arena,
/// physics_engines, media, visualization). For the paper's tasks it names the demiurge loop function
/// and lists its known differences; other tasks get no loop function, said so in the file.
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "core/util/expected.h"
#include "tasks/argos_loop_functions.h"
#include "tasks/task_definition.h"

namespace automode {

struct ArgosExportOptions {
  std::string fsm;                  ///< canonical FSM string (automode_fsm_string), the fsm-config attribute
  uint32_t random_seed = 1;         ///< <experiment random_seed>; ARGoS reads 0 as "from the clock", refused
  std::vector<Pose> initial_poses;  ///< one per robot, robot i as "epuck<i+1>"
  std::string automode_library = "AutoMoDe/build/src/libautomode.so";
  std::string loop_functions_build = "experiments-loop-functions/build";  ///< its loop-functions/… libraries
  bool visualization = false;       ///< qt-opengl with a top camera, instead of none (headless)
};

struct ArgosExport {
  std::string xml;
  const ArgosLoopFunction* loop_function = nullptr;  ///< nullptr: none exists for this task
  std::vector<std::string> notes;  ///< the known differences, or why there is no loop function; also in the file
};

/// The .argos text; an error when the seed is 0, the poses do not match the robot count, or the
/// swarm does not fit AutoMoDe's one-byte robot ids.
Expected<ArgosExport> export_argos(const TaskDefinition& task, const ArgosExportOptions& options);

/// Text safe inside an XML attribute value (&, <, >, ").
std::string xml_attribute_escape(const std::string& text);
/// Text safe inside an XML comment ("--" broken up, no trailing '-').
std::string xml_comment_text(const std::string& text);

}  // namespace automode
