#pragma once
/// The arena view with its playback controls: play/pause, step, reset, seed, a log-spaced speed
/// ladder (0.1× … 1000×, max) with the measured real-time factor, visualisation on/off, overlays,
/// a time slider to scrub a run, and the objective's value and plot beside the view.
///
/// One tick is shown at a time, live or scrubbed: the arena, the slider's handle, the time label,
/// F and the plot's cursor all show that tick. Scrubbing pauses the run; Play goes back to the
/// live tick and continues (a run cannot rewind); Step while scrubbed shows the next recorded tick.
#include <QElapsedTimer>
#include <QList>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>
#include <memory>
#include <vector>

#include "app/playback_controller.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace automode::views {
class ArenaView;
class ObjectivePlot;
}  // namespace automode::views

namespace automode::studio {

class ArenaPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ArenaPanel(QWidget* parent = nullptr);

  /// the speed ladder; kMaxSpeed (0) last
  static const std::vector<double>& speedLadder();

  void setWorld(std::shared_ptr<const World> world);
  /// a new design to play from tick 0; labels name each PFSM state for the legend
  void setDesign(std::shared_ptr<const Design> design, const QStringList& state_labels);
  /// loads `seed` and plays it from tick 0 (a test's seed, double-clicked)
  void replaySeed(quint64 seed);
  PlaybackController* playback() { return &playback_; }
  views::ArenaView* view() { return view_; }
  views::ObjectivePlot* plot() { return plot_; }
  QSlider* timeSlider() { return slider_; }
  QComboBox* speedChoice() { return speed_; }
  /// distinct pictures handed to the view so far (frame-rate measurement)
  long framesShown() const { return frames_shown_; }
  /// the tick the panel shows (arena, slider, time, F, the plot's cursor)
  int shownTick() const { return shown_tick_; }
  /// true while the user looks at a recorded tick behind the live run
  bool scrubbed() const { return scrubbed_; }
  /// true while the F plot is being recomputed from the history (after ticks went unshown)
  bool plotRefilling() const;

  /// play/pause (Space), step (.), reset (Ctrl+R), faster (]), slower ([), fit the arena view
  /// (Ctrl+Shift+A); added to this panel (window-wide shortcuts), for the Run menu and Help's list.
  /// Space works wherever the focus is but in a text field (app/playback_shortcuts.h).
  QList<QAction*> playbackActions() const;
  QAction* playPauseAction() const { return play_action_; }

 signals:
  /// the run ended with F = score (shown, and recorded by a design session)
  void runFinished(quint64 seed, double score);
  /// the run could not start or stopped early (a failing U-Human controller); the message names the seed
  void runFailed(const QString& message);
  /// a new tick handed to the view: live, scrubbed or reloaded (not the in-between frames of slow motion)
  void frameShown(const automode::views::ArenaSnapshot& snapshot);

 private:
  void reload();
  void onRunLoaded();
  void onFrame();
  void onScrub(int tick);
  void togglePlay();
  void step();
  void changeSpeed(int by);
  void updateButtons();
  /// hands `s` to the view (trails filled from the history up to it) and shows its tick everywhere
  void showTick(const views::ArenaSnapshot& s);
  void showTime(int tick);
  void showLiveProgress();
  /// trails of `robots` robots up to `tick` from the history (every tick, not only the shown ones)
  void syncTrails(int tick, size_t robots);
  void startPlotRefill();
  void refillPlotSlice();
  int plotStride() const;

  PlaybackController playback_;
  std::shared_ptr<const World> world_;
  std::shared_ptr<const Design> design_;
  views::ArenaView* view_;
  views::ObjectivePlot* plot_;
  QLabel* objective_;
  QLabel* time_;
  QLabel* rtf_;
  QLabel* message_;
  QToolButton* play_;
  QToolButton* step_;
  QToolButton* reset_;
  QSpinBox* seed_;
  QComboBox* speed_;
  QCheckBox* visualisation_;
  QToolButton* overlays_;
  QAction* rays_;
  QAction* links_;
  QAction* trails_;
  QAction* region_;
  QSlider* slider_;
  QTimer* frames_;
  QAction* play_action_;
  QAction* step_action_;
  QAction* reset_action_;
  QAction* faster_action_;
  QAction* slower_action_;
  QAction* fit_action_;
  long frames_shown_ = 0;
  long quiet_frames_ = 0;
  views::ArenaSnapshot previous_, current_;  ///< the last two ticks received, for smooth slow motion
  QElapsedTimer since_current_;
  int shown_tick_ = -1;
  bool scrubbed_ = false;
  int trail_tick_ = -1;  ///< the view's trails hold every tick up to this one (−1: none)
  // the F plot: live points, and a recomputation from the history when ticks went unshown
  int plot_tick_ = -1;      ///< tick of the last live point
  bool plot_gap_ = false;   ///< some run of unshown ticks is wider than the plot's sampling
  QTimer* refill_;
  std::vector<QPointF> refill_points_;
  int refill_next_ = 0, refill_upto_ = -1, refill_stride_ = 1;
};

}  // namespace automode::studio
