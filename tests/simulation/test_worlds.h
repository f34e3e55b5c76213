#pragma once
// Task definitions built in code for simulation tests (through the real task reader).
#include <gtest/gtest.h>

#include <string>

#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

namespace automode::testing {

/// A legacy task: `robots` robots, duration, arena side, extra JSON members (patches, lights…).
inline TaskDefinition make_task(int robots, double duration_s, double side, const std::string& extra = "",
                                double loss = 0.85) {
  const std::string json = R"({"format": "automode-studio-task/1", "id": "TEST", "name": "test world",
    "duration_s": )" + std::to_string(duration_s) +
                           R"(, "tick_s": 0.1,
    "arena": {"shape": "dodecagon", "side_m": )" + std::to_string(side) +
                           R"(, "wall_thickness_m": 0.01, "wall_height_m": 0.08},
    "floor_base": "gray",
    "robots": {"count": )" + std::to_string(robots) +
                           R"(, "placement": {"kind": "uniform_disc", "radius_m": 1.2, "max_tries": 1000}},
    "rab": {"range_m": 0.7, "loss_probability": )" + std::to_string(loss) +
                           R"(},
    "objective": {"measure": "count_in_region", "direction": "max", "aggregate": "final",
                  "region": {"shape": "circle", "center": [0, 0], "radius": 0.3}},
    )" + extra + (extra.empty() ? "" : ",") +
                           R"( "conformance": "legacy"})";
  auto task = parse_task_json(json, "test");
  EXPECT_TRUE(task.ok()) << (task.ok() ? "" : task.error().message);
  return task.ok() ? *task : TaskDefinition{};
}

inline TaskDefinition builtin(const std::string& id) {
  auto task = find_task(id);
  EXPECT_TRUE(task.ok());
  return *task;
}

}  // namespace automode::testing
