// automode study run | check | schedule (docs/protocols.md): running a study into its output
// directory with a live display, checking a study file, and the run-schedule sheet for a
// laboratory. `study analyze` is registered by study_analyze_command.cpp.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "experiments/study/run_schedule.h"
#include "experiments/study/study.h"
#include "experiments/study/study_checks.h"
#include "experiments/study/study_record.h"
#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/command.h"
#include "headless/design_progress.h"
#include "headless/progress_bar.h"
#include "simulation/evaluation.h"
#include "experiments/study/study_loader.h"
#include "experiments/study/study_runner.h"

namespace automode::cli {

namespace {

struct RunArgs {
  std::string file, out, resume;
  int jobs = 0;
  long max_runs = -1;
  bool quiet = false;
};

struct ScheduleArgs {
  std::string file, out, environment;
};

// the display of a study: one design line after another, then the assessment bar
class StudyDisplay {
 public:
  explicit StudyDisplay(const LoadedStudy& study) : study_(study) {}

  void update(const StudyProgress& p) {
    if (p.phase == "design") {
      if (p.design) {
        if (!design_ || label_ != p.what) {
          finish_design();
          label_ = p.what;
          design_ = std::make_unique<DesignProgressDisplay>("[" + std::to_string(p.done + 1) + "/" + std::to_string(p.total) + "] " + p.what,
                                                            direction(p.what), is_evostick(p.what));
        }
        design_->update(*p.design);
      } else {
        finish_design();
      }
      return;
    }
    finish_design();
    if (!started_) {
      // the first report gives the runs recorded by earlier sessions: the bar counts this one's
      started_ = true;
      base_ = p.done;
      if (p.total > base_)
        bar_ = std::make_unique<ProgressBar>(base_ ? "assessment (resumed after " + std::to_string(base_) + " of " + std::to_string(p.total) + ")"
                                                   : "assessment",
                                             p.total - base_);
    }
    if (bar_) bar_->update(p.done - base_);
  }

  void finish() {
    finish_design();
    if (bar_) bar_->finish();
  }

 private:
  void finish_design() {
    if (design_) design_->finish();
    design_.reset();
  }
  // "Chocolate on sca": the method's kind and the task's direction
  const StudyMethod* method_of(const std::string& what) const {
    const size_t on = what.rfind(" on ");
    return on == std::string::npos ? nullptr : study_.study.find_method(what.substr(0, on));
  }
  bool is_evostick(const std::string& what) const {
    const StudyMethod* m = method_of(what);
    return m && m->kind == "evostick";
  }
  Direction direction(const std::string& what) const {
    const size_t on = what.rfind(" on ");
    if (on == std::string::npos) return Direction::Max;
    const std::string task = what.substr(on + 4);
    for (const LoadedTask& t : study_.tasks)
      if (t.key == task) return t.definition.objective.direction;
    return Direction::Max;
  }

  const LoadedStudy& study_;
  std::unique_ptr<DesignProgressDisplay> design_;
  std::string label_;
  std::unique_ptr<ProgressBar> bar_;
  bool started_ = false;
  int base_ = 0;
};

void print_issues(const StudyLoad& load, std::ostream& out, bool errors, bool warnings) {
  for (const StudyIssue& i : load.issues)
    if ((i.error && errors) || (!i.error && warnings)) out << (i.error ? "error: " : "warning: ") << format_issue(load.source, i) << "\n";
}

int run_loaded(const LoadedStudy& study, const std::string& dir, const RunArgs& a, bool resume) {
  StudyRunOptions o;
  o.jobs = a.jobs > 0 ? a.jobs : default_jobs();
  o.max_runs = a.max_runs;
  StudyDisplay display(study);
  if (!a.quiet) o.progress = [&](const StudyProgress& p) { display.update(p); };
  auto r = resume ? resume_study(dir, o) : run_study(study, dir, o);
  if (!a.quiet) display.finish();
  if (!r) throw UsageError(r.error().message);
  std::cout << "study " << study.study.name << " in " << dir << ": " << r->designs_total << " automatic designs (" << r->designs_made
            << " made in this session), " << (r->runs_before + r->runs_recorded) << "/" << r->runs_total << " assessment runs recorded ("
            << r->runs_recorded << " in this session)\n";
  if (r->complete())
    std::cout << "complete: " << dir << "/runs.csv; analyse it with: automode study analyze " << dir << "\n";
  else
    std::cout << "stopped before the end: continue with: automode study run --resume " << dir << "\n";
  return kExitOk;
}

int run(const RunArgs& a) {
  if (!a.resume.empty()) {
    if (!a.file.empty() || !a.out.empty()) throw UsageError("--resume DIR reads the study from DIR/study.json: give no FILE and no --out");
    auto study = load_study_snapshot(a.resume);
    if (!study) throw UsageError(study.error().message);
    return run_loaded(*study, a.resume, a, true);
  }
  if (a.file.empty() || a.out.empty()) throw UsageError("expected a study FILE and --out DIR (or --resume DIR)");
  StudyLoad load = load_study(a.file);
  if (!load.ok()) {
    std::fflush(stdout);
    for (const StudyIssue& i : load.issues)
      if (i.error) std::cerr << "automode: " << format_issue(load.source, i) << "\n";
    return kExitBadInput;
  }
  print_issues(load, std::cerr, false, true);
  return run_loaded(*load.study, a.out, a, false);
}

int check(const std::string& file) {
  StudyLoad load = load_study(file);
  print_issues(load, std::cout, true, true);
  int errors = 0, warnings = 0;
  for (const StudyIssue& i : load.issues) (i.error ? errors : warnings)++;
  if (!load.ok()) {
    std::cout << file << ": " << errors << " error" << (errors == 1 ? "" : "s") << ", " << warnings << " warning"
              << (warnings == 1 ? "" : "s") << "\n";
    return kExitBadInput;
  }
  const Study& s = load.study->study;
  std::cout << file << ": study " << s.name << ", seed " << s.seed << "\n";
  std::cout << "  tasks: ";
  for (size_t i = 0; i < s.tasks.size(); ++i) std::cout << (i ? ", " : "") << s.tasks[i].key;
  std::cout << "\n  methods:\n";
  for (const StudyMethod& m : s.methods) {
    std::cout << "    " << m.name << " (" << m.kind;
    if (m.automatic()) std::cout << ", " << m.budget.at(s.tasks.front().key) << " runs per task";
    if (m.human()) std::cout << ", " << (m.by_experts(s.experts) ? "the experts of the roles" : "designer " + m.designer);
    if (m.reused) std::cout << ", reused";
    std::cout << ")\n";
  }
  int simulated = 0, scheduled = 0;
  for (const ScheduledRun& r : build_schedule(s)) {
    ++scheduled;
    simulated += r.environment != "tracking-log";
  }
  std::cout << "  assessment: " << s.assessment.runs << " runs per method, task and environment (";
  for (size_t i = 0; i < s.assessment.environments.size(); ++i) std::cout << (i ? ", " : "") << s.assessment.environments[i];
  std::cout << "), order " << s.assessment.order << ": " << scheduled << " scheduled runs, " << simulated << " simulated\n";
  std::cout << file << ": valid, " << warnings << " warning" << (warnings == 1 ? "" : "s") << "\n";
  return kExitOk;
}

int schedule(const ScheduleArgs& a) {
  auto study = load_study_file(a.file);
  if (!study) throw UsageError(study.error().message);
  const auto issues = check_study(*study);
  if (has_errors(issues)) {
    std::fflush(stdout);
    for (const StudyIssue& i : issues)
      if (i.error) std::cerr << "automode: " << format_issue(a.file, i) << "\n";
    return kExitBadInput;
  }
  std::vector<ScheduledRun> runs = build_schedule(*study);
  if (!a.environment.empty()) {
    const auto& envs = study->assessment.environments;
    if (std::find(envs.begin(), envs.end(), a.environment) == envs.end())
      throw UsageError("--environment " + a.environment + ": not an environment of the study " + a.file);
    std::erase_if(runs, [&](const ScheduledRun& r) { return r.environment != a.environment; });
  }
  const std::string csv = schedule_csv(runs);
  if (a.out.empty() || a.out == "-") {
    std::cout << csv;
  } else {
    write_file_atomically(a.out, csv);
    std::cout << a.out << ": " << runs.size() << " runs of study " << study->name << " in the order to run them\n";
  }
  return kExitOk;
}

}  // namespace

void register_study(CLI::App& app, Action& action) {
  auto* study = app.add_subcommand("study", "experiment protocols: run, check, schedule and analyze studies of tasks x methods x runs");
  study->require_subcommand(1);

  auto* r = study->add_subcommand("run", "run a study: its designs, then its assessment runs in the scheduled order (resumable)");
  auto ra = std::make_shared<RunArgs>();
  r->add_option("FILE", ra->file, "the study file (JSON, format automode-studio-study/1)");
  r->add_option("--out", ra->out, "output directory (new or empty; or holding this same study, which is continued)");
  r->add_option("--resume", ra->resume, "continue the study in this directory (everything is read from DIR/study.json)");
  r->add_option("--jobs", ra->jobs, "worker threads (default: one per core)")->check(CLI::Range(1, 1024));
  r->add_option("--max-runs", ra->max_runs, "record at most N more assessment runs, then stop (continue later with --resume)")
      ->check(CLI::Range(0L, 100000000L));
  r->add_flag("--quiet", ra->quiet, "no progress display");
  r->callback([&action, ra] { action = [ra] { return run(*ra); }; });

  auto* c = study->add_subcommand("check", "check a study file: roles, budgets, tasks, design files; print errors and warnings");
  auto file = std::make_shared<std::string>();
  c->add_option("FILE", *file, "the study file")->required();
  c->callback([&action, file] { action = [file] { return check(*file); }; });

  auto* s = study->add_subcommand("schedule", "write the run-schedule sheet (CSV) of a study, for people who run real robots");
  auto sa = std::make_shared<ScheduleArgs>();
  s->add_option("FILE", sa->file, "the study file")->required();
  s->add_option("-o,--out", sa->out, "the CSV file to write (default: standard output)");
  s->add_option("--environment", sa->environment, "only the runs of this environment (orders keep their numbers)");
  s->callback([&action, sa] { action = [sa] { return schedule(*sa); }; });

  register_study_analyze(*study, action);
}

}  // namespace automode::cli
