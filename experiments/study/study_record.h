#pragma once
/// The files of a study's output directory that record it, beside runs.csv (runs_csv.h):
/// schedule.csv (the run order, also the sheet for a laboratory) and designs.csv (one row per
/// method and task, the design text last).
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/study/run_schedule.h"
#include "experiments/study/runs_csv.h"
#include "core/util/csv.h"
#include "core/util/expected.h"

namespace automode {

inline constexpr const char* kScheduleHeader = "order,task,environment,round,method,run_index,seed";
inline constexpr const char* kDesignsHeader = "method,task,kind,source,design_hash,design";

/// 16 hex digits of FNV-1a 64 of the design text.
std::string design_hash(const std::string& design_text);

/// schedule.csv: the header and one row per scheduled run.
std::string schedule_csv(const std::vector<ScheduledRun>& schedule);
Expected<std::vector<ScheduledRun>> parse_schedule_csv(const std::string& text, const std::string& source);

/// One design of the study.
struct DesignRow {
  std::string method, task, kind;
  std::string source;  ///< where it came from: designs/<method>-<task>/design.json, a human design file, or reuse:DIR
  std::string design_hash;
  std::string design;  ///< the text: canonical FSM string or "weights:" + 50 numbers
};
std::string designs_csv(const std::vector<DesignRow>& rows);
Expected<std::vector<DesignRow>> parse_designs_csv(const std::string& text, const std::string& source);


}  // namespace automode
