#pragma once
/// Importing a run tracked elsewhere (protocol-and-analysis.md §4.2): the pose CSV, its
/// metadata side file, the camera → arena transform, resampling and the task's objective.
#include <optional>
#include <string>
#include <vector>

#include "core/util/expected.h"
#include "tasks/task_definition.h"
#include "tasks/tracking_metadata.h"

namespace automode {

struct TrackedRun {
  double score = 0;                ///< F by the task's measure; NaN when incomplete
  std::vector<std::string> flags;  ///< the measure's flags (e.g. major_failure), or {"incomplete"}
  int ticks = 0;                   ///< ticks scored (the task's T), 0 when incomplete
  int interpolated_samples = 0;    ///< samples filled across gaps of up to 5
  std::optional<TrackingMetadata> metadata;  ///< absent without a side file
  /// a robot missing for more than 5 consecutive samples: the run is excluded from analysis
  /// and reported with this reason (file and robot)
  bool incomplete = false;
  std::string incomplete_reason;
};

/// Reads `csv_path` (t,robot,x,y,theta) and, unless `metadata_path` is empty, its JSON side file,
/// whose task must be `task` and whose transform is applied before resampling. Bad input
/// (unreadable files, malformed lines, unknown robots, wrong units, bad or mismatched metadata) is
/// an Error naming the file and line or field; gaps beyond 5 samples give an incomplete run.
Expected<TrackedRun> import_tracking_log(const std::string& csv_path, const std::string& metadata_path,
                                         const TaskDefinition& task);

/// The same from texts; the names are used in messages. `metadata_text` empty: no side file.
Expected<TrackedRun> import_tracking_text(const std::string& csv_text, const std::string& csv_name,
                                          const std::string& metadata_text, const std::string& metadata_name,
                                          const TaskDefinition& task);

}  // namespace automode
