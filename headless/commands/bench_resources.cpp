#include "headless/commands/bench_resources.h"

#include <sstream>
#include <stdexcept>

#include "core/util/csv.h"
#include "headless/cli_error.h"
#include "simulation/design.h"

namespace automode::cli {

std::string_view bench_resource(std::string_view name) {
  for (const auto& f : embedded_bench_files())
    if (f.name == name) return f.text;
  throw std::logic_error("resources/bench/" + std::string(name) + " is not compiled in");
}

std::vector<ListedFsm> parse_fsm_list(std::string_view text, const std::string& origin) {
  std::istringstream in{std::string(text)};
  std::string line;
  std::vector<std::string> fields;
  int id_col = -1, source_col = -1, fsm_col = -1, width = 0;
  std::vector<ListedFsm> out;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
    if (line.empty()) continue;
    const std::string where = origin + ":" + std::to_string(line_no);
    if (!split_csv_line(line, fields)) throw UsageError(where + ": unterminated quote");
    if (id_col < 0) {
      for (int k = 0; k < static_cast<int>(fields.size()); ++k) {
        if (fields[k] == "id") id_col = k;
        if (fields[k] == "source" || fields[k] == "kind") source_col = k;
        if (fields[k] == "fsm") fsm_col = k;
      }
      if (id_col < 0 || fsm_col < 0) throw UsageError(where + ": the header needs the columns id and fsm, found '" + line + "'");
      width = static_cast<int>(fields.size());
      continue;
    }
    if (static_cast<int>(fields.size()) != width)
      throw UsageError(where + ": " + std::to_string(fields.size()) + " fields, the header has " + std::to_string(width));
    ListedFsm f{fields[id_col], source_col >= 0 ? fields[source_col] : "", fields[fsm_col]};
    if (f.id.empty()) throw UsageError(where + ": empty id");
    for (const auto& other : out)
      if (other.id == f.id) throw UsageError(where + ": id '" + f.id + "' appears twice");
    auto design = parse_design(f.fsm);
    if (!design || design->kind != Design::Kind::Fsm)
      throw UsageError(where + ": fsm of '" + f.id + "': " + (design ? "not an FSM string" : design.error().message));
    out.push_back(std::move(f));
  }
  if (out.empty()) throw UsageError(origin + ": no FSM listed");
  return out;
}

}  // namespace automode::cli
