#include "tasks/tracking_import.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/util/text_file.h"
#include "tasks/trajectory_log.h"

namespace automode {

namespace {

bool same_id(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

Expected<TrackedRun> import_tracking_text(const std::string& csv_text, const std::string& csv_name,
                                          const std::string& metadata_text, const std::string& metadata_name,
                                          const TaskDefinition& task) {
  TrackedRun run;
  PoseLogOptions options;
  options.long_gaps_mark_incomplete = true;
  if (!metadata_text.empty()) {
    auto metadata = parse_tracking_metadata(metadata_text, metadata_name);
    if (!metadata) return metadata.error();
    if (!same_id(metadata->task, task.id))
      return Error{metadata_name + ": field task: the log is of task \"" + metadata->task + "\", not of " + task.id +
                   ", the task being scored"};
    if (metadata->transform) options.transform = *metadata->transform;
    run.metadata = std::move(*metadata);
  }
  auto poses = read_pose_log(csv_text, csv_name, task, options);
  if (!poses) return poses.error();
  run.interpolated_samples = poses->interpolated_samples;
  if (!poses->incomplete.empty()) {
    run.incomplete = true;
    run.incomplete_reason = poses->incomplete;
    run.score = std::numeric_limits<double>::quiet_NaN();
    run.flags = {"incomplete"};
    return run;
  }
  ObjectiveResult r = score_poses(task, *poses);
  run.score = r.value;
  run.flags = std::move(r.flags);
  run.ticks = static_cast<int>(poses->ticks.size());
  return run;
}

Expected<TrackedRun> import_tracking_log(const std::string& csv_path, const std::string& metadata_path,
                                         const TaskDefinition& task) {
  auto csv = read_text_file(csv_path, csv_path + ": cannot read the tracking log");
  if (!csv) return csv.error();
  std::string metadata;
  if (!metadata_path.empty()) {
    auto text = read_text_file(metadata_path, metadata_path + ": cannot read the tracking metadata");
    if (!text) return text.error();
    metadata = std::move(*text);
    if (metadata.empty()) return Error{metadata_path + ": empty file: expected the tracking metadata JSON"};
  }
  return import_tracking_text(*csv, csv_path, metadata, metadata_path, task);
}

}  // namespace automode
