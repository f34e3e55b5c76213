#pragma once
/// The study analysis of protocol-and-analysis.md §5: runs.csv read back, per environment the
/// aggregate Friedman test with the (task, run index) blocks, expected ranks with Conover's
/// critical difference, the rank_within_task sensitivity check, and per task and method the box
/// statistics of F with the major failures counted apart. Qt-free: views/study_report.h draws it.
#include <cstdint>
#include <string>
#include <vector>

#include "core/statistics/box_stats.h"
#include "core/util/expected.h"
#include "experiments/study/runs_csv.h"

namespace automode {

/// The runs of a study's runs.csv (experiments/study/runs_csv.h, whose reader this is), where a
/// file without its header is an error: the analysis has nothing to read in it. Warnings name a
/// torn last line left out.
Expected<std::vector<RunRecord>> parse_study_runs(const std::string& text, const std::string& source,
                                                  std::vector<std::string>* warnings = nullptr);
/// Reads and parses the file at `path`.
Expected<std::vector<RunRecord>> read_study_runs(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// What DIR/study.json tells the report (all optional: the analysis needs only runs.csv).
struct StudyInfo {
  bool found = false;
  std::string name, description, seed, format;
  std::string version;  ///< the studio version that started the run (study.json of a run)
  std::vector<std::string> tasks, methods;  ///< the study's order, used for tables and panels
};

/// Reads `path`: the runner's snapshot (format automode-studio-study-run/1, the study under
/// "study") or a study file. A missing file gives found = false; one that is not a JSON object is an error.
Expected<StudyInfo> read_study_info(const std::string& path);

struct AnalysisOptions {
  double alpha = 0.05;
  bool rank_within_task = false;     ///< also compute the §5.2 sensitivity check
  std::vector<std::string> methods;  ///< preferred order; others follow in order of first appearance
  std::vector<std::string> tasks;    ///< idem
};

/// The aggregate test of one environment (paired by run index, or within task).
struct RankAnalysis {
  std::string environment;
  bool within_task = false;
  std::vector<std::string> methods;  ///< the k columns (study order)
  int k = 0;
  int b = 0;  ///< blocks: (task, run index) pairs; tasks when within_task
  std::vector<double> rank_sums;       ///< R_j
  std::vector<double> expected_ranks;  ///< R̄_j = R_j / b
  double sum_sq_ranks = 0;             ///< A = Σ r²
  double statistic = 0;                ///< Friedman χ² with ties (Mack–Skillings within task); NaN if undefined
  double p_value = 1;
  int df = 0;  ///< of the χ² statistic: k − 1
  bool defined = false;
  int t_df = 0;                  ///< (b − 1)(k − 1)
  double t_quantile = 0;         ///< t_{1−α/2, t_df}
  double critical_difference = 0;  ///< CD in rank-sum units; NaN when b < 2 or k < 2
  double cd_expected_rank = 0;     ///< CD̄ = CD / b
  double ci_low(size_t j) const { return expected_ranks[j] - cd_expected_rank / 2; }
  double ci_high(size_t j) const { return expected_ranks[j] + cd_expected_rank / 2; }
  /// method columns ordered by expected rank, best first (ties keep the study order)
  std::vector<size_t> by_expected_rank() const;
};

/// A (task, run index) block of an environment left out because some method has no run there.
struct DroppedBlock {
  std::string environment, task;
  int run_index = 0;
  std::vector<std::string> missing;  ///< the methods without a run
};

/// Box statistics of F for one (environment, task, method), failures left out and counted.
struct BoxSummary {
  std::string environment, task, method;
  BoxStats stats;  ///< of the finite scores of the runs that are not major failures
  double mean = 0;
  int failures = 0;
  int runs = 0;  ///< all runs, failures included
};

struct StudyAnalysis {
  std::vector<RunRecord> runs;  ///< as read, file order
  std::vector<std::string> environments, tasks, methods;
  std::vector<RankAnalysis> rankings;     ///< one per environment, paired by run index
  std::vector<RankAnalysis> within_task;  ///< one per environment when options.rank_within_task
  std::vector<DroppedBlock> dropped;
  std::vector<BoxSummary> boxes;  ///< environment × task × method that have runs
  std::vector<double> run_rank;              ///< per run: rank in its block; NaN when dropped
  std::vector<double> run_rank_within_task;  ///< per run: scaled within-task rank (empty unless asked)
  double alpha = 0.05;
  bool rank_within_task = false;
  /// the versions found in runs.csv, in order of first appearance
  std::vector<std::string> versions;
  /// what the reader left out (parse warnings), shown with the dropped blocks
  std::vector<std::string> notes;
  const BoxSummary* box(const std::string& environment, const std::string& task, const std::string& method) const;
};

/// The whole analysis; an error when there are no runs.
Expected<StudyAnalysis> analyze_study(std::vector<RunRecord> runs, const AnalysisOptions& options = {});

/// The contract's tables (CSV text with a header line; numbers shortest round-trip, "inf", "NA").
std::string ranks_csv(const StudyAnalysis& a, bool within_task = false);
std::string friedman_csv(const StudyAnalysis& a, bool within_task = false);
std::string summary_csv(const StudyAnalysis& a);
/// runs.csv as read plus "rank" (and "rank_within_task" when computed); empty where dropped.
std::string ranked_runs_csv(const StudyAnalysis& a);
/// number format of the tables
std::string format_table_number(double v);

struct ReportTable {
  std::string file;     ///< "ranks.csv", …
  std::string content;  ///< its CSV text
};
/// Every table of a study report, in the order the report lists them: the ranks, Friedman,
/// summary and ranked runs, then the within-task ranks and Friedman when computed.
std::vector<ReportTable> study_report_tables(const StudyAnalysis& a);

}  // namespace automode
