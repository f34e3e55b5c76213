#include "headless/fidelity_report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/analysis/study_analysis.h"
#include "core/util/csv.h"
#include "core/version.h"
#include "headless/evaluation_report.h"
#include "simulation/simulation_options.h"

namespace automode::cli {

namespace {

nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// `format` applied to v (one %-conversion), or "n/a" when v is not finite
std::string shown(double v, const char* format) {
  if (!std::isfinite(v)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

const ReferenceTask& task_of(const FidelityRun& run, size_t pair) {
  return run.reference->tasks[run.reference->pairs[pair].task];
}

}  // namespace

std::string fidelity_table(const FidelityRun& run) {
  const FidelityAnalysis& a = run.analysis;
  std::ostringstream out;
  char line[512];
  out << "reference " << run.input->reference << ": " << a.pairs.size() << " pairs on " << a.tasks.size()
      << " task(s); here seeds 1..N, N = the pair's reference seeds\n";
  for (size_t t = 0; t < a.tasks.size(); ++t) {
    const FidelityTask& task = a.tasks[t];
    const std::string rho = shown(task.spearman, "%.3f");
    std::snprintf(line, sizeof line,
                  "\n%s (%s): %d pairs, Spearman %s, here higher %.0f %%, lower %.0f %%, within \u00b1%.0f %%: %.0f %%\n",
                  task.task.c_str(), run.reference->tasks[t].source.c_str(), task.pairs, rho.c_str(),
                  100 * task.share_higher, 100 * task.share_lower, 100 * a.tolerance, 100 * task.share_within);
    out << line;
    std::snprintf(line, sizeof line, "  %-10s %5s %13s %13s %10s %8s\n", "fsm", "seeds", "median here",
                  "median ref", "rel. diff", "p");
    out << line;
    for (const FidelityPair& p : a.pairs) {
      if (p.task != task.task) continue;
      const std::string rel = shown(100 * p.relative_difference, "%+.1f %%");
      std::snprintf(line, sizeof line, "  %-10s %5d %13.6g %13.6g %10s %8.3g%s\n", p.id.c_str(), p.seeds,
                    p.here_median, p.reference_median, rel.c_str(), p.p_value, p.within ? "" : "  *");
      out << line;
    }
  }
  std::snprintf(line, sizeof line, "\n* outside \u00b1%.0f %% (a reference median of 0 counts as within only when the median here is 0)\n",
                100 * a.tolerance);
  out << line;
  return out.str();
}

std::string fidelity_pairs_csv(const FidelityRun& run) {
  std::ostringstream out;
  out << "task,task_here,id,fsm,seeds,here_median,reference_median,relative_difference,mann_whitney_p,within\n";
  for (size_t i = 0; i < run.analysis.pairs.size(); ++i) {
    const FidelityPair& p = run.analysis.pairs[i];
    out << csv_field(p.task) << "," << csv_field(task_of(run, i).source) << "," << csv_field(p.id) << ","
        << csv_field(p.fsm) << "," << p.seeds << "," << format_table_number(p.here_median) << ","
        << format_table_number(p.reference_median) << "," << format_table_number(p.relative_difference) << ","
        << format_table_number(p.p_value) << "," << (p.within ? "TRUE" : "FALSE") << "\n";
  }
  return out.str();
}

std::string fidelity_tasks_csv(const FidelityRun& run) {
  std::ostringstream out;
  out << "task,task_here,pairs,spearman,share_here_higher,share_here_lower,share_within,tolerance\n";
  for (size_t t = 0; t < run.analysis.tasks.size(); ++t) {
    const FidelityTask& task = run.analysis.tasks[t];
    out << csv_field(task.task) << "," << csv_field(run.reference->tasks[t].source) << "," << task.pairs << ","
        << format_table_number(task.spearman) << "," << format_table_number(task.share_higher) << "," << format_table_number(task.share_lower)
        << "," << format_table_number(task.share_within) << "," << format_table_number(run.analysis.tolerance) << "\n";
  }
  return out.str();
}

std::string fidelity_runs_csv(const FidelityRun& run) {
  std::ostringstream out;
  out << "task,id,seed,score\n";
  for (size_t i = 0; i < run.analysis.pairs.size(); ++i)
    for (size_t k = 0; k < run.here[i].size(); ++k)
      out << csv_field(run.analysis.pairs[i].task) << "," << csv_field(run.analysis.pairs[i].id) << "," << k + 1
          << "," << format_table_number(run.here[i][k]) << "\n";
  return out.str();
}

std::string fidelity_json(const FidelityRun& run) {
  const FidelityAnalysis& a = run.analysis;
  nlohmann::json j;
  j["version"] = kAutomodeVersion;
  j["reference"] = {{"file", run.input->reference}, {"fsm_list", run.input->fsm_list},
                    {"task_files", run.input->task_files}, {"only_tasks", run.input->only_tasks}};
  j["seeds"] = {{"first", 1}, {"count", "per pair, as many as the reference has"}};
  nlohmann::json tasks = nlohmann::json::array();
  for (const ReferenceTask& t : run.reference->tasks)
    tasks.push_back({{"task", t.name},
                     {"task_here", t.source},
                     {"id", t.definition.id},
                     {"ticks", t.definition.ticks()},
                     {"tick_s", t.definition.tick_s},
                     {"robots", t.definition.robot_count}});
  j["settings"] = {{"tolerance", a.tolerance},
                   {"jobs", run.jobs},
                   {"environment", "simulation"},
                   {"physics", physics_settings_json(SimulationOptions{})},
                   {"tasks", tasks}};
  j["pairs"] = nlohmann::json::array();
  for (size_t i = 0; i < a.pairs.size(); ++i) {
    const FidelityPair& p = a.pairs[i];
    j["pairs"].push_back({{"task", p.task},
                          {"id", p.id},
                          {"fsm", p.fsm},
                          {"seeds", p.seeds},
                          {"here_median", json_number(p.here_median)},
                          {"reference_median", json_number(p.reference_median)},
                          {"relative_difference", json_number(p.relative_difference)},
                          {"mann_whitney_p", json_number(p.p_value)},
                          {"within", p.within},
                          {"here", run.here[i]},
                          {"reference", run.reference->pairs[i].scores}});
  }
  j["tasks"] = nlohmann::json::array();
  for (const FidelityTask& t : a.tasks)
    j["tasks"].push_back({{"task", t.task},
                          {"pairs", t.pairs},
                          {"spearman", json_number(t.spearman)},
                          {"share_here_higher", t.share_higher},
                          {"share_here_lower", t.share_lower},
                          {"share_within", t.share_within}});
  return j.dump(2) + "\n";
}

}  // namespace automode::cli
