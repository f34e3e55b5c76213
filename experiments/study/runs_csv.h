#pragma once
/// runs.csv, a study's record of its assessment runs (protocol-and-analysis.md §4): the schema,
/// the one reader (the runner's resume and the analysis both read through it) and the writer,
/// which appends one fsync'ed row per finished run.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/util/expected.h"
#include "tasks/objectives/objective.h"

namespace automode {

/// The columns, in the order the writer writes them.
inline constexpr const char* kRunsHeader =
    "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version";

/// One finished assessment run, one row of runs.csv.
struct RunRecord {
  int order = 0;
  std::string task, environment, method;
  int run_index = 0;
  uint64_t seed = 0;
  double score = 0;  ///< F, in the task's own direction; NaN when the file says NA / nan
  double cost = 0;   ///< −F for maximised tasks, F for minimised ones, +∞ for a major failure
  std::vector<std::string> flags;
  std::string design_hash;
  std::string version;
  int line = 0;  ///< 1-based line in the file it was read from (0 for a run not read from one)

  /// Ranked as +∞ (spec §5.1): flagged "major_failure", or a cost of +∞.
  bool major_failure() const;
};

/// The analysis cost of a run (spec §5.1): the design cost of its score (cost_of_score), +∞ for
/// a major failure.
double run_cost(double score, Direction direction, const std::vector<std::string>& flags);

/// A runs.csv row without the newline.
std::string format_run_row(const RunRecord& run);

/// What runs.csv holds.
struct RunsCsv {
  std::vector<RunRecord> runs;
  bool has_header = false;        ///< false for an empty file (or a header cut by a kill)
  bool canonical_header = false;  ///< exactly kRunsHeader, no byte order mark: rows may be appended
  bool torn = false;              ///< the last line lacked its newline (a kill mid-write) and is left out
  size_t complete_bytes = 0;      ///< the length of the text without the torn line
  std::vector<std::string> warnings;  ///< "<source>:<line>: unfinished last line left out"
};

/// Reads runs.csv text; `source` names the file in messages ("DIR/runs.csv:7: cost: …"). The
/// header must hold every column of kRunsHeader, in any order (extra columns are ignored, a byte
/// order mark is skipped), so a file R or pandas rewrote still reads; blank lines are skipped; a
/// second run of one (environment, task, method, run_index) is an error naming both lines.
Expected<RunsCsv> parse_runs_csv(const std::string& text, const std::string& source);

/// Reads and parses the file at `path`.
Expected<RunsCsv> read_runs_csv(const std::string& path);

/// Appends rows to runs.csv, each written, flushed and fsync'ed before append() returns.
class RunsWriter {
 public:
  /// Opens `path` for appending: a new file gets the header; an existing one is read back into
  /// `existing` (if given) and a torn last line cut off. A file whose header is not the writer's
  /// own (reordered or extra columns, a byte order mark) is refused: rows appended to it would not
  /// line up with it.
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

}  // namespace automode
