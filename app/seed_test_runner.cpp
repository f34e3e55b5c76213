#include "app/seed_test_runner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "simulation/design.h"
#include "simulation/evaluation.h"

namespace automode::studio {

namespace {
// at most 20 progress signals a second: a fast task must not flood the event loop
constexpr auto kProgressInterval = std::chrono::milliseconds(50);
}  // namespace

SeedTestRunner::SeedTestRunner(QObject* parent) : QObject(parent) {}

SeedTestRunner::~SeedTestRunner() {
  if (cancel_) *cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool SeedTestRunner::start(std::shared_ptr<const World> world, const QString& design, quint64 first_seed, int count,
                           int jobs) {
  if (running_) {
    error_ = tr("a test is already running");
    return false;
  }
  if (!world) {
    error_ = tr("no task: choose a task first");
    return false;
  }
  if (count < 1) {
    error_ = tr("seed count %1: expected at least 1").arg(count);
    return false;
  }
  auto parsed = parse_design(design.trimmed().toStdString());
  if (!parsed) {
    error_ = QString::fromStdString(parsed.error().message);
    return false;
  }
  if (jobs <= 0) jobs = default_jobs();
  error_.clear();
  if (worker_.joinable()) worker_.join();  // the previous worker has delivered and is exiting
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  running_ = true;
  worker_ = std::thread([this, world, design_value = std::move(*parsed), text = design.trimmed(), first_seed, count, jobs,
                         cancel = cancel_] {
    const auto start = std::chrono::steady_clock::now();
    SeedTestResult r;
    r.design = text;
    r.task_id = QString::fromStdString(world->task.id);
    r.maximise = world->task.objective.direction == Direction::Max;
    // chunks of a few runs per thread, so cancel() takes effect after the runs in flight
    const int chunk = 2 * jobs;
    auto last_report = std::chrono::steady_clock::now() - kProgressInterval;
    for (int at = 0; at < count && !*cancel; at += chunk) {
      std::vector<uint64_t> seeds(static_cast<size_t>(std::min(chunk, count - at)));
      std::iota(seeds.begin(), seeds.end(), static_cast<uint64_t>(first_seed) + static_cast<uint64_t>(at));
      auto results = evaluate_seeds(*world, design_value, seeds, jobs, {}, [&](int n) {
        const int done = at + n;
        const auto now = std::chrono::steady_clock::now();
        if (done == count || now - last_report >= kProgressInterval) {
          last_report = now;
          QMetaObject::invokeMethod(this, [this, done, count] { emit progress(done, count); }, Qt::QueuedConnection);
        }
      });
      for (size_t k = 0; k < seeds.size(); ++k) {
        r.seeds.push_back(seeds[k]);
        if (results[k]) {
          r.scores.push_back(results[k]->score);
        } else {
          r.scores.push_back(std::numeric_limits<double>::quiet_NaN());
          r.failures.push_back({seeds[k], QString::fromStdString(results[k].error().message)});
        }
      }
    }
    r.cancelled = static_cast<int>(r.seeds.size()) < count;
    const auto valid = r.valid_scores();
    r.mean = mean_of(valid);
    r.median = median_of(valid);
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QMetaObject::invokeMethod(this, [this, r] { deliver(r); }, Qt::QueuedConnection);
  });
  return true;
}

void SeedTestRunner::cancel() {
  if (cancel_) *cancel_ = true;
}

void SeedTestRunner::deliver(const SeedTestResult& result) {
  if (worker_.joinable()) worker_.join();  // it posted this as its last act
  running_ = false;
  emit finished(result);
}

}  // namespace automode::studio
