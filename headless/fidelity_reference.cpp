#include "headless/fidelity_reference.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/util/csv.h"
#include "core/util/number_format.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "tasks/task_catalog.h"

namespace automode::cli {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// A CSV file read as rows of named columns; `place(line)` is "FILE:LINE".
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::pair<int, std::vector<std::string>>> rows;  // (line number, fields)

  std::string place(int line) const { return path + ":" + std::to_string(line); }
  int column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (lower(header[i]) == name) return static_cast<int>(i);
    return -1;
  }
  int required(const std::string& name, const std::string& why) const {
    const int c = column(name);
    if (c < 0) throw UsageError(place(1) + ": no column \"" + name + "\" in the header (" + why + ")");
    return c;
  }
};

CsvTable read_table(const std::string& path) {
  CsvTable t;
  t.path = path;
  std::istringstream in{std::string(without_utf8_bom(read_file(path)))};
  std::string line;
  int number = 0;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trimmed(line).empty()) continue;
    if (!split_csv_line(line, fields)) throw UsageError(t.place(number) + ": unterminated quote");
    for (std::string& f : fields) f = trimmed(f);
    if (t.header.empty()) {
      if (number != 1) throw UsageError(t.place(number) + ": the header must be the first line");
      t.header = fields;
      continue;
    }
    if (fields.size() != t.header.size())
      throw UsageError(t.place(number) + ": " + std::to_string(fields.size()) + " fields where the header has " +
                       std::to_string(t.header.size()));
    t.rows.emplace_back(number, fields);
  }
  if (t.header.empty()) throw UsageError(path + ": empty file (expected a header line)");
  return t;
}

// reference task name (lower case) → the task it runs on here
std::map<std::string, std::string> task_file_map(const std::vector<std::string>& specs) {
  std::map<std::string, std::string> out;
  for (const std::string& s : specs) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw UsageError("--task-file " + s + ": expected ID=PATH (the reference's task id, then a task file)");
    out[lower(trimmed(s.substr(0, eq)))] = trimmed(s.substr(eq + 1));
  }
  return out;
}

struct ParsedFsm {
  std::string text;
  Design design;
};

ParsedFsm parse_fsm_at(const std::string& text, const std::string& place) {
  auto read = read_fsm(text);
  if (!read) throw UsageError(place + ": FSM \"" + text + "\": " + read.error().message);
  return {write_fsm(read->fsm), Design::from_fsm(read->fsm)};
}

// id → raw FSM text and the place it was read from
std::map<std::string, std::pair<std::string, std::string>> read_fsm_list(const std::string& path) {
  const CsvTable t = read_table(path);
  const int id = t.required("id", "an FSM list has columns id,fsm");
  const int fsm = t.required("fsm", "an FSM list has columns id,fsm");
  std::map<std::string, std::pair<std::string, std::string>> out;
  for (const auto& [line, f] : t.rows) {
    if (f[id].empty()) throw UsageError(t.place(line) + ": empty id");
    if (!out.emplace(f[id], std::make_pair(f[fsm], t.place(line))).second)
      throw UsageError(t.place(line) + ": id \"" + f[id] + "\" listed twice");
  }
  return out;
}

}  // namespace

ReferenceSet read_reference(const ReferenceInput& in) {
  const CsvTable t = read_table(in.reference);
  const int task_col = t.required("task", "columns task,fsm,seed,score or task,id,seed,score");
  const int seed_col = t.required("seed", "columns task,fsm,seed,score or task,id,seed,score");
  const int score_col = t.required("score", "columns task,fsm,seed,score or task,id,seed,score");
  const int fsm_col = t.column("fsm"), id_col = t.column("id");
  if (fsm_col < 0 && id_col < 0)
    throw UsageError(t.place(1) + ": no column \"fsm\" (the FSM string) nor \"id\" (with --fsm-list FILE.csv)");
  std::map<std::string, std::pair<std::string, std::string>> listed;
  if (fsm_col < 0) {
    if (in.fsm_list.empty())
      throw UsageError(t.place(1) + ": column \"id\" without \"fsm\": give the FSMs with --fsm-list FILE.csv (id,fsm)");
    listed = read_fsm_list(in.fsm_list);
  }
  const std::map<std::string, std::string> files = task_file_map(in.task_files);
  const std::vector<std::string> builtins = builtin_task_ids();
  std::set<std::string> only;
  for (const std::string& o : in.only_tasks) only.insert(lower(o));

  ReferenceSet out;
  std::map<std::string, size_t> task_index;                 // lower-case name → tasks
  std::map<std::string, ParsedFsm> parsed;                  // raw text → canonical
  std::map<std::pair<size_t, std::string>, size_t> pair_index;  // (task, canonical FSM) → pairs
  std::map<std::string, std::string> fsm_ids;               // canonical FSM → id, when the file has no id column
  std::set<std::pair<size_t, long>> seeds_seen;             // (pair, seed)
  for (const auto& [line, f] : t.rows) {
    const std::string place = t.place(line);
    const std::string key = lower(f[task_col]);
    if (!only.empty() && !only.count(key)) continue;
    auto ti = task_index.find(key);
    if (ti == task_index.end()) {
      ReferenceTask task;
      task.name = f[task_col];
      if (auto file = files.find(key); file != files.end()) {
        task.source = file->second;
        auto def = find_task(file->second);
        if (!def) throw UsageError("--task-file " + f[task_col] + "=" + file->second + ": " + def.error().message);
        task.definition = std::move(*def);
      } else if (std::find(builtins.begin(), builtins.end(), key) != builtins.end()) {
        task.source = key;
        task.definition = std::move(*find_task(key));
      } else {
        std::string known;
        for (const std::string& b : builtins) known += (known.empty() ? "" : ", ") + b;
        throw UsageError(place + ": unknown task \"" + f[task_col] + "\" (built-in ids: " + known +
                         "; or map it with --task-file " + f[task_col] + "=PATH)");
      }
      ti = task_index.emplace(key, out.tasks.size()).first;
      out.tasks.push_back(std::move(task));
    }
    std::string raw = fsm_col >= 0 ? f[fsm_col] : std::string();
    std::string raw_place = place;
    std::string id = id_col >= 0 ? f[id_col] : std::string();
    if (fsm_col < 0) {
      auto l = listed.find(id);
      if (l == listed.end())
        throw UsageError(place + ": id \"" + id + "\" is not in the FSM list " + in.fsm_list);
      raw = l->second.first;
      raw_place = l->second.second;
    }
    if (raw.empty()) throw UsageError(place + ": empty FSM");
    auto pf = parsed.find(raw);
    if (pf == parsed.end()) pf = parsed.emplace(raw, parse_fsm_at(raw, raw_place)).first;
    if (id.empty()) {
      auto known = fsm_ids.find(pf->second.text);
      if (known == fsm_ids.end()) known = fsm_ids.emplace(pf->second.text, "F" + std::to_string(fsm_ids.size() + 1)).first;
      id = known->second;
    }
    const auto seed = parse_integral(f[seed_col]);
    if (!seed || *seed < 0) throw UsageError(place + ": seed \"" + f[seed_col] + "\" is not a non-negative integer");
    const auto score = parse_real(f[score_col]);
    if (!score || !std::isfinite(*score)) throw UsageError(place + ": score \"" + f[score_col] + "\" is not a number");
    auto pi = pair_index.find({ti->second, pf->second.text});
    if (pi == pair_index.end()) {
      pi = pair_index.emplace(std::make_pair(ti->second, pf->second.text), out.pairs.size()).first;
      out.pairs.push_back({ti->second, id, pf->second.text, pf->second.design, {}});
    }
    if (!seeds_seen.insert({pi->second, *seed}).second)
      throw UsageError(place + ": seed " + f[seed_col] + " of " + f[task_col] + " " + id + " given twice");
    out.pairs[pi->second].scores.push_back(*score);
  }
  if (out.pairs.empty())
    throw UsageError(in.reference + (only.empty() ? ": no scores" : ": no scores of the tasks chosen with --only-task"));
  return out;
}

}  // namespace automode::cli
