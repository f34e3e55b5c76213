#include "experiments/study/study_runner.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "experiments/records/design_file.h"
#include "experiments/study/run_schedule.h"
#include "experiments/study/study_record.h"
#include "core/util/file_write.h"
#include "core/util/json_document.h"
#include "core/util/parallel_for.h"
#include "core/util/text_file.h"
#include "core/util/utc_time.h"
#include "core/version.h"
#include "simulation/design.h"
#include "simulation/evaluation.h"
#include "simulation/pseudo_reality.h"
#include "simulation/run_evaluator_threads.h"
#include "simulation/world.h"

namespace automode {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// DIR/log.jsonl: one JSON object per phase event, flushed at once
class StudyLog {
 public:
  explicit StudyLog(const std::string& path) : file_(std::fopen(path.c_str(), "ab")) {}
  ~StudyLog() {
    if (file_) std::fclose(file_);
  }
  bool ok() const { return file_ != nullptr; }
  void event(json j) {
    if (!file_) return;
    j["time"] = iso8601_utc_now();
    const std::string line = j.dump() + "\n";
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
  }

 private:
  std::FILE* file_;
};

const char* kUnchanged = " (nothing was changed)";

std::string stored_name(const StudySnapshot& s) {
  const json j = parse_json_or_discarded(s.study_text);
  return j.is_object() && j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "?";
}

// Creates `dir` for a new study, or accepts it when it holds this same study; `fresh` tells which.
Expected<bool> prepare_dir(const LoadedStudy& s, const std::string& dir, const std::vector<ScheduledRun>& schedule, bool& fresh) {
  std::error_code ec;
  fresh = !fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec));
  if (!fresh) {
    if (!fs::is_directory(dir, ec)) return Error{dir + ": exists and is not a directory; choose another --out" + std::string(kUnchanged)};
    const auto text = read_text_file(dir + "/study.json");
    if (!text)
      return Error{dir + ": exists, is not empty and holds no study.json: not a study output directory; choose another --out" +
                   std::string(kUnchanged)};
    auto stored = parse_snapshot(*text, dir + "/study.json");
    if (!stored) return Error{stored.error().message + std::string(kUnchanged)};
    const std::string difference = snapshot_difference(*stored, s.snapshot);
    if (!difference.empty())
      return Error{dir + " holds a different study (\"" + stored_name(*stored) + "\", started from " + stored->source + "): " + difference +
                   "; choose another --out, or continue it with --resume " + dir + std::string(kUnchanged)};
    const auto sheet = read_text_file(dir + "/schedule.csv");
    if (sheet && *sheet != schedule_csv(schedule))
      return Error{dir + "/schedule.csv: differs from the study's schedule (was it edited?)" + std::string(kUnchanged)};
    if (!sheet) return write_file_atomically(dir + "/schedule.csv", schedule_csv(schedule));
    return true;
  }
  if (auto made = ensure_directory(dir); !made) return made;
  auto w = write_file_atomically(dir + "/study.json", snapshot_json(s.snapshot));
  if (!w) return w;
  return write_file_atomically(dir + "/schedule.csv", schedule_csv(schedule));
}

// the settings a study gives the design of `m` on `t`
DesignSettings design_settings(const Study& study, const StudyMethod& m, const LoadedTask& t) {
  DesignSettings d;
  d.method = m.kind;
  d.task_name = study.find_task(t.key)->ref;
  d.task_text = t.text;
  d.budget = m.budget.at(t.key);
  d.seed = study_design_seed(study, m.name, t.key);
  d.version = kAutomodeVersion;
  d.min_survival = m.settings.min_survival;
  d.post_selection = m.settings.post_selection;
  d.elitist = m.settings.elitist;
  d.uniform_mutation = m.settings.uniform_mutation;
  return d;
}

// what differs between a design directory's settings and the study's (version and task name aside)
std::string settings_difference(const DesignSettings& a, const DesignSettings& b) {
  if (a.method != b.method) return "method " + a.method + ", the study's is " + b.method;
  if (a.budget != b.budget) return "budget " + std::to_string(a.budget) + ", the study's is " + std::to_string(b.budget);
  if (a.seed != b.seed) return "seed " + std::to_string(a.seed) + ", the study's is " + std::to_string(b.seed);
  if (a.min_survival != b.min_survival || a.post_selection != b.post_selection || a.elitist != b.elitist ||
      a.uniform_mutation != b.uniform_mutation)
    return "other method settings";
  if (parse_json_or_discarded(a.task_text) != parse_json_or_discarded(b.task_text)) return "another task";
  return "";
}

Expected<DesignJob> open_design(const std::string& dir, const DesignSettings& expected) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::exists(dir + "/settings.json", ec)) {
    // a kill between creating the directory and writing settings.json leaves it empty
    if (!fs::is_empty(dir, ec))
      return Error{dir + ": exists without settings.json: not a design directory; remove it to make the design again"};
    fs::remove(dir, ec);
  }
  if (!fs::exists(dir, ec)) return DesignJob::create(dir, expected);
  auto job = DesignJob::resume(dir);
  if (!job) return job.error();
  const std::string difference = settings_difference(job->settings(), expected);
  if (!difference.empty())
    return Error{dir + "/settings.json: holds a different design (" + difference + "): the directory was not made by this study"};
  return job;
}

// thrown out of a design's runs once the study is cancelled: the design unwinds without design.json
struct DesignStopped {};

// hands the batch to `inner` a few runs per thread at a time, so a cancel waits for one chunk
class StoppableEvaluator final : public RunEvaluator {
 public:
  StoppableEvaluator(RunEvaluator& inner, const std::atomic<bool>& cancel, size_t chunk)
      : inner_(inner), cancel_(cancel), chunk_(std::max<size_t>(1, chunk)) {}
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
    std::vector<RunOutcome> out;
    out.reserve(batch.size());
    for (size_t at = 0; at < batch.size(); at += chunk_) {
      if (cancel_) throw DesignStopped{};
      auto done = inner_.run(batch.subspan(at, std::min(chunk_, batch.size() - at)),
                             on_done ? RunDone([&](size_t k, const RunOutcome& o) { on_done(at + k, o); }) : RunDone());
      for (auto& o : done) out.push_back(std::move(o));
    }
    return out;
  }

 private:
  RunEvaluator& inner_;
  const std::atomic<bool>& cancel_;
  size_t chunk_;
};

class Runner {
 public:
  Runner(const LoadedStudy& s, std::string dir, const StudyRunOptions& o) : s_(s), dir_(std::move(dir)), o_(o) {}

  Expected<StudyRunSummary> run(bool fresh) {
    StudyLog log(dir_ + "/log.jsonl");
    if (!log.ok()) return Error{dir_ + "/log.jsonl: cannot write"};
    log.event({{"event", fresh ? "start" : "continue"}, {"study", s_.study.name}, {"version", kAutomodeVersion}, {"jobs", o_.jobs}});
    for (const LoadedTask& t : s_.tasks) worlds_[t.key] = std::make_unique<World>(t.definition);

    auto designs = design_phase(log);
    if (!designs) return designs.error();
    if (summary_.cancelled) return summary_;
    auto runs = assessment_phase(log, *designs);
    if (!runs) return runs.error();
    return summary_;
  }

 private:
  bool cancelled() const { return o_.cancel && *o_.cancel; }

  void report(const StudyProgress& p) {
    if (o_.progress) o_.progress(p);
  }

  Expected<std::map<std::pair<std::string, std::string>, DesignRow>> design_phase(StudyLog& log) {
    const Study& st = s_.study;
    std::map<std::pair<std::string, std::string>, DesignRow> rows;
    for (const DesignRow& r : s_.snapshot.fixed_designs) rows[{r.method, r.task}] = r;
    std::vector<DesignSeeds> ledgers;
    for (const StudyMethod& m : st.methods) summary_.designs_total += m.automatic() && !m.reused ? static_cast<int>(s_.tasks.size()) : 0;
    int done = 0;
    if (auto made = ensure_directory(dir_ + "/designs"); !made) return made.error();
    for (const LoadedTask& t : s_.tasks) {
      for (const StudyMethod& m : st.methods) {
        if (!m.automatic() || m.reused) continue;
        const std::string label = m.name + " on " + t.key;
        const std::string name = method_slug(m.name) + "-" + t.key;
        const std::string ddir = dir_ + "/designs/" + name;
        auto job = open_design(ddir, design_settings(st, m, t));
        if (!job) return job.error();
        if (!job->finished()) {
          if (cancelled()) {
            summary_.cancelled = true;
            return rows;
          }
          log.event({{"event", "design_start"}, {"method", m.name}, {"task", t.key}, {"dir", "designs/" + name}});
          ThreadedRunEvaluator threads(*worlds_.at(t.key), std::max(1, o_.jobs));
          // chunked only when it can be cancelled (the studio): the CLI hands whole batches to its threads
          static const std::atomic<bool> never{false};
          StoppableEvaluator stoppable(threads, o_.cancel ? *o_.cancel : never, static_cast<size_t>(8 * std::max(1, o_.jobs)));
          RunEvaluator& evaluator = o_.cancel ? static_cast<RunEvaluator&>(stoppable) : threads;
          Expected<DesignResult> result = Error{""};
          try {
            result = job->run(evaluator, [&](const DesignProgress& p) { report({"design", done, summary_.designs_total, label, &p}); });
          } catch (const DesignStopped&) {
            log.event({{"event", "design_cancelled"}, {"method", m.name}, {"task", t.key}});
            summary_.cancelled = true;
            return rows;
          }
          if (!result) return result.error();
          ++summary_.designs_made;
          log.event({{"event", "design_end"}, {"method", m.name}, {"task", t.key}, {"runs", result->runs_used},
                     {"replayed", job->replayed()}, {"best_mean_cost", result->best_mean_cost}});
        }
        report({"design", ++done, summary_.designs_total, label, nullptr});
        auto file = load_design_file(ddir + "/design.json");
        if (!file) return file.error();
        rows[{m.name, t.key}] = {m.name, t.key, m.kind, "designs/" + name + "/design.json", design_hash(file->text), file->text};
        auto seeds = read_ledger_seeds(ddir + "/evaluations.csv");
        if (!seeds) return seeds.error();
        ledgers.push_back({label, ddir + "/evaluations.csv", std::move(*seeds)});
      }
    }
    for (const auto& [label, path] : s_.reused_ledgers) {
      auto seeds = read_ledger_seeds(path);
      if (!seeds) {
        log.event({{"event", "warning"}, {"message", "check 6 skipped for " + label + ": " + seeds.error().message}});
        continue;
      }
      ledgers.push_back({label, path, std::move(*seeds)});
    }
    // designs.csv in study order: task by task, method by method
    std::vector<DesignRow> ordered;
    for (const LoadedTask& t : s_.tasks)
      for (const StudyMethod& m : st.methods) {
        auto it = rows.find({m.name, t.key});
        if (it == rows.end()) return Error{s_.study.source + ": no design of " + m.name + " on " + t.key};
        ordered.push_back(it->second);
      }
    auto w = write_file_atomically(dir_ + "/designs.csv", designs_csv(ordered));
    if (!w) return w.error();
    // check 6 on the seeds the designs actually used
    for (const StudyIssue& issue : check_seed_disjointness(build_schedule(st), ledgers))
      if (issue.error) return Error{format_issue(s_.study.source, issue)};
    log.event({{"event", "designs"}, {"count", ordered.size()}, {"made", summary_.designs_made}});
    return rows;
  }

  Expected<bool> assessment_phase(StudyLog& log, const std::map<std::pair<std::string, std::string>, DesignRow>& rows) {
    const auto schedule = build_schedule(s_.study);
    std::map<int, const ScheduledRun*> by_order;
    std::vector<const ScheduledRun*> simulated;
    for (const ScheduledRun& r : schedule) {
      by_order[r.order] = &r;
      if (r.environment != "tracking-log") simulated.push_back(&r);
    }
    summary_.runs_total = static_cast<int>(simulated.size());
    std::vector<RunRecord> existing;
    const std::string runs_path = dir_ + "/runs.csv";
    auto writer = RunsWriter::open(runs_path, &existing);
    if (!writer) return writer.error();
    std::set<int> done;
    for (size_t i = 0; i < existing.size(); ++i) {
      const RunRecord& e = existing[i];
      auto it = by_order.find(e.order);
      const ScheduledRun* r = it == by_order.end() ? nullptr : it->second;
      if (!r || r->task != e.task || r->environment != e.environment || r->method != e.method || r->run_index != e.run_index || r->seed != e.seed)
        return Error{runs_path + ":" + std::to_string(i + 2) + ": order " + std::to_string(e.order) +
                     " does not match schedule.csv: the record belongs to another schedule"};
      if (!done.insert(e.order).second) return Error{runs_path + ":" + std::to_string(i + 2) + ": order " + std::to_string(e.order) + " is recorded twice"};
      // runs.csv is written in schedule order: what a kill leaves is a prefix (issue 14, F7)
      const std::string where = runs_path + ":" + std::to_string(i + 2) + ": ";
      if (i >= simulated.size() || simulated[i]->order != e.order)
        return Error{where + "order " + std::to_string(e.order) + " where the schedule has order " +
                     (i < simulated.size() ? std::to_string(simulated[i]->order) : std::string("none")) +
                     ": a row was removed, inserted or moved (runs.csv is written in schedule order); the study cannot "
                     "be resumed from this directory"};
      const auto design = rows.find({e.method, e.task});
      if (design == rows.end() || design->second.design_hash != e.design_hash)
        return Error{where + "design " + e.design_hash + " of " + e.method + " on " + e.task + " is not the study's (" +
                     (design == rows.end() ? std::string("none") : design->second.design_hash) +
                     " in designs.csv): rows of another design were mixed in"};
      if (e.version != kAutomodeVersion)
        return Error{where + "recorded by automode " + e.version + ", this is " + kAutomodeVersion +
                     ": resumed, the study would mix the runs of two engines; resume it with automode " + e.version};
    }
    summary_.runs_before = static_cast<int>(done.size());
    std::vector<const ScheduledRun*> pending;
    for (const ScheduledRun* r : simulated)
      if (!done.count(r->order)) pending.push_back(r);
    if (o_.max_runs >= 0 && static_cast<long>(pending.size()) > o_.max_runs) pending.resize(static_cast<size_t>(o_.max_runs));

    std::map<std::pair<std::string, std::string>, Design> designs;
    for (const auto& [key, row] : rows) {
      auto d = parse_design(row.design);
      if (!d) return Error{"the design of " + row.method + " on " + row.task + " (" + row.source + "): " + d.error().message};
      designs.emplace(key, std::move(*d));
    }
    log.event({{"event", "assessment_start"}, {"recorded", summary_.runs_before}, {"to_run", pending.size()}, {"total", summary_.runs_total}});
    report({"assessment", summary_.runs_before, summary_.runs_total, "", nullptr});

    // runs finish in any order; rows are written strictly in schedule order, so the file is the
    // same whatever the threads, and a kill leaves a prefix of the schedule to resume from
    std::vector<std::optional<Expected<EvaluationResult>>> results(pending.size());
    std::mutex mutex;
    size_t written = 0;
    std::optional<Error> failure;
    parallel_for(pending.size(), o_.jobs, [&](size_t k) {
      if (cancelled()) return false;
      const ScheduledRun& r = *pending[k];
      const Design& d = designs.at({r.method, r.task});
      const World& w = *worlds_.at(r.task);
      auto res = r.environment == "pseudo-reality" ? evaluate_pseudo_reality(w, d, r.seed, s_.profile) : evaluate_run(w, d, r.seed);
      std::lock_guard<std::mutex> lock(mutex);
      results[k] = std::move(res);
      while (!failure && written < pending.size() && results[written]) {
        const ScheduledRun& p = *pending[written];
        const Expected<EvaluationResult>& x = *results[written];
        const bool controller_failed = !x && designs.at({p.method, p.task}).kind == Design::Kind::External;
        if (!x && !controller_failed) {
          failure = Error{"run " + std::to_string(p.order) + " (" + p.method + " on " + p.task + ", " + p.environment + "): " + x.error().message};
          break;
        }
        RunRecord rec;
        rec.order = p.order;
        rec.task = p.task;
        rec.environment = p.environment;
        rec.method = p.method;
        rec.run_index = p.run_index;
        rec.seed = p.seed;
        if (controller_failed) {
          // a U-Human controller that crashes, hangs or gives a bad speed fails its run, not the
          // study: a major failure (ranked last), its message in the log
          rec.score = 0;
          rec.flags = {"major_failure", "controller_failure"};
          log.event({{"event", "controller_failure"}, {"order", p.order}, {"method", p.method}, {"task", p.task},
                     {"seed", p.seed}, {"message", x.error().message}});
        } else {
          rec.score = x->score;
          rec.flags = x->flags;
        }
        rec.cost = run_cost(rec.score, w_of(p.task).task.objective.direction, rec.flags);
        rec.design_hash = rows.at({p.method, p.task}).design_hash;
        rec.version = kAutomodeVersion;
        auto a = (*writer)->append(rec);
        if (!a) {
          failure = a.error();
          break;
        }
        results[written].reset();
        ++written;
        ++summary_.runs_recorded;
        report({"assessment", summary_.runs_before + summary_.runs_recorded, summary_.runs_total,
                p.method + " on " + p.task + " (" + p.environment + "), run " + std::to_string(p.run_index), nullptr});
      }
      return !failure;  // a failed run or row stops handing out runs (under the lock)
    });
    summary_.cancelled = cancelled() && written < pending.size();
    log.event({{"event", failure ? "assessment_failed" : "assessment_end"}, {"recorded", summary_.runs_recorded},
               {"complete", summary_.complete()}, {"cancelled", summary_.cancelled}});
    if (failure) return *failure;
    return true;
  }

  const World& w_of(const std::string& task) const { return *worlds_.at(task); }

  const LoadedStudy& s_;
  std::string dir_;
  const StudyRunOptions& o_;
  std::map<std::string, std::unique_ptr<World>> worlds_;
  StudyRunSummary summary_;
};

}  // namespace

Expected<StudyRunSummary> run_study(const LoadedStudy& study, const std::string& dir, const StudyRunOptions& options) {
  bool fresh = false;
  auto ready = prepare_dir(study, dir, build_schedule(study.study), fresh);
  if (!ready) return ready.error();
  return Runner(study, dir, options).run(fresh);
}

Expected<StudyRunSummary> resume_study(const std::string& dir, const StudyRunOptions& options) {
  auto study = load_study_snapshot(dir);
  if (!study) return study.error();
  bool fresh = false;
  auto ready = prepare_dir(*study, dir, build_schedule(study->study), fresh);
  if (!ready) return ready.error();
  return Runner(*study, dir, options).run(false);
}

}  // namespace automode
