#include "app/arena_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/playback_shortcuts.h"
#include "views/arena_view.h"
#include "views/series_plot.h"
#include "views/snapshot_interpolation.h"

namespace automode::studio {

namespace {
/// F for the label; "–" where F is not known (no run)
QString objective_text(double f) { return std::isnan(f) ? QStringLiteral("–") : QString::number(f, 'g', 6); }

QString speed_name(double s) {
  if (s == PlaybackController::kMaxSpeed) return QObject::tr("max");
  return QString::number(s) + QStringLiteral("×");
}

/// "Step (.)": the action's text with its shortcut, for tool tips
QString with_shortcut(const QAction* a) {
  return QStringLiteral("%1 (%2)").arg(a->text(), a->shortcut().toString(QKeySequence::NativeText));
}

constexpr int kRefillSliceMs = 8;  ///< the plot's recomputation yields to the event loop this often
}  // namespace

const std::vector<double>& ArenaPanel::speedLadder() {
  static const std::vector<double> ladder = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000,
                                             PlaybackController::kMaxSpeed};
  return ladder;
}

ArenaPanel::ArenaPanel(QWidget* parent) : QWidget(parent) {
  view_ = new views::ArenaView;
  // small minimums: at 1280×800 the panel shares the width with the task dock and the editor
  view_->setMinimumSize(200, 200);
  view_->setCaptionVisible(false);  // time, F and seed are the panel's own labels (the caption is cut when narrow)
  plot_ = new views::ObjectivePlot;
  plot_->setMinimumSize(140, 120);
  objective_ = new QLabel;
  objective_->setStyleSheet("font-size: 16pt; font-weight: bold");
  time_ = new QLabel;
  rtf_ = new QLabel;
  rtf_->setToolTip(tr("simulated seconds per wall second over the last half second"));
  message_ = new QLabel;
  message_->setStyleSheet("color: #b00020");
  message_->setWordWrap(true);

  // actions first: the buttons and the menus show them, the shortcuts work window-wide
  auto action = [this](const QString& text, const QKeySequence& keys) {
    auto* a = new QAction(text, this);
    a->setShortcut(keys);
    a->setShortcutContext(Qt::WindowShortcut);
    a->setToolTip(with_shortcut(a));
    addAction(a);
    return a;
  };
  play_action_ = action(tr("Play / pause"), QKeySequence(Qt::Key_Space));
  step_action_ = action(tr("Step"), QKeySequence(Qt::Key_Period));
  reset_action_ = action(tr("Reset"), QKeySequence(tr("Ctrl+R")));
  faster_action_ = action(tr("Faster"), QKeySequence(Qt::Key_BracketRight));
  slower_action_ = action(tr("Slower"), QKeySequence(Qt::Key_BracketLeft));
  fit_action_ = action(tr("Fit the arena view"), QKeySequence(tr("Ctrl+Shift+A")));
  install_space_to_play(this, play_action_);

  // tool buttons: as wide as their text (a push button is at least 80 px in most styles)
  auto button = [](const QString& text, const QAction* a) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setToolTip(with_shortcut(a));
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return b;
  };
  play_ = button(tr("Play"), play_action_);
  play_->setMinimumWidth(std::max(play_->sizeHint().width(),
                                  play_->fontMetrics().horizontalAdvance(tr("Pause")) + play_->sizeHint().width() -
                                      play_->fontMetrics().horizontalAdvance(tr("Play"))));
  step_ = button(tr("Step"), step_action_);
  reset_ = button(tr("Reset"), reset_action_);
  seed_ = new QSpinBox;
  seed_->setRange(1, 2'000'000'000);
  seed_->setValue(1);
  seed_->setPrefix(tr("seed "));
  seed_->setToolTip(tr("the run's seed: placement and noise"));
  speed_ = new QComboBox;
  for (double s : speedLadder()) speed_->addItem(speed_name(s), s);
  speed_->setCurrentText(speed_name(1));
  speed_->setToolTip(tr("playback speed: slower ([) and faster (])"));
  visualisation_ = new QCheckBox(tr("visualisation"));
  visualisation_->setChecked(true);
  visualisation_->setToolTip(tr("off: no pictures while playing, for speed (the paper's visualisation off)"));
  overlays_ = new QToolButton;
  overlays_->setText(tr("Overlays"));
  overlays_->setPopupMode(QToolButton::InstantPopup);
  auto* overlay_menu = new QMenu(overlays_);
  auto overlay = [overlay_menu](const QString& text, bool on) {
    QAction* a = overlay_menu->addAction(text);
    a->setCheckable(true);
    a->setChecked(on);
    return a;
  };
  rays_ = overlay(tr("Proximity rays"), false);
  links_ = overlay(tr("RAB links"), false);
  trails_ = overlay(tr("Trails"), false);
  region_ = overlay(tr("Objective region"), true);
  overlays_->setMenu(overlay_menu);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, 0);
  slider_->setToolTip(tr("scrub the run: pauses it; Play goes back to the live tick"));

  // names for tests and style sheets
  for (auto [w, name] : std::initializer_list<std::pair<QWidget*, const char*>>{
           {objective_, "objective"}, {time_, "time"}, {rtf_, "rtf"}, {message_, "message"}, {play_, "play"},
           {step_, "step"}, {reset_, "reset"}, {seed_, "seed"}, {speed_, "speed"}, {visualisation_, "visualisation"},
           {overlays_, "overlays"}, {slider_, "time slider"}})
    w->setObjectName(QString::fromLatin1(name));
  trails_->setObjectName("trails");

  // three short rows, so every control keeps its size beside the editor at 1280×800
  // the labels as wide as their widest text, so the slider does not jitter as they change
  rtf_->setMinimumWidth(rtf_->fontMetrics().horizontalAdvance(tr("×%1 real time").arg(88888)));
  rtf_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  auto* timeline = new QHBoxLayout;
  timeline->addWidget(slider_, 1);
  timeline->addWidget(time_);
  timeline->addWidget(rtf_);
  auto* controls = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{play_, step_, reset_, seed_}) controls->addWidget(w);
  controls->addStretch(1);
  auto* options = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{speed_, visualisation_, overlays_}) options->addWidget(w);
  options->addStretch(1);

  auto* side = new QVBoxLayout;
  side->addWidget(new QLabel(tr("Objective F")));
  side->addWidget(objective_);
  side->addWidget(plot_, 1);
  auto* body = new QHBoxLayout;
  body->addWidget(view_, 3);
  body->addLayout(side, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(body, 1);
  layout->addLayout(timeline);
  layout->addLayout(controls);
  layout->addLayout(options);
  layout->addWidget(message_);

  frames_ = new QTimer(this);
  frames_->setInterval(16);  // ~60 frames per second
  connect(frames_, &QTimer::timeout, this, &ArenaPanel::onFrame);
  frames_->start();
  refill_ = new QTimer(this);
  refill_->setInterval(0);
  connect(refill_, &QTimer::timeout, this, &ArenaPanel::refillPlotSlice);

  connect(play_action_, &QAction::triggered, this, &ArenaPanel::togglePlay);
  connect(step_action_, &QAction::triggered, this, &ArenaPanel::step);
  connect(reset_action_, &QAction::triggered, this, &ArenaPanel::reload);
  connect(faster_action_, &QAction::triggered, this, [this] { changeSpeed(+1); });
  connect(slower_action_, &QAction::triggered, this, [this] { changeSpeed(-1); });
  connect(fit_action_, &QAction::triggered, view_, &views::ArenaView::resetView);
  connect(play_, &QToolButton::clicked, play_action_, &QAction::trigger);
  connect(step_, &QToolButton::clicked, step_action_, &QAction::trigger);
  connect(reset_, &QToolButton::clicked, reset_action_, &QAction::trigger);
  connect(seed_, &QSpinBox::editingFinished, this, [this] {
    if (playback_.seed() != static_cast<uint64_t>(seed_->value())) reload();
  });
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int index) { playback_.setSpeed(speed_->itemData(index).toDouble()); });
  connect(visualisation_, &QCheckBox::toggled, this, [this](bool on) {
    playback_.setVisualisation(on);
    view_->setEnabled(on);
    // back on: the ticks that went by unshown are drawn in full, trails (next frame) and F
    if (on && (plot_gap_ || playback_.historyFrames() - 1 - plot_tick_ > plotStride())) startPlotRefill();
  });
  auto overlays_changed = [this] {
    view_->setOverlays({rays_->isChecked(), links_->isChecked(), trails_->isChecked(), region_->isChecked()});
    if (trails_->isChecked() && view_->snapshot()) {
      syncTrails(shown_tick_, view_->snapshot()->robots.size());
      view_->setSnapshot(*view_->snapshot());  // the same tick: nothing added, repainted
    }
  };
  for (QAction* a : {rays_, links_, trails_, region_}) connect(a, &QAction::toggled, this, overlays_changed);
  connect(slider_, &QSlider::valueChanged, this, &ArenaPanel::onScrub);
  connect(&playback_, &PlaybackController::playingChanged, this, &ArenaPanel::updateButtons);
  connect(&playback_, &PlaybackController::runLoaded, this, &ArenaPanel::onRunLoaded);
  connect(&playback_, &PlaybackController::runFinished, this, [this](double score) {
    onFrame();
    // F of every tick the plot needs, from the history, without holding up the run's result
    if (plot_gap_) startPlotRefill();
    emit runFinished(playback_.seed(), score);
  });
  connect(&playback_, &PlaybackController::runFailed, this, [this](const QString& message) {
    message_->setText(tr("Run stopped: %1").arg(message));
    onFrame();
    emit runFailed(message);
  });
  updateButtons();
}

QList<QAction*> ArenaPanel::playbackActions() const {
  return {play_action_, step_action_, reset_action_, faster_action_, slower_action_, fit_action_};
}

void ArenaPanel::setWorld(std::shared_ptr<const World> world) {
  world_ = std::move(world);
  view_->setWorld(world_);
  plot_->setDuration(world_->task.duration_s);
  reload();
}

void ArenaPanel::setDesign(std::shared_ptr<const Design> design, const QStringList& state_labels) {
  design_ = std::move(design);
  view_->setStateLabels(state_labels);
  reload();
}

void ArenaPanel::replaySeed(quint64 seed) {
  seed_->setValue(static_cast<int>(seed));
  reload();
  playback_.play();
}

void ArenaPanel::reload() {
  if (!world_ || !design_) return;
  QString error;
  if (!playback_.load(world_, design_, static_cast<uint64_t>(seed_->value()), &error)) {
    message_->setText(design_->kind == Design::Kind::External ? tr("Cannot start the controller: %1").arg(error)
                                                                : tr("Cannot place the swarm: %1").arg(error));
    emit runFailed(error);
    return;
  }
  message_->clear();
}

void ArenaPanel::onRunLoaded() {
  // a new run (reload, the Run menu's reset, a benchmark's load): everything starts at its tick 0
  refill_->stop();
  refill_points_.clear();
  view_->clearTrails();
  trail_tick_ = -1;
  plot_->clear();
  plot_tick_ = -1;
  plot_gap_ = false;
  scrubbed_ = false;
  shown_tick_ = -1;
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, playback_.totalTicks());
    slider_->setValue(0);
  }
  const double total_s = playback_.totalTicks() * (world_ ? world_->task.tick_s : 0.1);
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(tr("%1 / %2 s").arg(total_s, 0, 'f', 1).arg(total_s, 0, 'f', 0)));
  previous_ = {};
  current_ = {};
  if (playback_.takeSnapshot(current_)) {
    plot_->append(0, current_.objective);
    plot_tick_ = 0;
    showTick(current_);
  }
  updateButtons();
}

void ArenaPanel::onFrame() {
  if (!playback_.loaded()) return;
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  const int live = playback_.tick();  // read before the snapshot: a snapshot is never older than this
  views::ArenaSnapshot s;
  const bool fresh = playback_.takeSnapshot(s);
  if (fresh) {
    previous_ = std::move(current_);
    current_ = std::move(s);
    since_current_.restart();
    if (current_.tick > plot_tick_) {
      if (current_.tick - plot_tick_ > plotStride()) plot_gap_ = true;
      plot_->append(current_.time_s, current_.objective);
      plot_tick_ = current_.tick;
    }
  }
  if (scrubbed_) return;  // the user looks at a recorded tick; the run is paused
  // a tick slower than a frame: show the swarm part of the way from the previous tick to this one
  const double speed = playback_.speed();
  const double tick_wall_ms = speed > 0 ? 1000 * tick_s / speed : 0;
  const bool smooth = playback_.playing() && tick_wall_ms > frames_->interval() && !previous_.robots.empty() &&
                      previous_.tick + 1 == current_.tick;
  if (smooth) {
    if (fresh && previous_.tick != shown_tick_) showTick(previous_);  // the picture is one tick behind the run
    view_->setSnapshot(views::interpolate_snapshots(previous_, current_, since_current_.elapsed() / tick_wall_ms));
    ++frames_shown_;
  } else if (fresh || (current_.tick > shown_tick_ && !current_.robots.empty())) {
    showTick(current_);
    ++frames_shown_;
  } else if (!playback_.playing() && live > shown_tick_) {
    // paused between two snapshots (the run went on a little after the last picture): show where it stopped
    views::ArenaSnapshot stopped;
    if (playback_.historySnapshot(live, stopped)) showTick(stopped);
  }
  // with visualisation off the arena is still: the slider and the time follow the run four times a second
  if (!playback_.visualisation() && playback_.playing() && ++quiet_frames_ % 15 == 0) showLiveProgress();
  const double rtf = playback_.measuredRealTimeFactor();
  rtf_->setText(playback_.playing() ? tr("×%1 real time").arg(rtf, 0, 'f', rtf < 10 ? 2 : 0) : QString());
}

void ArenaPanel::showLiveProgress() {
  const int tick = playback_.tick();
  showTime(tick);
  const QSignalBlocker block(slider_);
  slider_->setValue(tick);
}

void ArenaPanel::showTick(const views::ArenaSnapshot& s) {
  if (trails_->isChecked()) {
    syncTrails(s.tick - 1, s.robots.size());  // setSnapshot adds this tick's point
    view_->setSnapshot(s);
    trail_tick_ = s.tick;
  } else {  // hidden trails hold the shown ticks only; they are rebuilt when shown
    view_->setSnapshot(s);
    trail_tick_ = -1;
  }
  shown_tick_ = s.tick;
  emit frameShown(s);
  objective_->setText(objective_text(s.objective));
  if (s.tick > plot_tick_ && !std::isnan(s.objective)) {  // e.g. where a pause stopped between two pictures
    if (s.tick - plot_tick_ > plotStride()) plot_gap_ = true;
    plot_->append(s.time_s, s.objective);
    plot_tick_ = s.tick;
  }
  plot_->setCursorTime(s.time_s, s.objective);
  showTime(s.tick);
  const QSignalBlocker block(slider_);
  slider_->setValue(s.tick);
}

void ArenaPanel::syncTrails(int tick, size_t robots) {
  if (tick < 0 || tick == trail_tick_ || robots == 0) return;
  std::vector<QPolygonF> trails;
  int from = 0;
  if (tick > trail_tick_ && trail_tick_ >= 0 && !view_->trails().empty()) {
    trails = view_->trails();  // shared until appended to
    from = trail_tick_ + 1;
  }
  const std::vector<Pose> poses = playback_.historyPoses(from, tick);
  const size_t n = robots;
  if (poses.size() % n != 0) return;
  if (trails.size() != n) trails.assign(n, {});
  for (QPolygonF& t : trails) t.reserve(t.size() + static_cast<qsizetype>(poses.size() / n));
  for (size_t k = 0; k < poses.size(); ++k) trails[k % n] << QPointF(poses[k].x, poses[k].y);
  view_->setTrails(std::move(trails), tick);
  trail_tick_ = tick;
}

void ArenaPanel::onScrub(int tick) {
  if (playback_.playing()) playback_.pause();
  const int last = playback_.historyFrames() - 1;  // only what has been simulated can be shown
  if (tick > last) {
    tick = last;
    const QSignalBlocker block(slider_);
    slider_->setValue(tick);
  }
  views::ArenaSnapshot s;
  if (!playback_.historySnapshot(tick, s)) return;
  scrubbed_ = tick < playback_.tick();
  showTick(s);
  updateButtons();
}

void ArenaPanel::togglePlay() {
  if (playback_.playing()) {
    playback_.pause();
    return;
  }
  if (scrubbed_) {  // the run cannot rewind: back to the live tick, and on from there
    scrubbed_ = false;
    views::ArenaSnapshot s;
    if (playback_.historySnapshot(playback_.tick(), s)) showTick(s);
    updateButtons();
  }
  playback_.play();
}

void ArenaPanel::step() {
  if (scrubbed_ && shown_tick_ + 1 < playback_.tick()) {  // through the recording, one tick at a time
    views::ArenaSnapshot s;
    if (playback_.historySnapshot(shown_tick_ + 1, s)) showTick(s);
    return;
  }
  if (scrubbed_) {
    scrubbed_ = false;
    updateButtons();
    views::ArenaSnapshot s;
    if (playback_.historySnapshot(playback_.tick(), s)) showTick(s);
    if (shown_tick_ == playback_.tick()) return;  // that was the step: the live tick
  }
  playback_.stepOnce();
}

void ArenaPanel::changeSpeed(int by) {
  // the ladder runs slow → fast with max last
  speed_->setCurrentIndex(std::clamp(speed_->currentIndex() + by, 0, speed_->count() - 1));
}

void ArenaPanel::showTime(int tick) {
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  time_->setText(tr("%1 / %2 s").arg(tick * tick_s, 0, 'f', 1).arg(playback_.totalTicks() * tick_s, 0, 'f', 0));
}

int ArenaPanel::plotStride() const {
  // one F per pixel column of the plot is as dense as it can show
  return std::max(1, playback_.totalTicks() / std::max(plot_->width(), 100));
}

bool ArenaPanel::plotRefilling() const { return refill_->isActive(); }

void ArenaPanel::startPlotRefill() {
  refill_upto_ = playback_.historyFrames() - 1;
  refill_stride_ = plotStride();
  refill_next_ = 0;
  refill_points_.clear();
  plot_gap_ = false;
  refill_->start();
}

void ArenaPanel::refillPlotSlice() {
  // about 1 ms per F of a coverage task: in slices, so the window stays responsive
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  QElapsedTimer slice;
  slice.start();
  while (refill_next_ <= refill_upto_ && slice.elapsed() < kRefillSliceMs) {
    const int tick = refill_next_;
    const double f = playback_.objectiveAt(tick).value;
    if (!std::isnan(f)) refill_points_.emplace_back(tick * tick_s, f);
    refill_next_ = tick == refill_upto_ ? tick + 1 : std::min(tick + refill_stride_, refill_upto_);
  }
  if (refill_next_ <= refill_upto_) return;
  refill_->stop();
  // the live points after the recomputed range (the run may have gone on) follow
  for (const QPointF& p : plot_->series())
    if (p.x() > refill_upto_ * tick_s + tick_s / 2) refill_points_.push_back(p);
  plot_->setSeries(std::move(refill_points_));
  refill_points_.clear();
}

void ArenaPanel::updateButtons() {
  const bool playing = playback_.playing();
  play_->setText(playing ? tr("Pause") : tr("Play"));
  const bool can_run = playback_.loaded() && !playback_.finished();
  play_->setEnabled(can_run);
  play_action_->setEnabled(can_run);
  step_->setEnabled(can_run || scrubbed_);
  step_action_->setEnabled(can_run || scrubbed_);
}

}  // namespace automode::studio
