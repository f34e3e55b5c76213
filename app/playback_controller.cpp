#include "app/playback_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace automode::studio {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

PlaybackController::PlaybackController(QObject* parent) : QObject(parent) {}

PlaybackController::~PlaybackController() { stopThread(); }

void PlaybackController::stopThread() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  quit_ = false;
}

void PlaybackController::startThread() { thread_ = std::thread([this] { runLoop(); }); }

bool PlaybackController::load(std::shared_ptr<const World> world, std::shared_ptr<const Design> design, uint64_t seed,
                              QString* error) {
  const bool was_playing = playing_.load();
  stopThread();
  ++load_serial_;  // the run thread is gone: nothing queued by it belongs to what comes now
  playing_ = false;
  if (was_playing) emit playingChanged(false);
  SimulationOptions options;
  options.sense_unread = true;  // the inspector shows every raw reading
  auto sim = Simulation::create(*world, *design, seed, options);
  if (!sim) {
    if (error) *error = QString::fromStdString(sim.error().message);
    sim_.reset();
    return false;
  }
  world_ = std::move(world);
  design_ = std::move(design);
  sim_ = std::move(*sim);
  seed_ = seed;
  total_ticks_ = sim_->total_ticks();
  tick_s_ = world_->task.tick_s;
  finished_ = false;
  failure_.clear();
  tick_ = 0;
  pending_steps_ = 0;
  final_score_ = 0;
  rtf_ = 0;
  {
    std::lock_guard lock(mutex_);
    history_ = PlaybackHistory{};
    history_.robots = static_cast<int>(sim_->poses().size());
    const size_t frames = static_cast<size_t>(total_ticks_) + 1;
    history_.poses.reserve(frames * history_.robots);
    history_.states.reserve(frames * history_.robots);
    history_.objective.reserve(frames);
    latest_ = views::take_snapshot(*sim_, tick_s_);
    snapshot_fresh_ = true;
    recordFrame(latest_.objective);
  }
  replay_.reset(world_->task.objective.definition.get(), static_cast<int>(sim_->poses().size()), total_ticks_);
  replayed_.assign(static_cast<size_t>(total_ticks_) + 1, ObjectiveResult{});
  replayed_known_.assign(static_cast<size_t>(total_ticks_) + 1, false);
  startThread();
  emit runLoaded();
  return true;
}

void PlaybackController::reset() {
  if (world_ && design_) load(world_, design_, seed_);
}

void PlaybackController::play() {
  if (!sim_ || finished_) return;
  {
    std::lock_guard lock(step_mutex_);
    play_started_ = Clock::now();
  }
  {
    // under the mutex: the run thread checks playing_ under it before it waits, so the wake-up is never lost
    std::lock_guard lock(mutex_);
    playing_ = true;
    ++pacing_epoch_;
  }
  wake_.notify_all();
  emit playingChanged(true);
}

void PlaybackController::pause() {
  if (!playing_.exchange(false)) return;
  { std::lock_guard wait_for_tick(step_mutex_); }  // no tick is in progress when pause() returns
  wake_.notify_all();
  emit playingChanged(false);
}

void PlaybackController::stepOnce() {
  if (!sim_ || finished_) return;
  pause();
  {
    std::lock_guard lock(mutex_);
    ++pending_steps_;
  }
  wake_.notify_all();
}

void PlaybackController::setSpeed(double factor) {
  speed_ = factor < 0 ? kMaxSpeed : factor;
  ++pacing_epoch_;
  wake_.notify_all();
}

void PlaybackController::recordFrame(double objective) {
  const auto poses = sim_->poses();
  const auto states = sim_->states();
  history_.poses.insert(history_.poses.end(), poses.begin(), poses.end());
  history_.states.insert(history_.states.end(), states.begin(), states.end());
  history_.objective.push_back(objective);
}

void PlaybackController::advance(bool single) {
  std::lock_guard step(step_mutex_);
  if (!single && !playing_.load()) return;  // paused between the loop's check and this tick
  sim_->step();  // only the run thread touches the live run while the thread exists
  std::lock_guard lock(mutex_);
  if (!sim_->failure().empty()) {  // a U-Human controller crashed, hung or gave a bad speed
    finished_ = true;
    playing_ = false;
    failure_ = QString::fromStdString("seed " + std::to_string(seed_) + ": " + sim_->failure());
    const QString message = failure_;
    QMetaObject::invokeMethod(this, [this, message, run = load_serial_.load()] {
      if (run != load_serial_) return;  // another run was loaded meanwhile: this one's end is stale
      emit playingChanged(false);
      emit runFailed(message);
    }, Qt::QueuedConnection);
    return;
  }
  tick_ = sim_->tick();
  const bool last = sim_->tick() >= total_ticks_;
  // a single step always shows its result; while playing only when the view asked and wants
  // pictures. F is computed only then: for the coverage tasks it costs about 1 ms per tick.
  const bool snapshot = last || (snapshot_wanted_.load() && (visualisation_.load() || !playing_.load()));
  if (snapshot) {
    latest_ = views::take_snapshot(*sim_, tick_s_);
    snapshot_wanted_ = false;
    snapshot_fresh_ = true;
  }
  recordFrame(snapshot ? latest_.objective : std::numeric_limits<double>::quiet_NaN());
  if (last) {
    finished_ = true;
    playing_ = false;
    final_score_ = latest_.objective;
    last_play_s_ = seconds_since(play_started_);
    const double score = final_score_.load();
    QMetaObject::invokeMethod(this, [this, score, run = load_serial_.load()] {
      if (run != load_serial_) return;  // reset or reloaded before this arrived: not the shown run's score
      emit playingChanged(false);
      emit runFinished(score);
    }, Qt::QueuedConnection);
  }
}

void PlaybackController::runLoop() {
  int epoch = -1;
  Clock::time_point anchor_time, window_time;
  int anchor_tick = 0, window_tick = 0;
  while (true) {
    bool single = false;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_steps_ > 0 || (playing_.load() && !finished_.load()); });
      if (quit_) return;
      if (pending_steps_ > 0) {
        --pending_steps_;
        single = true;
      }
    }
    if (single) {
      if (!finished_) advance(true);
      epoch = -1;
      continue;
    }
    if (epoch != pacing_epoch_.load()) {  // speed or play state changed: pace from here
      epoch = pacing_epoch_.load();
      anchor_time = window_time = Clock::now();
      anchor_tick = window_tick = tick_.load();
    }
    const double speed = speed_.load();
    if (speed != kMaxSpeed) {
      const double due = anchor_tick + speed * seconds_since(anchor_time) / tick_s_;
      if (tick_.load() + 1 > due) {  // ahead of the clock: sleep until the next tick is due
        const double wait_s = (tick_.load() + 1 - due) * tick_s_ / speed;
        std::unique_lock lock(mutex_);
        wake_.wait_for(lock, std::chrono::duration<double>(std::min(wait_s, 0.02)));
        continue;
      }
    }
    advance(false);
    const double window = seconds_since(window_time);
    if (window >= 0.5) {
      rtf_ = (tick_.load() - window_tick) * tick_s_ / window;
      window_time = Clock::now();
      window_tick = tick_.load();
    }
  }
}

QString PlaybackController::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

bool PlaybackController::takeSnapshot(views::ArenaSnapshot& out) {
  std::lock_guard lock(mutex_);
  snapshot_wanted_ = true;
  if (!snapshot_fresh_) return false;
  out = latest_;
  snapshot_fresh_ = false;
  return true;
}

int PlaybackController::historyFrames() const {
  std::lock_guard lock(mutex_);
  return history_.frames();
}

std::vector<double> PlaybackController::objectiveHistory() const {
  std::lock_guard lock(mutex_);
  return history_.objective;
}

bool PlaybackController::historySnapshot(int tick, views::ArenaSnapshot& out) {
  {
    std::lock_guard lock(mutex_);
    if (tick < 0 || tick >= history_.frames()) return false;
    const int n = history_.robots;
    out = views::ArenaSnapshot{};
    out.tick = tick;
    out.total_ticks = total_ticks_;
    out.time_s = tick * tick_s_;
    out.seed = seed_;
    out.robots.resize(n);
    for (int i = 0; i < n; ++i) {
      out.robots[i].pose = history_.poses[static_cast<size_t>(tick) * n + i];
      out.robots[i].state = history_.states[static_cast<size_t>(tick) * n + i];
    }
  }
  ObjectiveResult f = objectiveAt(tick);
  out.objective = f.value;
  out.objective_flags = std::move(f.flags);
  return true;
}

std::vector<Pose> PlaybackController::historyPoses(int first, int last) const {
  std::lock_guard lock(mutex_);
  first = std::max(first, 0);
  last = std::min(last, history_.frames() - 1);
  if (last < first) return {};
  const size_t n = static_cast<size_t>(history_.robots);
  return {history_.poses.begin() + static_cast<std::ptrdiff_t>(first * n),
          history_.poses.begin() + static_cast<std::ptrdiff_t>((last + 1) * n)};
}

std::vector<int> PlaybackController::historyStates(int first, int last) const {
  std::lock_guard lock(mutex_);
  first = std::max(first, 0);
  last = std::min(last, history_.frames() - 1);
  if (last < first) return {};
  const size_t n = static_cast<size_t>(history_.robots);
  return {history_.states.begin() + static_cast<std::ptrdiff_t>(first * n),
          history_.states.begin() + static_cast<std::ptrdiff_t>((last + 1) * n)};
}

ObjectiveResult PlaybackController::objectiveAt(int tick) {
  const auto unknown = ObjectiveResult{std::numeric_limits<double>::quiet_NaN(), {}};
  if (tick < 0 || static_cast<size_t>(tick) >= replayed_known_.size()) return unknown;
  if (replayed_known_[tick]) return replayed_[tick];
  {
    std::lock_guard lock(mutex_);
    if (tick >= history_.frames()) return unknown;
    // a shown tick's F came with its snapshot (its flags are not kept)
    if (!std::isnan(history_.objective[tick])) return {history_.objective[tick], {}};
  }
  if (!replay_.ready()) return unknown;
  if (replay_.observed() > tick) replay_.restart();  // a measure only goes forwards
  const std::vector<Pose> poses = historyPoses(replay_.observed() + 1, tick);
  replay_.observe(poses);
  replayed_[tick] = replay_.current();
  replayed_known_[tick] = true;
  return replayed_[tick];
}

}  // namespace automode::studio
