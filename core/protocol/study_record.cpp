#include "core/protocol/study_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "core/util/fnv1a.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_shortest(v);
}

std::optional<double> parse_number(const std::string& s) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return parse_real(s);
}

std::optional<uint64_t> parse_seed(const std::string& s) {
  // digits only, and within 64 bits: stoull threw out_of_range on 20 digits above 2^64 (found by
  // fuzz/runs_csv_fuzzer)
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  uint64_t v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<int> parse_positive(const std::string& s, int lo = 1) {
  auto v = parse_integral(s);
  if (!v || *v < lo || *v > 1000000000) return std::nullopt;
  return static_cast<int>(*v);
}

std::string join_flags(const std::vector<std::string>& flags) {
  std::string s;
  for (const auto& f : flags) s += (s.empty() ? "" : ";") + f;
  return s;
}

// the lines of a CSV text: complete lines only; `torn` when the last one lacks its newline
std::vector<std::string> lines_of(const std::string& text, bool& torn) {
  std::vector<std::string> lines;
  size_t pos = 0;
  torn = false;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      torn = true;
      break;
    }
    std::string line = text.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    pos = nl + 1;
  }
  return lines;
}

std::string at_line(const std::string& source, size_t line_no) { return source + ":" + std::to_string(line_no) + ": "; }

}  // namespace

double run_cost(double score, bool maximise, const std::vector<std::string>& flags) {
  if (std::find(flags.begin(), flags.end(), "major_failure") != flags.end()) return std::numeric_limits<double>::infinity();
  return maximise ? -score : score;
}

std::string design_hash(const std::string& design_text) { return fnv1a64_hex(design_text); }

std::string format_run_row(const RunRecord& r) {
  return std::to_string(r.order) + "," + csv_field(r.task) + "," + csv_field(r.environment) + "," + csv_field(r.method) + "," +
         std::to_string(r.run_index) + "," + std::to_string(r.seed) + "," + format_number(r.score) + "," + format_number(r.cost) + "," +
         csv_field(join_flags(r.flags)) + "," + r.design_hash + "," + csv_field(r.version);
}

Expected<std::vector<RunRecord>> parse_runs_csv(const std::string& text, const std::string& source, bool* torn_out) {
  bool torn = false;
  const auto lines = lines_of(text, torn);
  if (torn_out) *torn_out = torn;
  std::vector<RunRecord> runs;
  if (lines.empty()) {
    if (torn && text != std::string(kRunsHeader).substr(0, text.size()))
      return Error{source + ":1: not a runs.csv (expected the header " + std::string(kRunsHeader) + ")"};
    return runs;
  }
  if (lines[0] != kRunsHeader) return Error{source + ":1: not a runs.csv (expected the header " + std::string(kRunsHeader) + ")"};
  std::vector<std::string> f;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = at_line(source, i + 1);
    if (!split_csv_line(lines[i], f) || f.size() != 11) return Error{where + "corrupted row: expected 11 fields (" + std::string(kRunsHeader) + ")"};
    RunRecord r;
    auto order = parse_positive(f[0]);
    auto run_index = parse_positive(f[4]);
    auto seed = parse_seed(f[5]);
    auto score = parse_number(f[6]);
    auto cost = parse_number(f[7]);
    if (!order) return Error{where + "order \"" + f[0] + "\": expected a positive integer"};
    if (!run_index) return Error{where + "run_index \"" + f[4] + "\": expected a positive integer"};
    if (!seed) return Error{where + "seed \"" + f[5] + "\": expected an unsigned integer"};
    if (!score) return Error{where + "score \"" + f[6] + "\": expected a number"};
    if (!cost) return Error{where + "cost \"" + f[7] + "\": expected a number or inf"};
    r.order = *order;
    r.task = f[1];
    r.environment = f[2];
    r.method = f[3];
    r.run_index = *run_index;
    r.seed = *seed;
    r.score = *score;
    r.cost = *cost;
    std::stringstream flags(f[8]);
    for (std::string flag; std::getline(flags, flag, ';');)
      if (!flag.empty()) r.flags.push_back(flag);
    r.design_hash = f[9];
    r.version = f[10];
    runs.push_back(std::move(r));
  }
  return runs;
}

Expected<std::unique_ptr<RunsWriter>> RunsWriter::open(const std::string& path, std::vector<RunRecord>* existing) {
  long keep = 0;
  bool exists = false;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      exists = true;
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      bool torn = false;
      auto runs = parse_runs_csv(text, path, &torn);
      if (!runs) return runs.error();
      // rfind gives npos for a torn header alone, and npos + 1 == 0 keeps nothing
      keep = static_cast<long>(torn ? text.rfind('\n') + 1 : text.size());
      if (existing) *existing = std::move(*runs);
    }
  }
  if (exists && ::truncate(path.c_str(), keep) != 0)
    return Error{path + ": cannot cut the torn last row: " + std::strerror(errno)};
  std::FILE* file = std::fopen(path.c_str(), "ab");
  if (!file) return Error{path + ": cannot write: " + std::strerror(errno)};
  std::unique_ptr<RunsWriter> w(new RunsWriter(file, path));
  if (keep == 0) {
    const std::string header = std::string(kRunsHeader) + "\n";
    if (std::fwrite(header.data(), 1, header.size(), file) != header.size() || std::fflush(file) != 0 || ::fsync(::fileno(file)) != 0)
      return Error{path + ": cannot write: " + std::strerror(errno)};
  }
  return w;
}

RunsWriter::~RunsWriter() {
  if (file_) std::fclose(file_);
}

Expected<bool> RunsWriter::append(const RunRecord& run) {
  const std::string line = format_run_row(run) + "\n";
  // one row per write, synced: after kill -9 or a power cut every returned row is on disk
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0)
    return Error{path_ + ": cannot append: " + std::strerror(errno)};
  return true;
}

std::string schedule_csv(const std::vector<ScheduledRun>& schedule) {
  std::string out = std::string(kScheduleHeader) + "\n";
  for (const ScheduledRun& r : schedule)
    out += std::to_string(r.order) + "," + csv_field(r.task) + "," + csv_field(r.environment) + "," + std::to_string(r.round) + "," +
           csv_field(r.method) + "," + std::to_string(r.run_index) + "," + std::to_string(r.seed) + "\n";
  return out;
}

Expected<std::vector<ScheduledRun>> parse_schedule_csv(const std::string& text, const std::string& source) {
  bool torn = false;
  const auto lines = lines_of(text, torn);
  if (lines.empty() || lines[0] != kScheduleHeader)
    return Error{source + ":1: not a schedule (expected the header " + std::string(kScheduleHeader) + ")"};
  if (torn) return Error{at_line(source, lines.size() + 1) + "incomplete last line"};
  std::vector<ScheduledRun> out;
  std::vector<std::string> f;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = at_line(source, i + 1);
    if (!split_csv_line(lines[i], f) || f.size() != 7) return Error{where + "expected 7 fields (" + std::string(kScheduleHeader) + ")"};
    auto order = parse_positive(f[0]);
    auto round = parse_positive(f[3], 0);
    auto run_index = parse_positive(f[5]);
    auto seed = parse_seed(f[6]);
    if (!order || !round || !run_index || !seed) return Error{where + "expected integers for order, round, run_index and seed"};
    out.push_back({*order, f[1], f[2], *round, f[4], *run_index, *seed});
  }
  return out;
}

std::string designs_csv(const std::vector<DesignRow>& rows) {
  std::string out = std::string(kDesignsHeader) + "\n";
  for (const DesignRow& r : rows)
    out += csv_field(r.method) + "," + csv_field(r.task) + "," + csv_field(r.kind) + "," + csv_field(r.source) + "," + r.design_hash + "," +
           csv_field(r.design, true) + "\n";
  return out;
}

Expected<std::vector<DesignRow>> parse_designs_csv(const std::string& text, const std::string& source) {
  bool torn = false;
  const auto lines = lines_of(text, torn);
  if (lines.empty() || lines[0] != kDesignsHeader)
    return Error{source + ":1: not a designs.csv (expected the header " + std::string(kDesignsHeader) + ")"};
  if (torn) return Error{at_line(source, lines.size() + 1) + "incomplete last line"};
  std::vector<DesignRow> out;
  std::vector<std::string> f;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = at_line(source, i + 1);
    if (!split_csv_line(lines[i], f) || f.size() != 6) return Error{where + "expected 6 fields (" + std::string(kDesignsHeader) + ")"};
    DesignRow r{f[0], f[1], f[2], f[3], f[4], f[5]};
    if (design_hash(r.design) != r.design_hash)
      return Error{where + "design_hash " + r.design_hash + " does not match the design text (" + design_hash(r.design) + "): the row was edited"};
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace automode
