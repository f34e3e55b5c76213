#include "experiments/study/runs_csv.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <tuple>

#include "core/util/csv.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// kRunsHeader's columns, by name
const std::array<const char*, 11> kColumns = {"order", "task",  "environment", "method",      "run_index", "seed",
                                              "score", "cost",  "flags",       "design_hash", "version"};

Error at(const std::string& source, int line, const std::string& what) {
  return Error{source + ":" + std::to_string(line) + ": " + what};
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// R writes NA, pandas nan, the runner nan; a spreadsheet may leave the cell empty
bool is_na(const std::string& token) {
  const std::string t = lower(token);
  return t.empty() || t == "na" || t == "nan";
}

std::optional<double> parse_signed_infinity(const std::string& token) {
  const std::string t = lower(token);
  if (t == "inf" || t == "+inf" || t == "infinity" || t == "+infinity") return kInf;
  if (t == "-inf" || t == "-infinity") return -kInf;
  return std::nullopt;
}

std::optional<double> parse_score_or_cost(const std::string& token) {
  if (is_na(token)) return kNan;
  if (auto inf = parse_signed_infinity(token)) return inf;
  return parse_real(token);
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_shortest(v);
}

std::optional<int> parse_count(const std::string& s) {
  const auto v = parse_integral(s);
  if (!v || *v < 0 || *v > 1000000000) return std::nullopt;
  return static_cast<int>(*v);
}

}  // namespace

bool RunRecord::major_failure() const {
  return (std::isinf(cost) && cost > 0) || std::find(flags.begin(), flags.end(), "major_failure") != flags.end();
}

double run_cost(double score, Direction direction, const std::vector<std::string>& flags) {
  if (std::find(flags.begin(), flags.end(), "major_failure") != flags.end()) return kInf;
  return cost_of_score(score, direction);
}

std::string format_run_row(const RunRecord& r) {
  return std::to_string(r.order) + "," + csv_field(r.task) + "," + csv_field(r.environment) + "," + csv_field(r.method) + "," +
         std::to_string(r.run_index) + "," + std::to_string(r.seed) + "," + format_number(r.score) + "," + format_number(r.cost) + "," +
         csv_field(join_flags(r.flags)) + "," + csv_field(r.design_hash) + "," + csv_field(r.version);
}

Expected<RunsCsv> parse_runs_csv(const std::string& file_text, const std::string& source) {
  const std::string_view text = without_utf8_bom(file_text);
  const size_t bom = file_text.size() - text.size();
  RunsCsv out;
  std::vector<int> column(kColumns.size(), -1);
  size_t n_fields = 0;
  std::map<std::tuple<std::string, std::string, std::string, int>, int> seen;
  int line_no = 0;
  std::vector<std::string> fields;
  for (size_t pos = 0; pos < text.size();) {
    size_t end = text.find('\n', pos);
    const bool terminated = end != std::string::npos;
    if (!terminated) end = text.size();
    std::string line(text.substr(pos, end - pos));
    const size_t line_start = pos;
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // the writer ends every row with its newline: a last line without one was cut by a kill
    if (!terminated && !out.has_header && line == kRunsHeader) {  // the header alone, its newline cut
      out.has_header = true;
      out.canonical_header = bom == 0;
      out.torn = true;
      out.complete_bytes = bom + line_start;
      return out;
    }
    if (!terminated) {
      const bool header_prefix = !out.has_header && std::string_view(kRunsHeader).substr(0, line.size()) == line;
      if (out.has_header || header_prefix) {
        out.torn = true;
        out.complete_bytes = bom + line_start;
        if (out.has_header && line.find_first_not_of(" \t") != std::string::npos)
          out.warnings.push_back(source + ":" + std::to_string(line_no) + ": unfinished last line left out");
        return out;
      }
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!split_csv_line(line, fields)) return at(source, line_no, "unterminated quoted field");
    if (!out.has_header) {
      for (size_t c = 0; c < kColumns.size(); ++c) {
        auto it = std::find(fields.begin(), fields.end(), kColumns[c]);
        if (it == fields.end())
          return at(source, line_no, std::string("header lacks the column \"") + kColumns[c] + "\" (expected " +
                                         kRunsHeader + ")");
        column[c] = static_cast<int>(it - fields.begin());
      }
      n_fields = fields.size();
      out.has_header = true;
      out.canonical_header = bom == 0 && line == kRunsHeader && terminated;
      continue;
    }
    if (fields.size() != n_fields)
      return at(source, line_no, std::to_string(fields.size()) + " fields, the header has " + std::to_string(n_fields));
    auto field = [&](size_t c) -> const std::string& { return fields[static_cast<size_t>(column[c])]; };
    RunRecord r;
    r.line = line_no;
    const auto order = parse_count(field(0));
    if (!order) return at(source, line_no, "order: \"" + field(0) + "\" is not a whole number ≥ 0");
    r.order = *order;
    r.task = field(1);
    r.environment = field(2);
    r.method = field(3);
    for (size_t c : {1, 2, 3})
      if (field(c).empty()) return at(source, line_no, std::string(kColumns[c]) + " is empty");
    const auto run_index = parse_count(field(4));
    if (!run_index) return at(source, line_no, "run_index: \"" + field(4) + "\" is not a whole number ≥ 0");
    r.run_index = *run_index;
    const auto seed = parse_uint64(field(5));
    if (!seed) return at(source, line_no, "seed: \"" + field(5) + "\" is not an unsigned 64-bit integer");
    r.seed = *seed;
    const auto score = parse_score_or_cost(field(6));
    if (!score) return at(source, line_no, "score: \"" + field(6) + "\" is not a number");
    r.score = *score;
    const auto cost = parse_score_or_cost(field(7));
    if (!cost || std::isnan(*cost) || *cost == -kInf) return at(source, line_no, "cost: \"" + field(7) + "\" is neither a number nor inf");
    r.cost = *cost;
    r.flags = split_flags(field(8));
    r.design_hash = field(9);
    r.version = field(10);
    const auto key = std::make_tuple(r.environment, r.task, r.method, r.run_index);
    if (auto it = seen.find(key); it != seen.end())
      return at(source, line_no, "a second run of " + r.method + " on " + r.task + " in " + r.environment +
                                     " with run_index " + std::to_string(r.run_index) + " (the first is on line " +
                                     std::to_string(it->second) + ")");
    seen[key] = line_no;
    out.runs.push_back(std::move(r));
  }
  out.complete_bytes = file_text.size();
  return out;
}

Expected<RunsCsv> read_runs_csv(const std::string& path) {
  auto text = read_text_file(path, path + ": cannot read the file");
  if (!text) return text.error();
  return parse_runs_csv(*text, path);
}

Expected<std::unique_ptr<RunsWriter>> RunsWriter::open(const std::string& path, std::vector<RunRecord>* existing) {
  size_t keep = 0;
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (exists) {
    auto runs = read_runs_csv(path);
    if (!runs) return runs.error();
    if (runs->has_header && !runs->canonical_header)
      return Error{path + ":1: the header is not " + std::string(kRunsHeader) +
                   " in that order: the file was rewritten by another program, so rows cannot be appended to it"};
    keep = runs->has_header ? runs->complete_bytes : 0;
    if (existing) *existing = std::move(runs->runs);
    if (::truncate(path.c_str(), static_cast<off_t>(keep)) != 0)
      return Error{path + ": cannot cut the torn last row: " + std::strerror(errno)};
  }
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

}  // namespace automode
