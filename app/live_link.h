#pragma once
/// The live link between the swarm and the PFSM: for every tick the arena shows (playing or
/// scrubbed), the graph gets the robots per state and a flash on each transition taken since the
/// previous shown tick; the robot selected in the arena gets its state ringed in the graph and the
/// robot inspector filled. Works on the GUI thread from the snapshots and the run's history only:
/// the run thread does nothing for it.
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QStringList>
#include <array>
#include <deque>
#include <functional>
#include <vector>

#include "simulation/design.h"
#include "views/arena_snapshot.h"
#include "views/fsm_live_overlay.h"
#include "views/robot_inspector.h"

class QTimer;

namespace automode::views {
class ArenaView;
class FsmCanvas;
}  // namespace automode::views

namespace automode::studio {

class ArenaPanel;

class LiveLink : public QObject {
  Q_OBJECT
 public:
  /// how long a transition stays lit, wall time
  static constexpr int kFlashMs = 300;
  /// transitions kept per robot for the inspector
  static constexpr int kKeptTransitions = 8;
  /// at most this many ticks of history are read per shown tick (a jump further back or ahead
  /// reads only its last kMaxScanTicks ticks: older transitions of a long jump are not listed)
  static constexpr int kMaxScanTicks = 3000;

  /// The robots' states at ticks first..last of the run shown, tick-major (robots per tick as in
  /// the snapshots); false if the history does not hold them.
  using StatesSource = std::function<bool(int first, int last, std::vector<int>& states)>;

  explicit LiveLink(QObject* parent = nullptr);

  /// Connects an arena panel (its shown ticks, its view's selection and follow switch and its run's
  /// history), a PFSM canvas (the overlay) and a robot inspector; any may be null.
  void attach(ArenaPanel* arena, views::FsmCanvas* canvas, views::RobotInspector* inspector);
  void setStatesSource(StatesSource source) { states_ = std::move(source); }
  /// A PFSM design gets counts on its states; a network or a controller none (its graph, if any,
  /// is not the one running). Labels name the states in the inspector. Forgets the run shown.
  void setDesign(const Design& design, const QStringList& state_labels);

  /// the overlay last handed to the canvas
  const views::FsmLiveState& overlay() const { return overlay_; }
  /// robot's latest transitions up to the tick shown, newest first
  std::vector<views::RobotTransition> transitions(int robot) const;
  /// true if the readings of `tick` were kept (the tick was shown live)
  bool recorded(int tick) const;
  int selectedRobot() const { return selected_; }

 public slots:
  /// a tick the arena shows (live, scrubbed or after a reload)
  void showFrame(const views::ArenaSnapshot& snapshot);
  /// the robot selected in the arena, -1 for none
  void selectRobot(int robot);

 signals:
  /// after every change of the overlay (a frame, a selection, a fading flash)
  void overlayChanged(const views::FsmLiveState& state);

 private:
  void forget();
  /// reads ticks (from, to] from the history (at most kMaxScanTicks) and records the transitions
  /// in them; false if the history could not be read
  bool scan(int from, int to, bool flash);
  void record(int tick, int robot, int from, int to, bool flash);
  void fadeFlashes();
  void remember(const views::ArenaSnapshot& live);
  void showInspector();
  void publish();

  struct ActiveFlash {
    int from = 0, to = 0;
    qint64 lit_ms = 0;
  };

  QPointer<views::FsmCanvas> canvas_;
  QPointer<views::RobotInspector> inspector_;
  QPointer<views::ArenaView> view_;
  StatesSource states_;
  bool fsm_ = true;
  int state_count_ = 0;

  views::ArenaSnapshot shown_;  ///< the tick shown last (the inspector's source between frames)
  bool have_shown_ = false;
  std::vector<int> shown_states_;
  /// what the inspector shows of a robot beyond its pose and state, at every live tick shown
  /// (index = tick; empty for ticks not shown): a scrub back to such a tick still shows its
  /// readings. GUI-side copies of the snapshots, so the run thread records nothing for it.
  struct Recorded {
    std::array<double, 8> proximity{};
    views::RobotReadings readings;
  };
  std::vector<std::vector<Recorded>> recorded_;
  std::vector<std::deque<views::RobotTransition>> recent_;  ///< per robot, newest first
  std::vector<ActiveFlash> flashes_;
  int selected_ = -1;
  views::FsmLiveState overlay_;

  QElapsedTimer clock_;
  QTimer* fade_;
};

}  // namespace automode::studio
