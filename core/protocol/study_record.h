#pragma once
/// The files of a study's output directory that record it: runs.csv (one row per assessment run,
/// appended and fsync'ed as each finishes; read back on resume, a torn last line dropped),
/// schedule.csv (the run order, also the sheet for a laboratory) and designs.csv (one row per
/// method and task, the design text last).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/protocol/run_schedule.h"
#include "core/util/csv.h"
#include "core/util/expected.h"

namespace automode {

inline constexpr const char* kRunsHeader = "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version";
inline constexpr const char* kScheduleHeader = "order,task,environment,round,method,run_index,seed";
inline constexpr const char* kDesignsHeader = "method,task,kind,source,design_hash,design";

/// One finished assessment run.
struct RunRecord {
  int order = 0;
  std::string task, environment, method;
  int run_index = 0;
  uint64_t seed = 0;
  double score = 0;  ///< F, in the task's own direction
  double cost = 0;   ///< −F for maximised tasks, F for minimised ones, +∞ for a major failure
  std::vector<std::string> flags;
  std::string design_hash;
  std::string version;
};

/// The analysis cost of a run (spec §5.1).
double run_cost(double score, bool maximise, const std::vector<std::string>& flags);

/// 16 hex digits of FNV-1a 64 of the design text.
std::string design_hash(const std::string& design_text);

/// A runs.csv row without the newline.
std::string format_run_row(const RunRecord& run);

/// Parses runs.csv. A last line without its newline (a kill during the write) is dropped and
/// reported through `torn`; any other malformed row is an error "<source>:<line>: …".
Expected<std::vector<RunRecord>> parse_runs_csv(const std::string& text, const std::string& source, bool* torn = nullptr);

/// Appends rows to runs.csv, each written, flushed and fsync'ed before append() returns.
class RunsWriter {
 public:
  /// Opens `path` for appending: a new file gets the header; an existing one is read back into
  /// `existing` (if given) and a torn last line cut off.
  static Expected<std::unique_ptr<RunsWriter>> open(const std::string& path, std::vector<RunRecord>* existing = nullptr);
  ~RunsWriter();
  RunsWriter(const RunsWriter&) = delete;
  RunsWriter& operator=(const RunsWriter&) = delete;

  Expected<bool> append(const RunRecord& run);
  const std::string& path() const { return path_; }

 private:
  RunsWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  std::FILE* file_;
  std::string path_;
};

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
