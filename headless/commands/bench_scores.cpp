#include "headless/commands/bench_scores.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/statistics/mann_whitney.h"
#include "core/util/csv.h"
#include "core/util/number_format.h"
#include "core/version.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/commands/bench_resources.h"
#include "headless/design_input.h"
#include "headless/evaluation_report.h"

namespace automode::cli {

namespace {

constexpr const char* kScoresHeader = "task,fsm_id,seed,score";

// OUT.json beside OUT.csv: what made the scores
std::string sidecar_path(const std::string& out) {
  std::filesystem::path p(out);
  p.replace_extension(".json");
  return p.string() == out ? out + ".json" : p.string();
}

}  // namespace

int run_scores(const ScoresOptions& o) {
  const std::string origin = o.fsm_list.empty() ? "resources/bench/scores-suite.csv" : o.fsm_list;
  const auto fsms = parse_fsm_list(o.fsm_list.empty() ? std::string(bench_resource("scores-suite.csv")) : read_file(o.fsm_list),
                                   origin);
  std::ostringstream csv;
  csv << kScoresHeader << "\n";
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& f : fsms) listed.push_back({{"id", f.id}, {"source", f.source}, {"fsm", f.fsm}});
  for (const auto& name : o.tasks) {
    const TaskDefinition task = load_task(name);
    const World world(task);
    for (const auto& f : fsms) {
      DesignInput in;
      in.fsm = f.fsm;
      const auto results = run_seeds(world, load_design(in).design, 1, o.runs, o.jobs, true, "scores " + task.id + " " + f.id);
      // the task as named on the command line, so that a file made by evaluate compares equal
      for (const auto& r : results)
        csv << csv_field(name) << "," << csv_field(f.id) << "," << r.seed << "," << format_shortest(r.score) << "\n";
    }
  }
  if (o.out.empty()) {
    std::cout << csv.str();
    return kExitOk;
  }
  const nlohmann::json meta{{"version", kAutomodeVersion},
                            {"made_by", "automode bench --scores"},
                            {"first_seed", 1},
                            {"runs", o.runs},
                            {"tasks", o.tasks},
                            {"fsm_list", origin},
                            {"fsms", listed},
                            {"physics", physics_settings_json(SimulationOptions{})}};
  write_file_atomically(o.out, csv.str());
  write_file_atomically(sidecar_path(o.out), meta.dump(2) + "\n");
  std::cerr << "wrote " << o.out << " (" << o.tasks.size() * fsms.size() * static_cast<size_t>(o.runs) << " runs) and "
            << sidecar_path(o.out) << "\n";
  return kExitOk;
}

namespace {

using Key = std::pair<std::string, std::string>;  // task, fsm_id

struct ScoreTable {
  std::vector<Key> order;  // first appearance
  std::map<Key, std::vector<double>> scores;
};

ScoreTable read_scores(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<std::string> header, fields;
  if (!std::getline(in, line)) throw UsageError(path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (!split_csv_line(line, header)) throw UsageError(path + ":1: unterminated quote");
  int col[4];
  const char* names[4] = {"task", "fsm_id", "seed", "score"};
  for (int k = 0; k < 4; ++k) {
    auto it = std::find(header.begin(), header.end(), names[k]);
    if (it == header.end()) throw UsageError(path + ":1: no column '" + names[k] + "' (expected " + kScoresHeader + ")");
    col[k] = static_cast<int>(it - header.begin());
  }
  ScoreTable t;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (!split_csv_line(line, fields) || fields.size() != header.size())
      throw UsageError(where + ": expected " + std::to_string(header.size()) + " fields");
    const auto score = parse_real(fields[col[3]]);
    if (!score || std::isnan(*score)) throw UsageError(where + ": score '" + fields[col[3]] + "' is not a number");
    // task ids match case-insensitively, as on the command line
    std::string task = fields[col[0]];
    std::transform(task.begin(), task.end(), task.begin(), [](unsigned char c) { return std::tolower(c); });
    const Key key{task, fields[col[1]]};
    auto [it, fresh] = t.scores.try_emplace(key);
    if (fresh) t.order.push_back(key);
    it->second.push_back(*score);
  }
  if (t.order.empty()) throw UsageError(path + ": no scores");
  return t;
}

struct Comparison {
  Key key;
  size_t n_before = 0, n_after = 0;
  double median_before = 0, median_after = 0;
  std::optional<double> relative;  ///< (after − before)/|before|; none when the median before is 0
  double absolute_tolerance = 0;   ///< used when `relative` is none
  double p_value = 1;
  std::string verdict;
  bool failed = false;
};

std::string percent(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%+.2f%%", 100 * x);
  return s;
}

}  // namespace

int compare_scores(const CompareOptions& o) {
  const ScoreTable before = read_scores(o.before), after = read_scores(o.after);
  // a task's spread: the range of all its scores before, over every FSM (the scale of a zero median)
  std::map<std::string, std::pair<double, double>> range;
  for (const auto& [key, v] : before.scores) {
    auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    auto [it, fresh] = range.try_emplace(key.first, *lo, *hi);
    if (!fresh) it->second = {std::min(it->second.first, *lo), std::max(it->second.second, *hi)};
  }
  std::vector<Comparison> rows;
  for (const auto& key : before.order) {
    Comparison c;
    c.key = key;
    const auto& b = before.scores.at(key);
    c.n_before = b.size();
    c.median_before = median_of(b);
    auto found = after.scores.find(key);
    if (found == after.scores.end()) {
      c.verdict = "missing in AFTER";
      c.failed = true;
      rows.push_back(c);
      continue;
    }
    const auto& a = found->second;
    c.n_after = a.size();
    c.median_after = median_of(a);
    const double diff = c.median_after - c.median_before;
    bool median_moved = false;
    if (c.median_before != 0) {
      c.relative = diff / std::fabs(c.median_before);
      median_moved = std::fabs(*c.relative) > o.median_tolerance;
    } else {
      const auto [lo, hi] = range.at(key.first);
      c.absolute_tolerance = o.median_tolerance * (hi - lo);
      median_moved = std::fabs(diff) > c.absolute_tolerance;
    }
    c.p_value = mann_whitney(b, a).p_value;
    const bool distribution_moved = c.p_value < o.alpha;
    c.failed = median_moved || distribution_moved;
    c.verdict = !c.failed ? "ok" : median_moved && distribution_moved ? "median and distribution moved"
                                 : median_moved                       ? "median moved"
                                                                      : "distribution moved";
    rows.push_back(c);
  }
  int failures = 0;
  for (const auto& c : rows) failures += c.failed;
  std::vector<std::string> only_after;
  for (const auto& key : after.order)
    if (!before.scores.count(key)) only_after.push_back(key.first + "/" + key.second);

  if (o.json) {
    nlohmann::json j{{"version", kAutomodeVersion},
                     {"before", o.before},
                     {"after", o.after},
                     {"median_tolerance", o.median_tolerance},
                     {"alpha", o.alpha},
                     {"test", "two-sided Mann-Whitney U, normal approximation with ties and continuity corrections "
                              "(R: wilcox.test(before, after, exact = FALSE))"},
                     {"pairs", nlohmann::json::array()},
                     {"only_in_after", only_after},
                     {"failed", failures},
                     {"passed", failures == 0}};
    for (const auto& c : rows) {
      nlohmann::json r{{"task", c.key.first},       {"fsm_id", c.key.second},         {"n_before", c.n_before},
                       {"n_after", c.n_after},      {"median_before", c.median_before}, {"median_after", c.median_after},
                       {"p_value", c.p_value},      {"verdict", c.verdict}};
      r["relative_difference"] = c.relative ? nlohmann::json(*c.relative) : nlohmann::json(nullptr);
      if (!c.relative) r["absolute_tolerance"] = c.absolute_tolerance;
      j["pairs"].push_back(r);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%-12s %-10s %5s %5s %14s %14s %18s %10s  %s\n", "task", "fsm_id", "n_bef", "n_aft", "median_before",
                "median_after", "median_change", "p_value", "verdict");
    for (const auto& c : rows) {
      const std::string change = c.n_after == 0 ? "-"
                                 : c.relative   ? percent(*c.relative)
                                                : "n/a (|d| <= " + format_stream_default(c.absolute_tolerance) + ")";
      std::printf("%-12s %-10s %5zu %5zu %14.6g %14.6g %18s %10.3g  %s\n", c.key.first.c_str(), c.key.second.c_str(),
                  c.n_before, c.n_after, c.median_before, c.median_after, change.c_str(), c.p_value, c.verdict.c_str());
    }
    for (const auto& k : only_after) std::printf("only in AFTER (not compared): %s\n", k.c_str());
    // under no change, each pair's test still fails with probability alpha
    std::printf("%zu pairs, %d failed (median tolerance %g%%, alpha %g: %.2f chance failures expected): %s\n",
                rows.size(), failures, 100 * o.median_tolerance, o.alpha, o.alpha * static_cast<double>(rows.size()),
                failures ? "FAILED" : "passed");
  }
  return failures ? kExitCheckFailed : kExitOk;
}

}  // namespace automode::cli
