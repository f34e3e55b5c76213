#pragma once
/// Initial placement of the swarm (tasks.md §3): uniform in a disc, rejection of overlaps.
#include <vector>

#include "core/geometry/pose.h"
#include "core/random/random_stream.h"
#include "core/util/expected.h"
#include "simulation/static_geometry.h"

namespace automode {

/// Places robot_count robots in id order from the run's PLACEMENT stream; an error after
/// max_tries rejections for one robot.
Expected<std::vector<Pose>> place_robots(const StaticGeometry& world, int robot_count, RandomStream& placement);

}  // namespace automode
