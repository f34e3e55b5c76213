#include "experiments/study/study_record.h"

#include <algorithm>
#include <charconv>

#include "core/util/fnv1a.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

std::optional<int> parse_positive(const std::string& s, int lo = 1) {
  auto v = parse_integral(s);
  if (!v || *v < lo || *v > 1000000000) return std::nullopt;
  return static_cast<int>(*v);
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

std::string design_hash(const std::string& design_text) { return fnv1a64_hex(design_text); }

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
    auto seed = parse_uint64(f[6]);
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
