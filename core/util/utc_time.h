#pragma once
/// Wall-clock stamps for the records a person reads (session records, a study's log).
#include <string>

namespace automode {

/// The current time as ISO-8601 UTC, e.g. 2024-05-01T12:00:00Z.
std::string iso8601_utc_now();

}  // namespace automode
