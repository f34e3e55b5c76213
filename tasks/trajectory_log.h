#pragma once
/// Pose logs: recorded runs (`t,robot,x,y,theta,state`) and tracking logs (`t,robot,x,y,theta`)
/// read and resampled onto the ticks t = 1..T, so that they are scored by the same measures as
/// simulated runs (protocol-and-analysis.md §4.2).
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose.h"
#include "core/util/expected.h"
#include "tasks/similarity_transform.h"
#include "tasks/task_definition.h"

namespace automode {

/// Poses per tick: ticks[t − 1][robot − 1] for t = 1..T.
struct ResampledPoses {
  std::vector<std::vector<Pose>> ticks;
  int interpolated_samples = 0;  ///< samples filled across gaps of up to 5
  /// with PoseLogOptions::long_gaps_mark_incomplete: why the run is incomplete (a robot missing
  /// for more than 5 consecutive samples), and `ticks` is then empty; otherwise always empty
  std::string incomplete;
};

struct PoseLogOptions {
  /// applied to every sample before the unit checks and the resampling (camera → arena frame)
  SimilarityTransform transform;
  /// false: a gap beyond 5 samples is an error; true: the run is returned marked incomplete
  bool long_gaps_mark_incomplete = false;
};

/// A position farther than this beyond the arena's corners means other units or frame.
inline constexpr double kPoseLogArenaMargin = 0.10;

/// Reads a CSV pose log for `task`: header with t, robot, x, y, theta (state optional), robots
/// 1..N, samples every tick_s (±20 ms); gaps of up to 5 samples are interpolated, longer gaps,
/// unknown robots, implausible units (|θ| > 2π, a position beyond the arena's circumradius +
/// 0.1 m after the transform) and malformed lines are errors naming file and line.
Expected<ResampledPoses> read_pose_log(std::string_view text, const std::string& source_name, const TaskDefinition& task,
                                       const PoseLogOptions& options = {});

/// Feeds the resampled poses to a fresh measure of the task's objective.
ObjectiveResult score_poses(const TaskDefinition& task, const ResampledPoses& poses);

}  // namespace automode
