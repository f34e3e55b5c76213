#pragma once
/// The JSON side file of a tracking log (protocol-and-analysis.md §4.2): which run of which
/// design the log records, and how to map the camera frame onto the arena frame.
#include <optional>
#include <string>

#include "core/util/expected.h"
#include "tasks/similarity_transform.h"

namespace automode {

/// {"format": "automode-studio-tracking/1", "task": "AAC", "method": "Chocolate",
///  "design": "<id, e.g. the design hash>", "run_index": 3, "date": "2025-03-14",
///  "transform": {"scale": 0.0025, "rotation": 0.25, "tx": -1.2, "ty": -0.9}}  (transform optional)
struct TrackingMetadata {
  std::string task;    ///< task id, compared case-insensitively with the task scored
  std::string method;
  std::string design;  ///< design id
  int run_index = 0;   ///< ≥ 0
  std::string date;    ///< ISO 8601: YYYY-MM-DD, optionally followed by a time
  std::optional<SimilarityTransform> transform;  ///< camera → arena; absent: the log is in the arena frame

  bool operator==(const TrackingMetadata&) const = default;
};

/// Every field but `transform` is required; errors name `source` and the field.
Expected<TrackingMetadata> parse_tracking_metadata(const std::string& json_text, const std::string& source);

std::string tracking_metadata_json(const TrackingMetadata& metadata);

}  // namespace automode
