#pragma once
/// The arena view with its playback controls: play/pause, step, reset, seed, a log-spaced speed
/// ladder (0.1× … 1000×, max) with the measured real-time factor, visualisation on/off, overlays,
/// a time slider to scrub a run, and the objective's value and plot beside the view.
#include <QElapsedTimer>
#include <QWidget>
#include <memory>

#include "app/playback_controller.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;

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
  QSlider* timeSlider() { return slider_; }
  QComboBox* speedChoice() { return speed_; }
  /// distinct pictures handed to the view so far (frame-rate measurement)
  long framesShown() const { return frames_shown_; }

 signals:
  /// the run ended with F = score (shown, and recorded by a design session)
  void runFinished(quint64 seed, double score);
  /// the run could not start or stopped early (a failing U-Human controller); the message names the seed
  void runFailed(const QString& message);

 private:
  void reload();
  void onFrame();
  void onScrub(int tick);
  void updateButtons();
  void showFinalPlot();
  void showTime(int tick);

  PlaybackController playback_;
  std::shared_ptr<const World> world_;
  std::shared_ptr<const Design> design_;
  views::ArenaView* view_;
  views::ObjectivePlot* plot_;
  QLabel* objective_;
  QLabel* time_;
  QLabel* rtf_;
  QLabel* message_;
  QPushButton* play_;
  QPushButton* step_;
  QPushButton* reset_;
  QSpinBox* seed_;
  QComboBox* speed_;
  QCheckBox* visualisation_;
  QCheckBox* rays_;
  QCheckBox* links_;
  QCheckBox* trails_;
  QCheckBox* region_;
  QSlider* slider_;
  QTimer* frames_;
  long frames_shown_ = 0;
  long quiet_frames_ = 0;
  views::ArenaSnapshot previous_, current_;  ///< the last two ticks received, for smooth slow motion
  QElapsedTimer since_current_;
};

}  // namespace automode::studio
