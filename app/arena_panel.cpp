#include "app/arena_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "views/arena_view.h"
#include "views/snapshot_interpolation.h"
#include "views/series_plot.h"

namespace automode::studio {

namespace {
/// F for the label; "–" at a scrubbed tick whose F was not computed
QString objective_text(double f) { return std::isnan(f) ? QStringLiteral("–") : QString::number(f, 'g', 6); }

QString speed_name(double s) {
  if (s == PlaybackController::kMaxSpeed) return QObject::tr("max");
  return QString::number(s) + QStringLiteral("×");
}
}  // namespace

const std::vector<double>& ArenaPanel::speedLadder() {
  static const std::vector<double> ladder = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000,
                                             PlaybackController::kMaxSpeed};
  return ladder;
}

ArenaPanel::ArenaPanel(QWidget* parent) : QWidget(parent) {
  view_ = new views::ArenaView;
  view_->setMinimumSize(360, 360);
  plot_ = new views::ObjectivePlot;
  plot_->setMinimumSize(220, 150);
  objective_ = new QLabel;
  objective_->setStyleSheet("font-size: 16pt; font-weight: bold");
  time_ = new QLabel;
  rtf_ = new QLabel;
  message_ = new QLabel;
  message_->setStyleSheet("color: #b00020");
  message_->setWordWrap(true);

  play_ = new QPushButton(tr("Play"));
  play_->setShortcut(Qt::Key_Space);
  step_ = new QPushButton(tr("Step"));
  reset_ = new QPushButton(tr("Reset"));
  seed_ = new QSpinBox;
  seed_->setRange(1, 2'000'000'000);
  seed_->setValue(1);
  seed_->setPrefix(tr("seed "));
  speed_ = new QComboBox;
  for (double s : speedLadder()) speed_->addItem(speed_name(s), s);
  speed_->setCurrentText(speed_name(1));
  visualisation_ = new QCheckBox(tr("visualisation"));
  visualisation_->setChecked(true);
  rays_ = new QCheckBox(tr("proximity rays"));
  links_ = new QCheckBox(tr("RAB links"));
  trails_ = new QCheckBox(tr("trails"));
  region_ = new QCheckBox(tr("region"));
  region_->setChecked(true);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setRange(0, 0);

  auto* controls = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{play_, step_, reset_, seed_, speed_, rtf_}) controls->addWidget(w);
  controls->addStretch(1);
  auto* overlays = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{visualisation_, rays_, links_, trails_, region_}) overlays->addWidget(w);
  overlays->addStretch(1);
  auto* timeline = new QHBoxLayout;
  timeline->addWidget(slider_, 1);
  timeline->addWidget(time_);

  auto* side = new QVBoxLayout;
  side->addWidget(new QLabel(tr("Objective F")));
  side->addWidget(objective_);
  side->addWidget(plot_, 1);
  side->addStretch(0);
  auto* body = new QHBoxLayout;
  body->addWidget(view_, 3);
  body->addLayout(side, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(body, 1);
  layout->addLayout(timeline);
  layout->addLayout(controls);
  layout->addLayout(overlays);
  layout->addWidget(message_);

  frames_ = new QTimer(this);
  frames_->setInterval(16);  // ~60 frames per second
  connect(frames_, &QTimer::timeout, this, &ArenaPanel::onFrame);
  frames_->start();

  connect(play_, &QPushButton::clicked, this, [this] {
    if (playback_.playing()) playback_.pause(); else playback_.play();
  });
  connect(step_, &QPushButton::clicked, &playback_, &PlaybackController::stepOnce);
  connect(reset_, &QPushButton::clicked, this, &ArenaPanel::reload);
  connect(seed_, &QSpinBox::editingFinished, this, [this] {
    if (playback_.seed() != static_cast<uint64_t>(seed_->value())) reload();
  });
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int index) { playback_.setSpeed(speed_->itemData(index).toDouble()); });
  connect(visualisation_, &QCheckBox::toggled, this, [this](bool on) {
    playback_.setVisualisation(on);
    view_->setEnabled(on);
  });
  auto overlays_changed = [this] {
    view_->setOverlays({rays_->isChecked(), links_->isChecked(), trails_->isChecked(), region_->isChecked()});
  };
  for (QCheckBox* box : {rays_, links_, trails_, region_}) connect(box, &QCheckBox::toggled, this, overlays_changed);
  connect(slider_, &QSlider::valueChanged, this, &ArenaPanel::onScrub);
  connect(&playback_, &PlaybackController::playingChanged, this, &ArenaPanel::updateButtons);
  connect(&playback_, &PlaybackController::runFinished, this, [this](double score) {
    onFrame();
    showFinalPlot();
    emit runFinished(playback_.seed(), score);
  });
  connect(&playback_, &PlaybackController::runFailed, this, [this](const QString& message) {
    message_->setText(tr("Run stopped: %1").arg(message));
    onFrame();
    emit runFailed(message);
  });
  updateButtons();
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
  view_->clearTrails();
  plot_->clear();
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, playback_.totalTicks());
    slider_->setValue(0);
  }
  previous_ = {};
  current_ = {};
  if (playback_.takeSnapshot(current_)) view_->setSnapshot(current_);
  plot_->append(0, current_.objective);
  objective_->setText(objective_text(current_.objective));
  updateButtons();
}

void ArenaPanel::onFrame() {
  if (!playback_.loaded()) return;
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  views::ArenaSnapshot s;
  const bool fresh = playback_.takeSnapshot(s);
  if (fresh) {
    previous_ = std::move(current_);
    current_ = std::move(s);
    since_current_.restart();
    plot_->append(current_.time_s, current_.objective);
    objective_->setText(objective_text(current_.objective));
  }
  // a tick slower than a frame: show the swarm part of the way from the previous tick to this one
  const double speed = playback_.speed();
  const double tick_wall_ms = speed > 0 ? 1000 * tick_s / speed : 0;
  const bool smooth = playback_.playing() && tick_wall_ms > frames_->interval() && !previous_.robots.empty() &&
                      previous_.tick + 1 == current_.tick;
  if (smooth) {
    view_->setSnapshot(views::interpolate_snapshots(previous_, current_, since_current_.elapsed() / tick_wall_ms));
    ++frames_shown_;
  } else if (fresh) {
    view_->setSnapshot(current_);
    ++frames_shown_;
  }
  // labels and slider: every frame while watching, four times a second when visualisation is off
  if (!playback_.visualisation() && playback_.playing() && ++quiet_frames_ % 15 != 0) return;
  const double rtf = playback_.measuredRealTimeFactor();
  rtf_->setText(playback_.playing() ? tr("real-time factor %1").arg(rtf, 0, 'f', rtf < 10 ? 2 : 0) : QString());
  const int tick = playback_.tick();
  showTime(tick);
  if (playback_.playing() || slider_->value() < tick) {
    const QSignalBlocker block(slider_);
    slider_->setValue(tick);
  }
}

void ArenaPanel::onScrub(int tick) {
  if (playback_.playing()) playback_.pause();
  tick = std::min(tick, playback_.historyFrames() - 1);  // only what has been simulated can be shown
  views::ArenaSnapshot s;
  if (!playback_.historySnapshot(tick, s)) return;
  view_->clearTrails();
  view_->setSnapshot(s);
  objective_->setText(objective_text(s.objective));
  showTime(tick);
}

void ArenaPanel::showTime(int tick) {
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  time_->setText(tr("%1 / %2 s").arg(tick * tick_s, 0, 'f', 1).arg(playback_.totalTicks() * tick_s, 0, 'f', 0));
}

void ArenaPanel::showFinalPlot() {
  const std::vector<double> values = playback_.objectiveHistory();
  const double tick_s = world_ ? world_->task.tick_s : 0.1;
  std::vector<QPointF> series;
  series.reserve(values.size());
  for (size_t t = 0; t < values.size(); ++t)
    if (!std::isnan(values[t])) series.emplace_back(t * tick_s, values[t]);  // F is kept for shown ticks
  plot_->setSeries(std::move(series));
}

void ArenaPanel::updateButtons() {
  play_->setText(playback_.playing() ? tr("Pause") : tr("Play"));
  play_->setEnabled(playback_.loaded() && !playback_.finished());
  step_->setEnabled(playback_.loaded() && !playback_.finished());
}

}  // namespace automode::studio
