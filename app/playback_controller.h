#pragma once
/// Plays one run of a design on its own thread for the arena view: play, pause, single step,
/// reset, a speed factor (or as fast as possible), and a history of every tick for scrubbing.
/// The GUI thread never touches the live Simulation: it asks for snapshots and reads the history.
#include <QObject>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "app/objective_replay.h"
#include "simulation/design.h"
#include "simulation/simulation.h"
#include "simulation/world.h"
#include "views/arena_snapshot.h"

namespace automode::studio {

/// The run's pose and state at every tick so far (index = tick), and F at the ticks that were
/// shown (NaN at the others: F of a coverage task costs about 1 ms, too much for every tick).
struct PlaybackHistory {
  int robots = 0;
  std::vector<Pose> poses;      ///< tick-major: poses[tick·robots + i]
  std::vector<int> states;
  std::vector<double> objective;
  int frames() const { return static_cast<int>(objective.size()); }
};

class PlaybackController : public QObject {
  Q_OBJECT
 public:
  /// 0 means "as fast as possible"
  static constexpr double kMaxSpeed = 0;

  explicit PlaybackController(QObject* parent = nullptr);
  ~PlaybackController() override;

  /// Stops any run and places the swarm for `seed` (paused at tick 0); the error says why placement failed.
  bool load(std::shared_ptr<const World> world, std::shared_ptr<const Design> design, uint64_t seed, QString* error = nullptr);
  void play();
  void pause();
  /// one tick while paused
  void stepOnce();
  /// back to tick 0 with the same seed
  void reset();
  /// simulated seconds per wall second; kMaxSpeed for unpaced
  void setSpeed(double factor);
  double speed() const { return speed_.load(); }
  /// off: no snapshots are taken while playing (the paper's "visualisation off", for speed)
  void setVisualisation(bool on) { visualisation_ = on; }
  bool visualisation() const { return visualisation_; }

  bool loaded() const { return static_cast<bool>(sim_); }
  bool playing() const { return playing_.load(); }
  bool finished() const { return finished_.load(); }
  int tick() const { return tick_.load(); }
  int totalTicks() const { return total_ticks_; }
  uint64_t seed() const { return seed_; }
  /// why the run stopped before its last tick (a failing U-Human controller, with the seed); empty if not
  QString failure() const;
  /// F at the end of the run (valid once finished())
  double finalScore() const { return final_score_.load(); }
  /// wall seconds from the last play() to the run's last tick, when that play() ran it to the end
  double lastPlaySeconds() const { return last_play_s_.load(); }
  /// simulated seconds per wall second over the last half second of playing
  double measuredRealTimeFactor() const { return rtf_.load(); }

  /// Latest full snapshot, and asks the run thread for a fresh one. Returns false if nothing new.
  bool takeSnapshot(views::ArenaSnapshot& out);
  /// Snapshot rebuilt from the history at `tick` (poses, states and F; no sensor overlays).
  /// GUI thread: F comes from objectiveAt().
  bool historySnapshot(int tick, views::ArenaSnapshot& out);
  int historyFrames() const;
  /// F at every tick simulated so far; NaN where no snapshot was taken
  std::vector<double> objectiveHistory() const;
  /// F at a simulated `tick` (NaN beyond): the value shown live if that tick was shown, else
  /// replayed from the recorded poses into a fresh measure and kept. GUI thread only: about 1 ms
  /// for a coverage task's tick, plus a cheap observe() per tick not yet replayed.
  ObjectiveResult objectiveAt(int tick);
  /// every robot's poses at ticks first..last (clamped to what was simulated), tick-major
  std::vector<Pose> historyPoses(int first, int last) const;
  /// every robot's PFSM state at ticks first..last (clamped likewise), tick-major (the live link's transitions)
  std::vector<int> historyStates(int first, int last) const;

 signals:
  /// emitted (queued to the GUI thread) when the run reaches its last tick
  void runFinished(double score);
  /// emitted (queued) when the design failed during the run: the run stops, the studio goes on
  void runFailed(const QString& message);
  void playingChanged(bool playing);
  /// load() (or reset()) placed a new run at tick 0: views showing the old one start again
  void runLoaded();

 private:
  void stopThread();
  void startThread();
  void runLoop();
  /// one tick with history and snapshot (run thread); while playing, not once pause() has begun
  void advance(bool single);
  void recordFrame(double objective);

  std::shared_ptr<const World> world_;
  std::shared_ptr<const Design> design_;
  std::unique_ptr<Simulation> sim_;
  uint64_t seed_ = 0;
  int total_ticks_ = 0;
  double tick_s_ = 0.1;

  std::thread thread_;
  mutable std::mutex mutex_;  ///< guards latest_, history_ and the wake-up flags
  std::mutex step_mutex_;     ///< held for one tick, so pause() can wait for the tick in progress
  std::condition_variable wake_;
  bool quit_ = false;
  int pending_steps_ = 0;
  std::atomic<bool> playing_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> visualisation_{true};
  std::atomic<bool> snapshot_wanted_{true};
  std::atomic<bool> snapshot_fresh_{false};
  std::atomic<double> speed_{1.0};
  std::atomic<double> rtf_{0};
  std::atomic<double> final_score_{0};
  std::atomic<double> last_play_s_{0};
  QString failure_;  ///< guarded by mutex_
  std::chrono::steady_clock::time_point play_started_;
  std::atomic<int> tick_{0};
  std::atomic<int> load_serial_{0};   ///< bumped by every load(): queued ends of older runs are dropped
  std::atomic<int> pacing_epoch_{0};  ///< bumped when speed or play state changes: restart pacing
  views::ArenaSnapshot latest_;
  PlaybackHistory history_;
  // GUI thread only: F replayed at ticks that were not shown (objectiveAt)
  ObjectiveReplay replay_;
  std::vector<ObjectiveResult> replayed_;
  std::vector<bool> replayed_known_;
};

}  // namespace automode::studio
