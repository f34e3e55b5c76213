#include "experiments/design/run_ledger.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/util/csv.h"
#include "core/util/fnv1a.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

double parse_cost(const std::string& s) {
  if (s == "inf") return std::numeric_limits<double>::infinity();
  auto v = parse_real(s);
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::string ledger_check(std::string_view previous, std::string_view row) {
  std::string text;
  text.reserve(previous.size() + 1 + row.size());
  text.append(previous).append(1, ',').append(row);
  return fnv1a64_hex(text);
}

Expected<LedgerContent> parse_ledger(std::string_view content, const std::string& path, std::optional<std::string> chain_start) {
  LedgerContent out;
  out.last_check = chain_start.value_or("");
  size_t pos = 0;
  int line_no = 0;
  std::vector<std::string> f;
  while (pos < content.size()) {
    const size_t nl = content.find('\n', pos);
    if (nl == std::string_view::npos) break;  // torn last line: left out
    const std::string line(content.substr(pos, nl - pos));
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    if (line_no == 1) {
      if (line == kUncheckedLedgerHeader)
        return Error{where + ": a ledger without row checks (automode 0.3.0 or older): resume it with the automode that "
                             "started it, or start the design again"};
      if (line != kLedgerHeader) return Error{where + ": not a run ledger (expected the header " + std::string(kLedgerHeader) + ")"};
    } else {
      if (!split_csv_line(line, f) || f.size() != 17) return Error{where + ": corrupted ledger row: expected 17 fields"};
      // the check is the last field and holds no comma: the row before it ends at the last comma
      if (chain_start && f[16] != ledger_check(out.last_check, std::string_view(line).substr(0, line.rfind(','))))
        return Error{where + ": the row's check does not follow from the rows before it and settings.json: a row was "
                             "edited, inserted or removed, or settings.json was changed; the design cannot be resumed "
                             "from this directory"};
      auto seed = parse_integral(f[8]);
      auto score = parse_real(f[9]);
      const double cost = parse_cost(f[10]);
      if (!seed || *seed < 0 || (!score && f[9] != "nan") || (std::isnan(cost) && f[10] != "nan"))
        return Error{where + ": corrupted ledger row: bad seed, score or cost"};
      RunOutcome o;
      o.score = score ? *score : std::numeric_limits<double>::quiet_NaN();
      o.cost = cost;
      o.failed = std::isinf(cost) && cost > 0;
      o.flags = split_flags(f[11]);
      auto wall = parse_real(f[12]);
      o.wall_ms = wall ? *wall : 0;
      out.runs[std::make_pair(f[15], static_cast<uint64_t>(*seed))].push_back(o);
      out.last_check = f[16];
      ++out.rows;
    }
    pos = nl + 1;
    out.complete_bytes = pos;
  }
  return out;
}

Expected<std::unique_ptr<LedgerEvaluator>> LedgerEvaluator::open(const std::string& path, RunEvaluator& inner,
                                                                 const std::string& design_id, const std::string& method,
                                                                 const std::string& version, const std::string& chain_start,
                                                                 int n_sub) {
  LedgerContent content;
  content.last_check = chain_start;
  long keep_bytes = 0;
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (exists) {
    auto text = read_text_file(path);
    if (!text) return text.error();
    auto parsed = parse_ledger(*text, path, chain_start);
    if (!parsed) return parsed.error();
    content = std::move(*parsed);
    keep_bytes = static_cast<long>(content.complete_bytes);
  }
  if (exists && ::truncate(path.c_str(), keep_bytes) != 0)
    return Error{path + ": cannot truncate the torn last row: " + std::strerror(errno)};
  std::FILE* file = std::fopen(path.c_str(), "ab");
  if (!file) return Error{path + ": cannot write: " + std::strerror(errno)};
  if (keep_bytes == 0 && (std::fprintf(file, "%s\n", kLedgerHeader) < 0 || std::fflush(file) != 0)) {
    const std::string reason = std::strerror(errno);
    std::fclose(file);
    return Error{path + ": cannot write: " + reason};
  }
  std::unique_ptr<LedgerEvaluator> ledger(new LedgerEvaluator(file, inner, design_id, method, version, n_sub, std::move(content)));
  ledger->path_ = path;
  return ledger;
}

LedgerEvaluator::LedgerEvaluator(std::FILE* file, RunEvaluator& inner, std::string design_id, std::string method,
                                 std::string version, int n_sub, LedgerContent content)
    : file_(file),
      inner_(inner),
      design_id_(std::move(design_id)),
      method_(std::move(method)),
      version_(std::move(version)),
      n_sub_(n_sub),
      replay_(std::move(content.runs)),
      rows_(content.rows),  // the run column goes on counting after a resume
      check_(std::move(content.last_check)),
      last_sync_(std::chrono::steady_clock::now()) {
  if (const char* at = std::getenv(kKillAtRowVariable)) kill_at_row_ = parse_integral(at).value_or(0);
}

LedgerEvaluator::~LedgerEvaluator() {
  std::fflush(file_);
  ::fsync(::fileno(file_));
  std::fclose(file_);
}

void LedgerEvaluator::append(const RunRequest& r, const RunOutcome& o) {
  if (!write_error_.empty()) return;  // nothing after a failed row: the file stays a prefix
  const std::string cost = std::isinf(o.cost) ? "inf" : format_shortest(o.cost);
  std::string row = std::to_string(++rows_);
  for (const std::string& field :
       {design_id_, method_, std::to_string(r.iteration), r.phase, std::to_string(r.task), std::to_string(r.instance),
        std::to_string(r.candidate), std::to_string(r.seed), o.failed ? std::string("nan") : format_shortest(o.score), cost,
        join_flags(o.flags), format_shortest(std::round(o.wall_ms * 1000) / 1000), version_, std::to_string(n_sub_)})
    row.append(1, ',').append(field);
  row.append(",\"").append(r.design).append("\"");
  check_ = ledger_check(check_, row);
  row.append(1, ',').append(check_).append(1, '\n');
  if (std::fwrite(row.data(), 1, row.size(), file_) != row.size()) note_write_error("cannot write row " + std::to_string(rows_));
  if (kill_at_row_ > 0 && rows_ == kill_at_row_) {
    std::fflush(file_);
    ::kill(::getpid(), SIGKILL);  // as kill -9 from outside: no destructor runs, runs in flight are lost
  }
}

std::vector<RunOutcome> LedgerEvaluator::run(std::span<const RunRequest> batch, const RunDone& on_done) {
  std::vector<RunOutcome> out(batch.size());
  std::vector<RunRequest> todo;
  std::vector<size_t> todo_index;
  for (size_t k = 0; k < batch.size(); ++k) {
    // each row of the interrupted session answers one request; duplicates are simulated again
    auto it = replay_.find({batch[k].design, batch[k].seed});
    if (it != replay_.end() && !it->second.empty()) {
      out[k] = it->second.back();
      it->second.pop_back();
      ++replayed_;
      if (on_done) on_done(k, out[k]);
    } else {
      todo.push_back(batch[k]);
      todo_index.push_back(k);
    }
  }
  if (!todo.empty()) {
    // every run is in the ledger as soon as it finishes: the checkpoint loses only runs in flight
    const auto fresh = inner_.run(todo, [&](size_t t, const RunOutcome& o) {
      append(todo[t], o);
      simulated_ms_ += o.wall_ms;
      sync_if_due();
      if (on_done) on_done(todo_index[t], o);
    });
    for (size_t t = 0; t < todo.size(); ++t) out[todo_index[t]] = fresh[t];
  }
  runs_ += static_cast<long>(batch.size());
  if (std::fflush(file_) != 0) note_write_error("cannot write row " + std::to_string(rows_));
  // thrown here, on the design's thread, not from the callback (which may run on a worker)
  if (!write_error_.empty()) throw LedgerWriteError(write_error_);
  return out;
}

void LedgerEvaluator::sync_if_due() {
  if (std::fflush(file_) != 0) note_write_error("cannot write row " + std::to_string(rows_));
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ > std::chrono::seconds(10)) {
    if (::fsync(::fileno(file_)) != 0) note_write_error("cannot sync row " + std::to_string(rows_));
    last_sync_ = now;
  }
}

void LedgerEvaluator::note_write_error(const std::string& what) {
  if (write_error_.empty())
    write_error_ = path_ + ": " + what + ": " + std::strerror(errno) +
                   "; the design stopped (the rows before it are on disk: --resume once the disk has room)";
}

}  // namespace automode
