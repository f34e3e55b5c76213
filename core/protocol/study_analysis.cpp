#include "core/protocol/study_analysis.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "core/protocol/study.h"
#include "core/protocol/study_record.h"
#include "core/protocol/study_snapshot.h"
#include "core/statistics/distributions.h"
#include "core/statistics/friedman.h"
#include "core/statistics/friedman_replicates.h"
#include "core/statistics/ranks.h"
#include "core/util/csv.h"
#include "core/util/json_document.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const std::array<const char*, 11> kColumns = {"order", "task",  "environment", "method",      "run_index", "seed",
                                              "score", "cost",  "flags",       "design_hash", "version"};

Error at(const std::string& source, int line, const std::string& what) {
  return Error{source + ":" + std::to_string(line) + ": " + what};
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_na(const std::string& token) {
  const std::string t = lower(token);
  return t.empty() || t == "na" || t == "nan";
}

bool is_plus_inf(const std::string& token) {
  const std::string t = lower(token);
  return t == "inf" || t == "+inf" || t == "infinity" || t == "+infinity";
}

bool has_flag(const std::string& flags, const std::string& flag) {
  std::stringstream s(flags);
  std::string item;
  while (std::getline(s, item, ';'))
    if (item == flag) return true;
  return false;
}

std::string quote_csv(const std::string& s) { return csv_field(s); }

// `preferred` first (those present), then the rest in order of first appearance
std::vector<std::string> ordered(const std::vector<std::string>& seen, const std::vector<std::string>& preferred) {
  std::vector<std::string> out;
  for (const std::string& p : preferred)
    if (std::find(seen.begin(), seen.end(), p) != seen.end() && std::find(out.begin(), out.end(), p) == out.end())
      out.push_back(p);
  for (const std::string& s : seen)
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  return out;
}

void note(std::vector<std::string>& seen, const std::string& v) {
  if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
}

double finite_or_nan(double v) { return std::isfinite(v) ? v : kNan; }

// index of each (environment, task, method, run_index) run
using RunKey = std::tuple<std::string, std::string, std::string, int>;

struct Block {
  std::string task;
  int run_index = 0;
  std::vector<size_t> runs;  // one per method, in method order
};

// complete blocks of one environment in (task order, run index) order; incomplete ones into `dropped`
std::vector<Block> complete_blocks(const StudyAnalysis& a, const std::string& env, const std::vector<std::string>& methods,
                                   const std::map<RunKey, size_t>& index, std::vector<DroppedBlock>& dropped) {
  std::vector<Block> blocks;
  for (const std::string& task : a.tasks) {
    std::set<int> run_indices;
    for (const StudyRun& r : a.runs)
      if (r.environment == env && r.task == task) run_indices.insert(r.run_index);
    for (int ri : run_indices) {
      Block b{task, ri, {}};
      DroppedBlock d{env, task, ri, {}};
      for (const std::string& m : methods) {
        auto it = index.find({env, task, m, ri});
        if (it == index.end()) d.missing.push_back(m);
        else b.runs.push_back(it->second);
      }
      if (d.missing.empty()) blocks.push_back(std::move(b));
      else dropped.push_back(std::move(d));
    }
  }
  return blocks;
}

double ranking_cost(const StudyRun& r) { return r.major_failure ? kInf : r.cost; }

// fills the test fields of `out` from a Friedman result over `b` blocks
void finish(RankAnalysis& out, const FriedmanResult& f, int b, double alpha) {
  out.b = b;
  out.rank_sums = f.rank_sums;
  out.rank_sums.resize(static_cast<size_t>(out.k), kNan);
  out.sum_sq_ranks = f.sum_sq_ranks;
  out.expected_ranks.clear();
  for (double r : out.rank_sums) out.expected_ranks.push_back(b > 0 ? r / b : kNan);
  out.defined = f.defined && out.k >= 2;
  out.statistic = out.defined ? f.statistic : kNan;
  out.p_value = out.defined ? f.p_value : kNan;
  out.df = std::max(out.k - 1, 0);
  out.t_df = std::max(b - 1, 0) * out.df;
  out.t_quantile = out.t_df > 0 ? student_t_quantile(1 - alpha / 2, out.t_df) : kNan;
  out.critical_difference = (b >= 2 && out.k >= 2) ? finite_or_nan(conover_keep(f, b, alpha).critical_difference) : kNan;
  out.cd_expected_rank = b > 0 ? out.critical_difference / b : kNan;
}

}  // namespace

std::vector<size_t> RankAnalysis::by_expected_rank() const {
  std::vector<size_t> order(expected_ranks.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return expected_ranks[x] < expected_ranks[y]; });
  return order;
}

const BoxSummary* StudyAnalysis::box(const std::string& environment, const std::string& task,
                                     const std::string& method) const {
  for (const BoxSummary& b : boxes)
    if (b.environment == environment && b.task == task && b.method == method) return &b;
  return nullptr;
}

Expected<std::vector<StudyRun>> parse_study_runs(const std::string& file_text, const std::string& source,
                                                 std::vector<std::string>* warnings) {
  const std::string_view text = without_utf8_bom(file_text);
  std::vector<StudyRun> runs;
  std::vector<int> column(kColumns.size(), -1);
  size_t n_fields = 0;
  std::map<RunKey, int> seen;
  int line_no = 0;
  bool header = false;
  for (size_t pos = 0; pos < text.size();) {
    size_t end = text.find('\n', pos);
    const bool terminated = end != std::string::npos;
    if (!terminated) end = text.size();
    std::string line(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    // the runner ends every row with its newline: a last line without one was cut by a kill
    if (!terminated && header) {
      if (warnings) warnings->push_back(source + ":" + std::to_string(line_no) + ": unfinished last line left out");
      break;
    }
    std::vector<std::string> split;
    if (!split_csv_line(line, split)) return at(source, line_no, "unterminated quoted field");
    const std::vector<std::string>* fields = &split;
    if (!header) {
      for (size_t c = 0; c < kColumns.size(); ++c) {
        auto it = std::find(fields->begin(), fields->end(), kColumns[c]);
        if (it == fields->end())
          return at(source, line_no, std::string("header lacks the column \"") + kColumns[c] + "\" (expected " +
                                         kStudyRunsHeader + ")");
        column[c] = static_cast<int>(it - fields->begin());
      }
      n_fields = fields->size();
      header = true;
      continue;
    }
    if (fields->size() != n_fields)
      return at(source, line_no, std::to_string(fields->size()) + " fields, the header has " + std::to_string(n_fields));
    auto field = [&](size_t c) -> const std::string& { return (*fields)[static_cast<size_t>(column[c])]; };
    StudyRun r;
    r.line = line_no;
    const auto order = parse_integral(field(0));
    if (!order || *order < 0) return at(source, line_no, "order: \"" + field(0) + "\" is not a whole number ≥ 0");
    r.order = *order;
    r.task = field(1);
    r.environment = field(2);
    r.method = field(3);
    for (size_t c : {1, 2, 3})
      if (field(c).empty()) return at(source, line_no, std::string(kColumns[c]) + " is empty");
    const auto run_index = parse_integral(field(4));
    if (!run_index || *run_index < 0 || *run_index > 1000000000)
      return at(source, line_no, "run_index: \"" + field(4) + "\" is not a whole number ≥ 0");
    r.run_index = static_cast<int>(*run_index);
    const std::string& seed = field(5);
    const auto [ptr, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), r.seed);
    if (seed.empty() || ec != std::errc() || ptr != seed.data() + seed.size())
      return at(source, line_no, "seed: \"" + seed + "\" is not an unsigned 64-bit integer");
    if (is_na(field(6))) {
      r.score = kNan;
    } else {
      const auto score = parse_real(field(6));
      if (!score) return at(source, line_no, "score: \"" + field(6) + "\" is not a number");
      r.score = *score;
    }
    r.flags = field(8);
    r.design_hash = field(9);
    r.version = field(10);
    if (is_plus_inf(field(7))) {
      r.cost = kInf;
    } else {
      const auto cost = parse_real(field(7));
      if (!cost) return at(source, line_no, "cost: \"" + field(7) + "\" is neither a number nor inf");
      r.cost = *cost;
    }
    r.major_failure = std::isinf(r.cost) || has_flag(r.flags, "major_failure");
    const RunKey key{r.environment, r.task, r.method, r.run_index};
    if (auto it = seen.find(key); it != seen.end())
      return at(source, line_no, "a second run of " + r.method + " on " + r.task + " in " + r.environment +
                                     " with run_index " + std::to_string(r.run_index) + " (the first is on line " +
                                     std::to_string(it->second) + ")");
    seen[key] = line_no;
    runs.push_back(std::move(r));
  }
  if (!header) return Error{source + ": empty file (expected the header " + std::string(kStudyRunsHeader) + ")"};
  return runs;
}

Expected<std::vector<StudyRun>> read_study_runs(const std::string& path, std::vector<std::string>* warnings) {
  auto text = read_text_file(path, path + ": cannot read the file");
  if (!text) return text.error();
  return parse_study_runs(*text, path, warnings);
}

Expected<StudyInfo> read_study_info(const std::string& path) {
  StudyInfo info;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return info;
  auto content = read_text_file(path);
  if (!content) return content.error();
  const nlohmann::json top = parse_json_or_discarded(*content);
  if (top.is_discarded() || !top.is_object()) return Error{path + ": not a JSON object"};
  info.found = true;
  // the runner's snapshot (core/protocol/study_snapshot.h) holds the study file under "study"
  const bool snapshot = top.contains("format") && top["format"].is_string() && top["format"] == kStudySnapshotFormat;
  if (snapshot && !top.contains("study")) return Error{path + ": a study run without its \"study\""};
  const nlohmann::json& j = snapshot ? top["study"] : top;
  if (!j.is_object()) return Error{path + ": study: not a JSON object"};
  if (snapshot && top.contains("version") && top["version"].is_string()) info.version = top["version"].get<std::string>();
  auto text = [](const nlohmann::json& v) -> std::string {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
    if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
    if (v.is_null()) return {};
    return v.dump();
  };
  if (j.contains("name")) info.name = text(j["name"]);
  if (j.contains("description")) info.description = text(j["description"]);
  if (j.contains("seed")) info.seed = text(j["seed"]);
  if (j.contains("format")) info.format = text(j["format"]);
  // tasks are built-in ids or files, known in runs.csv by their key (study_task_key)
  if (j.contains("tasks") && j["tasks"].is_array())
    for (const nlohmann::json& t : j["tasks"]) {
      if (t.is_string()) info.tasks.push_back(study_task_key(t.get<std::string>()));
      else if (t.is_object())
        for (const char* key : {"id", "name", "task"})
          if (t.contains(key) && t[key].is_string()) {
            info.tasks.push_back(t[key].get<std::string>());
            break;
          }
    }
  if (j.contains("methods") && j["methods"].is_array())
    for (const nlohmann::json& m : j["methods"])
      if (m.is_object() && m.contains("name") && m["name"].is_string()) info.methods.push_back(m["name"].get<std::string>());
  return info;
}

Expected<StudyAnalysis> analyze_study(std::vector<StudyRun> runs, const AnalysisOptions& options) {
  if (runs.empty()) return Error{"runs.csv holds no runs"};
  StudyAnalysis a;
  a.alpha = options.alpha;
  a.rank_within_task = options.rank_within_task;
  a.runs = std::move(runs);
  std::vector<std::string> envs, tasks, methods;
  for (const StudyRun& r : a.runs) {
    note(envs, r.environment);
    note(tasks, r.task);
    note(methods, r.method);
    note(a.versions, r.version);
  }
  // the robots' stand-ins first: they are the paper's headline results
  a.environments = ordered(envs, {"tracking-log", "pseudo-reality", "simulation"});
  a.tasks = ordered(tasks, options.tasks);
  a.methods = ordered(methods, options.methods);
  std::map<RunKey, size_t> index;
  for (size_t i = 0; i < a.runs.size(); ++i)
    index[{a.runs[i].environment, a.runs[i].task, a.runs[i].method, a.runs[i].run_index}] = i;

  a.run_rank.assign(a.runs.size(), kNan);
  if (options.rank_within_task) a.run_rank_within_task.assign(a.runs.size(), kNan);
  for (const std::string& env : a.environments) {
    RankAnalysis paired;
    paired.environment = env;
    for (const std::string& m : a.methods)
      if (std::any_of(a.runs.begin(), a.runs.end(), [&](const StudyRun& r) { return r.environment == env && r.method == m; }))
        paired.methods.push_back(m);
    paired.k = static_cast<int>(paired.methods.size());
    const std::vector<Block> blocks = complete_blocks(a, env, paired.methods, index, a.dropped);

    std::vector<std::vector<double>> rows;
    for (const Block& b : blocks) {
      std::vector<double> row;
      for (size_t i : b.runs) row.push_back(ranking_cost(a.runs[i]));
      const std::vector<double> ranks = rank_row(row);
      for (size_t j = 0; j < b.runs.size(); ++j) a.run_rank[b.runs[j]] = ranks[j];
      rows.push_back(std::move(row));
    }
    FriedmanResult f = friedman_test(rows);
    if (rows.empty()) f.rank_sums.assign(static_cast<size_t>(paired.k), 0.0);
    finish(paired, f, static_cast<int>(rows.size()), options.alpha);
    a.rankings.push_back(paired);

    if (!options.rank_within_task) continue;
    RankAnalysis within = paired;
    within.within_task = true;
    std::vector<ReplicateBlock> task_blocks;
    std::vector<std::vector<const Block*>> members;
    for (const std::string& task : a.tasks) {
      ReplicateBlock rb;
      std::vector<const Block*> used;
      for (const Block& b : blocks)
        if (b.task == task) {
          std::vector<double> row;
          for (size_t i : b.runs) row.push_back(ranking_cost(a.runs[i]));
          rb.push_back(std::move(row));
          used.push_back(&b);
        }
      if (rb.empty()) continue;
      task_blocks.push_back(std::move(rb));
      members.push_back(std::move(used));
    }
    ReplicateFriedman rf = friedman_replicates(task_blocks);
    for (size_t t = 0; t < members.size(); ++t)
      for (size_t r = 0; r < members[t].size(); ++r)
        for (size_t j = 0; j < members[t][r]->runs.size(); ++j)
          a.run_rank_within_task[members[t][r]->runs[j]] = rf.scaled_ranks[t][r][j];
    if (task_blocks.empty()) rf.test.rank_sums.assign(static_cast<size_t>(within.k), 0.0);
    finish(within, rf.test, static_cast<int>(task_blocks.size()), options.alpha);
    a.within_task.push_back(std::move(within));
  }

  for (const std::string& env : a.environments)
    for (const std::string& task : a.tasks)
      for (const std::string& m : a.methods) {
        BoxSummary s{env, task, m, {}, kNan, 0, 0};
        std::vector<double> scores;
        for (const StudyRun& r : a.runs) {
          if (r.environment != env || r.task != task || r.method != m) continue;
          ++s.runs;
          if (r.major_failure) ++s.failures;
          else scores.push_back(r.score);
        }
        if (s.runs == 0) continue;
        double sum = 0;
        int n = 0;
        for (double v : scores)
          if (!std::isnan(v)) sum += v, ++n;
        s.mean = n > 0 ? sum / n : kNan;
        s.stats = box_stats(std::move(scores));
        a.boxes.push_back(std::move(s));
      }
  return a;
}

std::string format_table_number(double v) {
  if (std::isnan(v)) return "NA";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_shortest(v);
}

std::string ranks_csv(const StudyAnalysis& a, bool within_task) {
  std::string out = "environment,method,rank_sum,expected_rank,cd,ci_low,ci_high\n";
  for (const RankAnalysis& r : within_task ? a.within_task : a.rankings)
    for (size_t j = 0; j < r.methods.size(); ++j)
      out += quote_csv(r.environment) + "," + quote_csv(r.methods[j]) + "," + format_table_number(r.rank_sums[j]) + "," +
             format_table_number(r.expected_ranks[j]) + "," + format_table_number(r.critical_difference) + "," +
             format_table_number(r.ci_low(j)) + "," + format_table_number(r.ci_high(j)) + "\n";
  return out;
}

std::string friedman_csv(const StudyAnalysis& a, bool within_task) {
  std::string out = "environment,k,b,statistic,df,p_value,cd_expected_rank,t_quantile\n";
  for (const RankAnalysis& r : within_task ? a.within_task : a.rankings)
    out += quote_csv(r.environment) + "," + std::to_string(r.k) + "," + std::to_string(r.b) + "," +
           format_table_number(r.statistic) + "," + std::to_string(r.df) + "," + format_table_number(r.p_value) + "," +
           format_table_number(r.cd_expected_rank) + "," + format_table_number(r.t_quantile) + "\n";
  return out;
}

std::string summary_csv(const StudyAnalysis& a) {
  std::string out = "environment,task,method,n,median,mean,lower_hinge,upper_hinge,failures\n";
  for (const BoxSummary& s : a.boxes)
    out += quote_csv(s.environment) + "," + quote_csv(s.task) + "," + quote_csv(s.method) + "," +
           std::to_string(s.stats.n) + "," + format_table_number(s.stats.median) + "," + format_table_number(s.mean) +
           "," + format_table_number(s.stats.lower_hinge) + "," + format_table_number(s.stats.upper_hinge) + "," +
           std::to_string(s.failures) + "\n";
  return out;
}

std::string ranked_runs_csv(const StudyAnalysis& a) {
  const bool within = !a.run_rank_within_task.empty();
  std::string out = std::string(kStudyRunsHeader) + ",rank" + (within ? ",rank_within_task" : "") + "\n";
  for (size_t i = 0; i < a.runs.size(); ++i) {
    const StudyRun& r = a.runs[i];
    // the contract's columns in its order, whatever order the file had
    out += std::to_string(r.order) + "," + quote_csv(r.task) + "," + quote_csv(r.environment) + "," + quote_csv(r.method) +
           "," + std::to_string(r.run_index) + "," + std::to_string(r.seed) + "," + format_table_number(r.score) + "," +
           format_table_number(r.cost) + "," + quote_csv(r.flags) + "," + quote_csv(r.design_hash) + "," +
           quote_csv(r.version) + "," + (std::isnan(a.run_rank[i]) ? "" : format_table_number(a.run_rank[i]));
    if (within) out += "," + (std::isnan(a.run_rank_within_task[i]) ? std::string() : format_table_number(a.run_rank_within_task[i]));
    out += "\n";
  }
  return out;
}

std::vector<ReportTable> study_report_tables(const StudyAnalysis& a) {
  std::vector<ReportTable> tables = {{"ranks.csv", ranks_csv(a)},
                                     {"friedman.csv", friedman_csv(a)},
                                     {"summary.csv", summary_csv(a)},
                                     {"runs-ranked.csv", ranked_runs_csv(a)}};
  if (!a.within_task.empty()) {
    tables.push_back({"ranks-within-task.csv", ranks_csv(a, true)});
    tables.push_back({"friedman-within-task.csv", friedman_csv(a, true)});
  }
  return tables;
}

}  // namespace automode
