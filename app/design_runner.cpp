#include "app/design_runner.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cancellable_evaluator.h"
#include "core/util/json_document.h"
#include "core/util/text_file.h"
#include "experiments/records/design_file.h"
#include "simulation/evaluation.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_file.h"

namespace automode::studio {

namespace {
constexpr auto kProgressInterval = std::chrono::milliseconds(50);  // ≤ 20 signals a second
}  // namespace

Expected<std::pair<std::string, double>> read_design_result(const std::string& path) {
  auto file = load_design_file(path);  // the one design.json reader
  if (!file) return file.error();
  if (file->kind != "design") return Error{path + ": not a design result: expected a design.json"};
  if (!file->has_mean_cost) return Error{path + ": best: expected a number \"mean_cost\""};
  return std::make_pair(file->text, file->mean_cost);
}

Expected<DesignBudgetUse> read_design_budget_use(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) return text.error();
  const auto j = parse_json_or_discarded(*text);
  if (j.is_discarded() || !j.is_object() || !j.contains("simulations_used") || !j["simulations_used"].is_number_integer() ||
      !j.contains("budget") || !j["budget"].is_number_integer())
    return Error{path + ": not a design result: expected \"simulations_used\" and \"budget\""};
  DesignBudgetUse u;
  u.used = j["simulations_used"].get<long>();
  u.budget = j["budget"].get<long>();
  u.iterations = json_value_or(j, "iterations", 0);
  u.stop_reason = json_value_or(j, "stop_reason", std::string());
  return u;
}

DesignRunner::DesignRunner(QObject* parent) : QObject(parent) {}

DesignRunner::~DesignRunner() {
  if (cancel_) *cancel_ = true;
  join();
}

void DesignRunner::join() {
  if (worker_.joinable()) worker_.join();
}

bool DesignRunner::start(const DesignSettings& settings, const QString& out_dir, int jobs) {
  if (running_) {
    error_ = tr("a design is already running");
    return false;
  }
  if (out_dir.trimmed().isEmpty()) {
    error_ = tr("no output directory");
    return false;
  }
  auto task = parse_task_json(settings.task_text, settings.task_name.empty() ? "the task" : settings.task_name);
  if (!task) {
    error_ = QString::fromStdString(task.error().message);
    return false;
  }
  auto job = DesignJob::create(out_dir.trimmed().toStdString(), settings);
  if (!job) {
    error_ = QString::fromStdString(job.error().message);
    return false;
  }
  return launch(std::move(*job), jobs);
}

bool DesignRunner::resume(const QString& dir, int jobs) {
  if (running_) {
    error_ = tr("a design is already running");
    return false;
  }
  auto job = DesignJob::resume(dir.trimmed().toStdString());
  if (!job) {
    error_ = QString::fromStdString(job.error().message);
    return false;
  }
  if (job->finished()) {
    auto result = read_design_result(job->dir() + "/design.json");
    if (!result) {
      error_ = QString::fromStdString(result.error().message);
      return false;
    }
    error_.clear();
    dir_ = QString::fromStdString(job->dir());
    settings_ = job->settings();
    running_ = true;
    // reported like any other end, from the event loop, so callers see one code path
    QMetaObject::invokeMethod(this, [this, text = QString::fromStdString(result->first), cost = result->second] {
      running_ = false;
      emit finished(text, cost, dir_);
    }, Qt::QueuedConnection);
    return true;
  }
  return launch(std::move(*job), jobs);
}

bool DesignRunner::launch(DesignJob job, int jobs) {
  join();  // a previous worker has reported and is exiting
  error_.clear();
  dir_ = QString::fromStdString(job.dir());
  settings_ = job.settings();
  if (jobs <= 0) jobs = default_jobs();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  running_ = true;
  worker_ = std::thread([this, job = std::move(job), jobs, cancel = cancel_]() mutable {
    // every end goes through the event loop; the worker is joined there
    auto end = [this](auto&& emit_end) {
      QMetaObject::invokeMethod(this, [this, emit_end] {
        join();
        running_ = false;
        emit_end();
      }, Qt::QueuedConnection);
    };
    auto post = [this](const DesignProgress& p) {
      QMetaObject::invokeMethod(this, [this, p] { emit progress(p); }, Qt::QueuedConnection);
    };
    auto task = parse_task_json(job.settings().task_text, job.dir() + "/settings.json task_file");
    if (!task) {
      end([this, m = QString::fromStdString(task.error().message)] { emit failed(m); });
      return;
    }
    const World world(*task);
    ThreadedRunEvaluator threads(world, jobs);
    CancellableEvaluator guarded(threads, *cancel, static_cast<size_t>(2 * jobs));
    // the callback comes from whichever thread finished a run, one call at a time
    DesignProgress latest;
    bool latest_posted = true;
    auto last_post = std::chrono::steady_clock::now() - kProgressInterval;
    auto on_progress = [&](const DesignProgress& p) {
      latest = p;
      latest_posted = false;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_post >= kProgressInterval) {
        last_post = now;
        latest_posted = true;
        post(p);
      }
    };
    try {
      auto result = job.run(guarded, on_progress);
      if (!latest_posted) post(latest);
      if (!result) {
        end([this, m = QString::fromStdString(result.error().message)] { emit failed(m); });
        return;
      }
      end([this, text = QString::fromStdString(result->best), cost = result->best_mean_cost, d = QString::fromStdString(job.dir())] {
        emit finished(text, cost, d);
      });
    } catch (const RunsCancelled&) {
      if (!latest_posted) post(latest);
      end([this] { emit cancelled(); });
    } catch (const std::exception& e) {
      end([this, m = QString::fromStdString(job.dir() + ": " + e.what())] { emit failed(m); });
    }
  });
  return true;
}

void DesignRunner::cancel() {
  if (cancel_) *cancel_ = true;
}

}  // namespace automode::studio
