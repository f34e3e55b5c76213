// automode study analyze DIR [-o REPORT_DIR] [--rank-within-task]: the study's statistics and report
// (protocol-and-analysis.md §5). The plots and report.html are drawn by headless/drawing/ (Qt
// painters offscreen; the tables alone in the engine build).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "experiments/analysis/study_analysis.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/drawing/report_drawing.h"

namespace automode::cli {

namespace {

struct AnalyzeArgs {
  std::string dir, report_dir;
  bool rank_within_task = false;
};

std::string shown(double v, int digits = 4) {
  if (!std::isfinite(v)) return "NA";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

void print_summary(const StudyAnalysis& a, const std::string& report_dir, size_t files) {
  std::cout << "report: " << report_dir << " (" << files << " files), " << a.runs.size() << " runs\n";
  auto print = [](const RankAnalysis& r) {
    std::cout << r.environment << (r.within_task ? " (ranked within task)" : "") << ": k = " << r.k << ", b = " << r.b
              << ", Friedman T = " << shown(r.statistic) << ", df = " << r.df << ", p = " << shown(r.p_value, 3)
              << ", CD/b = " << shown(r.cd_expected_rank, 3) << "\n";
    for (size_t j : r.by_expected_rank()) std::cout << "  " << shown(r.expected_ranks[j]) << "  " << r.methods[j] << "\n";
  };
  for (const RankAnalysis& r : a.rankings) print(r);
  for (const RankAnalysis& r : a.within_task) print(r);
  if (!a.dropped.empty()) {
    std::cout << "dropped blocks: " << a.dropped.size() << "\n";
    for (const DroppedBlock& d : a.dropped) {
      std::string missing;
      for (const std::string& m : d.missing) missing += (missing.empty() ? "" : ", ") + m;
      std::cout << "  " << d.environment << " " << d.task << " run " << d.run_index << ": no run of " << missing << "\n";
    }
  }
}

int analyze(const AnalyzeArgs& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(args.dir, ec)) throw UsageError(args.dir + ": not a study directory");
  const std::string runs_path = (fs::path(args.dir) / "runs.csv").string();
  if (!fs::exists(runs_path, ec))
    throw UsageError(args.dir + ": no runs.csv (the assessment phase of `automode study run` writes it)");
  auto info = read_study_info((fs::path(args.dir) / "study.json").string());
  if (!info) throw UsageError(info.error().message);
  std::vector<std::string> warnings;
  auto runs = read_study_runs(runs_path, &warnings);
  if (!runs) throw UsageError(runs.error().message);
  for (const std::string& w : warnings) std::cerr << "automode: warning: " << w << "\n";
  AnalysisOptions options;
  options.rank_within_task = args.rank_within_task;
  options.methods = info->methods;
  options.tasks = info->tasks;
  auto analysis = analyze_study(std::move(*runs), options);
  if (!analysis) throw UsageError(runs_path + ": " + analysis.error().message);
  analysis->notes = warnings;

  const std::string report_dir = args.report_dir.empty() ? (fs::path(args.dir) / "report").string() : args.report_dir;
  auto written = write_study_report_files(*analysis, *info, report_dir, args.dir);
  if (!written) throw UsageError(written.error().message);
  if (const std::string why = drawing_unavailable(); !why.empty())
    std::cerr << "automode: study analyze: the tables only, no boxplots, rank plots or report.html: " << why << "\n";
  print_summary(*analysis, report_dir, written->size());
  return kExitOk;
}

}  // namespace

void register_study_analyze(CLI::App& study_app, Action& action) {
  auto* c = study_app.add_subcommand("analyze", "Friedman ranks, notched boxplots and an HTML report of a study directory");
  auto args = std::make_shared<AnalyzeArgs>();
  c->add_option("DIR", args->dir, "the study's output directory (holds runs.csv)")->required();
  c->add_option("-o,--out", args->report_dir, "report directory (default DIR/report)");
  c->add_flag("--rank-within-task", args->rank_within_task,
              "also rank all runs of a task together (Friedman with replicates), as a sensitivity check");
  c->callback([&action, args] { action = [args] { return analyze(*args); }; });
}

}  // namespace automode::cli
