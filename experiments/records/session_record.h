#pragma once
/// The record of a C-Human design session (design-methods.md §10): every FSM tried, every test
/// with its seeds and scores, timestamps, and the submitted FSM, which is the design. JSON lines,
/// format "automode-studio-session/1"; each line is written, flushed and fsync'ed as it happens,
/// so a crash loses nothing that was recorded.
///
/// Lines: {"type":"start", task, task_file, designer, budget_s, version, started, format}
///        {"type":"edit", t, fsm}        (repeats of the same string are skipped)
///        {"type":"test", t, design, seeds, scores, mean, median}   (null for a failed run)
///        {"type":"resume", t, at}       (a record reopened after a crash or a pause)
///        {"type":"submit", t, fsm, over_budget}
/// t is seconds since the start, counted by the injected clock; a resumed record continues from
/// the t of its last line.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace automode {

inline constexpr const char* kSessionFormat = "automode-studio-session/1";
inline constexpr double kSessionBudgetSeconds = 4 * 3600;  ///< 4 hours per task

struct SessionTest {
  double t = 0;
  std::string design;
  std::vector<uint64_t> seeds;
  std::vector<double> scores;  ///< NaN for a failed run
  double mean = 0;
  double median = 0;
};

/// What a record holds, for the protocol's analysis.
struct SessionSummary {
  std::string path;
  std::string task_id;
  std::string task_text;  ///< the task's JSON as the session stored it
  std::string designer;
  double budget_s = kSessionBudgetSeconds;
  std::string version;
  std::string started;    ///< ISO-8601 UTC
  int edits = 0;
  std::string last_fsm;   ///< the FSM after the last edit (empty if none)
  std::vector<SessionTest> tests;
  int resumes = 0;
  bool submitted = false;
  std::string submitted_fsm;  ///< the design
  double submitted_t = 0;
  bool over_budget = false;   ///< the submit came after the budget
  double elapsed_s = 0;       ///< t of the last line
  bool torn_last_line = false;  ///< a crash cut the last line short; it was ignored
};

class SessionRecord {
 public:
  /// seconds on any monotonic scale; only differences are used
  using Clock = std::function<double()>;

  /// A new record at `path`, which must not exist (parent directories are created). The task's
  /// JSON is `task_text`, or the built-in task / task file `task_id` names when empty. The default
  /// clock is std::chrono::steady_clock.
  static Expected<SessionRecord> create(const std::string& path, const std::string& task_id, const std::string& designer,
                                        double budget_s = kSessionBudgetSeconds, Clock clock = {},
                                        const std::string& task_text = {});
  /// Reopens an unsubmitted record for appending; a torn last line is cut off first.
  static Expected<SessionRecord> resume(const std::string& path, Clock clock = {});
  /// Parses a record; errors read "<path>:<line>: ...".
  static Expected<SessionSummary> read(const std::string& path);
  /// The same from the record's content; `path` names it in messages.
  static Expected<SessionSummary> parse(const std::string& content, const std::string& path);

  SessionRecord(SessionRecord&& other) noexcept;
  SessionRecord& operator=(SessionRecord&& other) noexcept;
  SessionRecord(const SessionRecord&) = delete;
  SessionRecord& operator=(const SessionRecord&) = delete;
  ~SessionRecord();

  /// Records the FSM after an edit; false (nothing written) when it repeats the last one.
  Expected<bool> record_edit(const std::string& fsm);
  /// Records a test; its t is set from the clock.
  Expected<bool> record_test(const SessionTest& test);
  /// Records the submitted FSM and closes the session; after the budget it is marked over_budget.
  Expected<bool> submit(const std::string& fsm);

  double elapsed_s() const;
  /// budget − elapsed; negative once the budget is spent
  double remaining_s() const { return budget_s_ - elapsed_s(); }
  bool over_budget() const { return elapsed_s() > budget_s_; }
  bool submitted() const { return submitted_; }
  const std::string& path() const { return path_; }
  const std::string& task_id() const { return task_id_; }
  const std::string& designer() const { return designer_; }
  double budget_s() const { return budget_s_; }

 private:
  SessionRecord(int fd, std::string path, Clock clock);
  Expected<bool> write_line(const std::string& json_text);
  double stamp();  ///< elapsed seconds for a new line, never below the last line's

  int fd_ = -1;
  std::string path_;
  Clock clock_;
  double origin_ = 0;          ///< clock() when this process opened the record
  double elapsed_at_origin_ = 0;
  double last_t_ = 0;
  double budget_s_ = kSessionBudgetSeconds;
  std::string task_id_, designer_, last_fsm_;
  bool submitted_ = false;
};

}  // namespace automode
