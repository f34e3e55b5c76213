#include "experiments/analysis/study_analysis.h"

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

#include "experiments/study/study.h"
#include "experiments/study/study_record.h"
#include "experiments/study/study_snapshot.h"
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
    for (const RunRecord& r : a.runs)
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

double ranking_cost(const RunRecord& r) { return r.major_failure() ? kInf : r.cost; }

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

Expected<std::vector<RunRecord>> parse_study_runs(const std::string& text, const std::string& source,
                                                  std::vector<std::string>* warnings) {
  auto csv = parse_runs_csv(text, source);
  if (!csv) return csv.error();
  if (!csv->has_header) return Error{source + ": empty file (expected the header " + std::string(kRunsHeader) + ")"};
  if (warnings) warnings->insert(warnings->end(), csv->warnings.begin(), csv->warnings.end());
  return std::move(csv->runs);
}

Expected<std::vector<RunRecord>> read_study_runs(const std::string& path, std::vector<std::string>* warnings) {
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
  // the runner's snapshot (experiments/study/study_snapshot.h) holds the study file under "study"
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

Expected<StudyAnalysis> analyze_study(std::vector<RunRecord> runs, const AnalysisOptions& options) {
  if (runs.empty()) return Error{"runs.csv holds no runs"};
  StudyAnalysis a;
  a.alpha = options.alpha;
  a.rank_within_task = options.rank_within_task;
  a.runs = std::move(runs);
  std::vector<std::string> envs, tasks, methods;
  for (const RunRecord& r : a.runs) {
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
      if (std::any_of(a.runs.begin(), a.runs.end(), [&](const RunRecord& r) { return r.environment == env && r.method == m; }))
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
        for (const RunRecord& r : a.runs) {
          if (r.environment != env || r.task != task || r.method != m) continue;
          ++s.runs;
          if (r.major_failure()) ++s.failures;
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
  std::string out = std::string(kRunsHeader) + ",rank" + (within ? ",rank_within_task" : "") + "\n";
  for (size_t i = 0; i < a.runs.size(); ++i) {
    const RunRecord& r = a.runs[i];
    // the contract's columns in its order, whatever order the file had
    out += std::to_string(r.order) + "," + quote_csv(r.task) + "," + quote_csv(r.environment) + "," + quote_csv(r.method) +
           "," + std::to_string(r.run_index) + "," + std::to_string(r.seed) + "," + format_table_number(r.score) + "," +
           format_table_number(r.cost) + "," + quote_csv(join_flags(r.flags)) + "," + quote_csv(r.design_hash) + "," +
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
