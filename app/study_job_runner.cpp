#include "app/study_job_runner.h"

#include <chrono>
#include <mutex>

#include "simulation/evaluation.h"

namespace automode::studio {

namespace {
constexpr auto kProgressInterval = std::chrono::milliseconds(50);  // ≤ 20 signals a second
}

StudyJobRunner::StudyJobRunner(QObject* parent) : QObject(parent) {}

StudyJobRunner::~StudyJobRunner() {
  if (cancel_) *cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool StudyJobRunner::start(const QString& study_file, const QString& out_dir, int jobs, long max_runs) {
  if (study_file.trimmed().isEmpty() || out_dir.trimmed().isEmpty()) {
    error_ = tr("a study file and an output directory are needed");
    return false;
  }
  return launch(study_file.trimmed(), out_dir.trimmed(), jobs, max_runs);
}

bool StudyJobRunner::resume(const QString& dir, int jobs, long max_runs) {
  if (dir.trimmed().isEmpty()) {
    error_ = tr("no study directory");
    return false;
  }
  return launch({}, dir.trimmed(), jobs, max_runs);
}

void StudyJobRunner::cancel() {
  if (cancel_) *cancel_ = true;
}

bool StudyJobRunner::launch(QString study_file, QString dir, int jobs, long max_runs) {
  if (running_) {
    error_ = tr("a study is already running");
    return false;
  }
  if (worker_.joinable()) worker_.join();  // the previous worker has reported and is exiting
  error_.clear();
  dir_ = dir;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  running_ = true;
  worker_ = std::thread([this, study_file, dir, jobs = jobs > 0 ? jobs : default_jobs(), max_runs, cancel = cancel_] {
    // every end goes through the event loop, where the worker is joined
    auto end = [this](auto&& emit_end) {
      QMetaObject::invokeMethod(this, [this, emit_end] {
        if (worker_.joinable()) worker_.join();
        running_ = false;
        emit_end();
      }, Qt::QueuedConnection);
    };
    auto post = [this](const StudyJobProgress& p) {
      QMetaObject::invokeMethod(this, [this, p] { emit progress(p); }, Qt::QueuedConnection);
    };
    StudyRunOptions o;
    o.jobs = jobs;
    o.max_runs = max_runs;
    o.cancel = cancel.get();
    // the progress callback comes from the running threads, one call at a time
    StudyJobProgress latest;
    bool latest_posted = true;
    auto last_post = std::chrono::steady_clock::now() - kProgressInterval;
    o.progress = [&](const StudyProgress& p) {
      const bool phase_changed = latest.phase != QString::fromStdString(p.phase);
      latest.phase = QString::fromStdString(p.phase);
      latest.done = p.done;
      latest.total = p.total;
      latest.what = QString::fromStdString(p.what);
      latest.has_design = p.design != nullptr;
      if (p.design) latest.design = *p.design;
      latest_posted = false;
      const auto now = std::chrono::steady_clock::now();
      // a new phase, a finished design and the last run are always shown; the rest at most 20 times a second
      const bool milestone = phase_changed || (p.phase == "design" && !p.design) || p.done == p.total;
      if (now - last_post >= kProgressInterval || milestone) {
        last_post = now;
        latest_posted = true;
        post(latest);
      }
    };
    try {
      Expected<StudyRunSummary> r = Error{""};
      if (study_file.isEmpty()) {
        r = resume_study(dir.toStdString(), o);
      } else {
        StudyLoad load = load_study(study_file.toStdString());
        if (!load.ok()) {
          end([this, m = QString::fromStdString(load.first_error())] { emit failed(m); });
          return;
        }
        r = run_study(*load.study, dir.toStdString(), o);
      }
      if (!latest_posted) post(latest);
      if (!r) {
        end([this, m = QString::fromStdString(r.error().message)] { emit failed(m); });
        return;
      }
      end([this, s = *r] { emit finished(s); });
    } catch (const std::exception& e) {
      end([this, m = QString::fromStdString(dir.toStdString() + ": " + e.what())] { emit failed(m); });
    }
  });
  return true;
}

}  // namespace automode::studio
