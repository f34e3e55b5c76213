#pragma once
/// Everything read-only about a task's world: the definition and its exact static geometry.
/// One World feeds any number of concurrent runs.
#include "simulation/static_geometry.h"
#include "tasks/task_definition.h"

namespace automode {

struct World {
  explicit World(const TaskDefinition& definition) : task(definition), geometry(task) {}
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  TaskDefinition task;
  StaticGeometry geometry;
};

}  // namespace automode
