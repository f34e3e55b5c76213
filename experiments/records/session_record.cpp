#include "experiments/records/session_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/util/json_document.h"
#include "core/util/text_file.h"
#include "core/util/utc_time.h"
#include "core/version.h"
#include "tasks/task_catalog.h"

namespace automode {

namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;  // lines keep "type" first for a human reader

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// milliseconds are plenty for a four-hour session and keep the lines short
double round_ms(double t) { return std::round(t * 1000) / 1000; }

ordered number_or_null(double x) { return std::isfinite(x) ? ordered(x) : ordered(nullptr); }

struct ParsedRecord {
  SessionSummary summary;
  long valid_bytes = 0;        ///< up to the end of the last complete line
  bool needs_newline = false;  ///< the last (valid) line has no '\n'
};

// the reader's typed field access: every miss names the line and the field
struct LineReader {
  const std::string& path;
  int line;
  const json& j;

  Error error(const std::string& what) const { return Error{path + ":" + std::to_string(line) + ": " + what}; }
  Expected<double> number(const char* key) const {
    if (!j.contains(key) || !j[key].is_number()) return error(std::string("expected a number \"") + key + "\"");
    return j[key].get<double>();
  }
  Expected<double> number_or_nan(const json& v, const std::string& what) const {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) return error("expected a number or null " + what);
    return v.get<double>();
  }
  Expected<std::string> string(const char* key) const {
    if (!j.contains(key) || !j[key].is_string()) return error(std::string("expected a string \"") + key + "\"");
    return j[key].get<std::string>();
  }
};

Expected<bool> read_line(const LineReader& r, SessionSummary& s) {
  if (!r.j.is_object()) return r.error("expected a JSON object");
  auto type = r.string("type");
  if (!type) return type.error();
  if (r.line == 1) {
    if (*type != "start") return r.error("expected the \"start\" line first, found \"" + *type + "\"");
    auto format = r.string("format");
    if (!format || *format != kSessionFormat)
      return r.error(std::string("expected \"format\": \"") + kSessionFormat + "\"");
    auto task = r.string("task");
    auto designer = r.string("designer");
    auto budget = r.number("budget_s");
    auto version = r.string("version");
    auto started = r.string("started");
    if (!task) return task.error();
    if (!designer) return designer.error();
    if (!budget) return budget.error();
    if (*budget <= 0) return r.error("expected a positive \"budget_s\"");
    if (!version) return version.error();
    if (!started) return started.error();
    s.task_id = *task;
    s.designer = *designer;
    s.budget_s = *budget;
    s.version = *version;
    s.started = *started;
    if (r.j.contains("task_file")) s.task_text = r.j["task_file"].dump();
    return true;
  }
  if (*type == "start") return r.error("a second \"start\" line");
  if (s.submitted) return r.error("a \"" + *type + "\" line after the submit");
  auto t = r.number("t");
  if (!t) return t.error();
  if (*t < 0 || *t + 1e-9 < s.elapsed_s) return r.error("\"t\" goes backwards (" + std::to_string(*t) + ")");
  if (*type == "edit") {
    auto fsm = r.string("fsm");
    if (!fsm) return fsm.error();
    ++s.edits;
    s.last_fsm = *fsm;
  } else if (*type == "test") {
    SessionTest test;
    test.t = *t;
    auto design = r.string("design");
    if (!design) return design.error();
    test.design = *design;
    const json& seeds = r.j.contains("seeds") ? r.j["seeds"] : json();
    const json& scores = r.j.contains("scores") ? r.j["scores"] : json();
    if (!seeds.is_array() || !scores.is_array() || seeds.size() != scores.size())
      return r.error("expected arrays \"seeds\" and \"scores\" of the same length");
    for (const auto& seed : seeds) {
      if (!seed.is_number_unsigned()) return r.error("expected non-negative integer seeds");
      test.seeds.push_back(seed.get<uint64_t>());
    }
    for (const auto& score : scores) {
      auto v = r.number_or_nan(score, "in \"scores\"");
      if (!v) return v.error();
      test.scores.push_back(*v);
    }
    auto mean = r.number_or_nan(r.j.value("mean", json()), "\"mean\"");
    auto median = r.number_or_nan(r.j.value("median", json()), "\"median\"");
    if (!mean) return mean.error();
    if (!median) return median.error();
    test.mean = *mean;
    test.median = *median;
    s.tests.push_back(std::move(test));
  } else if (*type == "resume") {
    ++s.resumes;
  } else if (*type == "submit") {
    auto fsm = r.string("fsm");
    if (!fsm) return fsm.error();
    s.submitted = true;
    s.submitted_fsm = *fsm;
    s.submitted_t = *t;
    if (r.j.contains("over_budget") && !r.j["over_budget"].is_boolean()) return r.error("expected true or false \"over_budget\"");
    s.over_budget = json_value_or(r.j, "over_budget", false);
  } else {
    return r.error("unknown line type \"" + *type + "\": expected edit, test, resume or submit");
  }
  s.elapsed_s = *t;
  return true;
}

Expected<ParsedRecord> parse_record_text(const std::string& content, const std::string& path) {
  ParsedRecord p;
  p.summary.path = path;
  size_t pos = 0;
  int line_no = 0;
  while (pos < content.size()) {
    size_t nl = content.find('\n', pos);
    const bool last_without_newline = nl == std::string::npos;
    if (last_without_newline) nl = content.size();
    const std::string text = content.substr(pos, nl - pos);
    ++line_no;
    json j = parse_json_or_discarded(text);
    if (j.is_discarded()) {
      // a crash in the middle of the last write leaves a line without its '\n': ignore it
      if (last_without_newline && line_no > 1) {
        p.summary.torn_last_line = true;
        break;
      }
      return Error{path + ":" + std::to_string(line_no) + ": not a JSON line"};
    }
    auto ok = read_line(LineReader{path, line_no, j}, p.summary);
    if (!ok) return ok.error();
    pos = std::min(content.size(), nl + 1);
    p.valid_bytes = static_cast<long>(pos);
    p.needs_newline = last_without_newline;
  }
  if (line_no == 0) return Error{path + ": empty: not a session record"};
  return p;
}

Expected<ParsedRecord> parse_record(const std::string& path) {
  auto content = read_text_file(path, path + ": cannot read the session record");
  if (!content) return content.error();
  return parse_record_text(*content, path);
}

}  // namespace

SessionRecord::SessionRecord(int fd, std::string path, Clock clock)
    : fd_(fd), path_(std::move(path)), clock_(clock ? std::move(clock) : Clock(steady_seconds)), origin_(clock_()) {}

SessionRecord::SessionRecord(SessionRecord&& o) noexcept { *this = std::move(o); }

SessionRecord& SessionRecord::operator=(SessionRecord&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
    path_ = std::move(o.path_);
    clock_ = std::move(o.clock_);
    origin_ = o.origin_;
    elapsed_at_origin_ = o.elapsed_at_origin_;
    last_t_ = o.last_t_;
    budget_s_ = o.budget_s_;
    task_id_ = std::move(o.task_id_);
    designer_ = std::move(o.designer_);
    last_fsm_ = std::move(o.last_fsm_);
    submitted_ = o.submitted_;
  }
  return *this;
}

SessionRecord::~SessionRecord() {
  if (fd_ >= 0) ::close(fd_);
}

Expected<SessionRecord> SessionRecord::create(const std::string& path, const std::string& task_id,
                                              const std::string& designer, double budget_s, Clock clock,
                                              const std::string& task_text) {
  if (path.empty()) return Error{"session record: no file given"};
  if (task_id.empty()) return Error{path + ": no task given"};
  if (!(budget_s > 0)) return Error{path + ": budget " + std::to_string(budget_s) + " s: expected a positive number"};
  std::string text = task_text;
  if (text.empty()) {
    auto found = find_task_text(task_id);
    if (!found) return Error{path + ": " + found.error().message};
    text = *found;
  }
  const ordered task = ordered::parse(text, nullptr, false);
  if (task.is_discarded()) return Error{path + ": the task's JSON text does not parse"};
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  // O_EXCL: a record is never overwritten, not even by a race between two studios
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return Error{path + ": already exists: resume it or choose another file"};
    return Error{path + ": cannot create: " + std::strerror(errno)};
  }
  SessionRecord r(fd, path, std::move(clock));
  r.budget_s_ = budget_s;
  r.task_id_ = task_id;
  r.designer_ = designer;
  const ordered start{{"type", "start"},        {"format", kSessionFormat}, {"task", task_id},
                   {"task_file", task},      {"designer", designer},     {"budget_s", budget_s},
                   {"version", kAutomodeVersion}, {"started", iso8601_utc_now()}};
  auto w = r.write_line(start.dump());
  if (!w) {
    ::unlink(path.c_str());
    return w.error();
  }
  return r;
}

Expected<SessionRecord> SessionRecord::resume(const std::string& path, Clock clock) {
  auto parsed = parse_record(path);
  if (!parsed) return parsed.error();
  const SessionSummary& s = parsed->summary;
  if (s.submitted) return Error{path + ": the session was submitted; a submitted record is closed"};
  if (parsed->summary.torn_last_line && ::truncate(path.c_str(), parsed->valid_bytes) != 0)
    return Error{path + ": cannot cut the torn last line: " + std::strerror(errno)};
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return Error{path + ": cannot open for appending: " + std::strerror(errno)};
  SessionRecord r(fd, path, std::move(clock));
  r.budget_s_ = s.budget_s;
  r.task_id_ = s.task_id;
  r.designer_ = s.designer;
  r.last_fsm_ = s.last_fsm;
  r.elapsed_at_origin_ = s.elapsed_s;
  r.last_t_ = s.elapsed_s;
  if (parsed->needs_newline) {
    auto w = r.write_line("");
    if (!w) return w.error();
  }
  auto w = r.write_line(ordered{{"type", "resume"}, {"t", round_ms(r.stamp())}, {"at", iso8601_utc_now()}}.dump());
  if (!w) return w.error();
  return r;
}

Expected<SessionSummary> SessionRecord::parse(const std::string& content, const std::string& path) {
  auto parsed = parse_record_text(content, path);
  if (!parsed) return parsed.error();
  return std::move(parsed->summary);
}

Expected<SessionSummary> SessionRecord::read(const std::string& path) {
  auto parsed = parse_record(path);
  if (!parsed) return parsed.error();
  return std::move(parsed->summary);
}

double SessionRecord::elapsed_s() const { return elapsed_at_origin_ + (clock_() - origin_); }

double SessionRecord::stamp() {
  last_t_ = std::max(last_t_, round_ms(elapsed_s()));
  return last_t_;
}

Expected<bool> SessionRecord::write_line(const std::string& json_text) {
  if (fd_ < 0) return Error{path_ + ": the record is closed"};
  const std::string line = json_text + "\n";
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{path_ + ": cannot write: " + std::strerror(errno)};
    }
    done += static_cast<size_t>(n);
  }
  // the line is on disk before the studio goes on: a crash loses nothing recorded
  if (::fsync(fd_) != 0) return Error{path_ + ": cannot sync: " + std::strerror(errno)};
  return true;
}

Expected<bool> SessionRecord::record_edit(const std::string& fsm) {
  if (submitted_) return Error{path_ + ": the session is submitted"};
  if (fsm == last_fsm_) return false;
  auto w = write_line(ordered{{"type", "edit"}, {"t", stamp()}, {"fsm", fsm}}.dump());
  if (!w) return w;
  last_fsm_ = fsm;
  return true;
}

Expected<bool> SessionRecord::record_test(const SessionTest& test) {
  if (submitted_) return Error{path_ + ": the session is submitted"};
  ordered scores = ordered::array();
  for (double s : test.scores) scores.push_back(number_or_null(s));
  return write_line(ordered{{"type", "test"},
                         {"t", stamp()},
                         {"design", test.design},
                         {"seeds", test.seeds},
                         {"scores", scores},
                         {"mean", number_or_null(test.mean)},
                         {"median", number_or_null(test.median)}}
                        .dump());
}

Expected<bool> SessionRecord::submit(const std::string& fsm) {
  if (submitted_) return Error{path_ + ": the session is already submitted"};
  const double t = stamp();
  auto w = write_line(ordered{{"type", "submit"}, {"t", t}, {"fsm", fsm}, {"over_budget", t > budget_s_}}.dump());
  if (!w) return w;
  submitted_ = true;
  ::close(fd_);
  fd_ = -1;
  return true;
}

}  // namespace automode
