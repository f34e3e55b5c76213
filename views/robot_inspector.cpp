#include "views/robot_inspector.h"

#include <QBoxLayout>
#include <QCheckBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QResizeEvent>
#include <cmath>
#include <numbers>

#include "views/state_colours.h"

namespace automode::views {

namespace {

constexpr const char* kFields[] = {"note",      "state",     "pose",  "wheels", "ground",
                                   "neighbours", "attraction", "proximity", "light", "transitions"};
constexpr int kShownTransitions = 8;

QString fixed(double v, int decimals) { return QString::number(v, 'f', decimals); }

// eight readings as two rows of four, in sensor order (front left round to front right)
QString eight(const std::array<double, 8>& v) {
  QString out;
  for (size_t k = 0; k < v.size(); ++k) {
    if (k == 4) out += '\n';
    else if (k > 0) out += ' ';
    out += fixed(v[k], 2);
  }
  return out;
}

QString degrees(double radians) {
  return QString::number(std::lround(std::remainder(radians, 2 * std::numbers::pi) * 180 / std::numbers::pi)) +
         QStringLiteral("°");
}

QString ground_name(double g) {
  if (g < 0.25) return QObject::tr("black");
  if (g > 0.75) return QObject::tr("white");
  return QObject::tr("grey");
}

}  // namespace

RobotInspector::RobotInspector(QWidget* parent) : QWidget(parent) {
  title_ = new QLabel;
  title_->setObjectName("title");
  fields_.insert("title", title_);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  auto* note = new QLabel;
  note->setObjectName("note");
  note->setStyleSheet("color: #666");
  note->setWordWrap(true);
  fields_.insert("note", note);
  follow_ = new QCheckBox(tr("follow"));
  follow_->setToolTip(tr("Keep the arena centred on this robot (dragging the arena turns it off)"));
  connect(follow_, &QCheckBox::toggled, this, &RobotInspector::followChanged);

  const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  auto make = [&](const char* name) {
    auto* l = new QLabel;
    l->setObjectName(name);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setFont(mono);
    fields_.insert(name, l);
    return l;
  };
  auto* motion = new QFormLayout;
  auto* senses = new QFormLayout;
  for (QFormLayout* f : {motion, senses}) {
    f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    f->setLabelAlignment(Qt::AlignLeft);
    f->setVerticalSpacing(2);
  }
  motion->addRow(tr("state"), make("state"));
  motion->addRow(tr("pose"), make("pose"));
  motion->addRow(tr("wheels"), make("wheels"));
  motion->addRow(tr("ground"), make("ground"));
  motion->addRow(tr("neighbours"), make("neighbours"));
  motion->addRow(tr("attraction"), make("attraction"));
  senses->addRow(tr("proximity"), make("proximity"));
  senses->addRow(tr("light"), make("light"));
  value("proximity")->setToolTip(tr("Raw readings of the 8 proximity sensors, front left round to front right"));
  value("light")->setToolTip(tr("Raw readings of the 8 light sensors, front left round to front right"));
  value("attraction")->setToolTip(
      tr("RM1.2's range-and-bearing vector Σ u(bearing)/(1 + range in cm) in the robot frame: the attraction "
         "behaviour steers along α times this"));
  value("state")->setFont(font());
  auto* history = new QVBoxLayout;
  history->addWidget(new QLabel(tr("last transitions")));
  QLabel* transitions = make("transitions");
  transitions->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  history->addWidget(transitions, 1);

  body_ = new QWidget;
  columns_ = new QBoxLayout(QBoxLayout::TopToBottom, body_);
  columns_->setContentsMargins(0, 0, 0, 0);
  columns_->addLayout(motion);
  columns_->addLayout(senses);
  columns_->addLayout(history, 1);

  auto* top = new QHBoxLayout;
  top->addWidget(title_, 1);
  top->addWidget(follow_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(note);
  layout->addWidget(body_, 1);
  clear();
}

QLabel* RobotInspector::value(const QString& name) const { return fields_.value(name); }

QString RobotInspector::field(const QString& name) const {
  const QLabel* l = value(name);
  return l ? l->text() : QString();
}

void RobotInspector::setStateLabels(QStringList labels) { labels_ = std::move(labels); }

QString RobotInspector::stateName(int state) const {
  return state >= 0 && state < labels_.size() ? labels_[state] : QStringLiteral("S%1").arg(state);
}

bool RobotInspector::follow() const { return follow_->isChecked(); }
void RobotInspector::setFollow(bool on) { follow_->setChecked(on); }

void RobotInspector::clear() {
  robot_ = -1;
  title_->setText(tr("No robot selected: click one in the arena"));
  for (const char* name : kFields) value(name)->clear();
  value("state")->setStyleSheet({});
  body_->setEnabled(false);
  follow_->setEnabled(false);
}

void RobotInspector::showRobot(int robot, const ArenaSnapshot& s, const std::vector<RobotTransition>& last) {
  if (robot < 0 || robot >= static_cast<int>(s.robots.size())) return clear();
  robot_ = robot;
  body_->setEnabled(true);
  follow_->setEnabled(true);
  const RobotSnapshot& r = s.robots[static_cast<size_t>(robot)];
  title_->setText(tr("Robot %1 of %2 · tick %3").arg(robot + 1).arg(s.robots.size()).arg(s.tick));
  QLabel* state = value("state");
  state->setText(stateName(r.state));
  // the state's colour, as on the robot's disc and the graph's node
  const QString style = QStringLiteral("border-left: 10px solid %1; padding-left: 4px").arg(state_colour(r.state).name());
  if (state->styleSheet() != style) state->setStyleSheet(style);
  value("pose")->setText(tr("x %1  y %2 m  θ %3").arg(fixed(r.pose.x, 3), fixed(r.pose.y, 3), degrees(r.pose.theta)));

  const RobotReadings& m = r.readings;
  value("note")->setText(m.recorded ? QString() : tr("Sensor readings and wheel speeds were not recorded at this tick "
                                                     "(they are kept for the ticks shown while the run played)."));
  if (m.recorded) {
    value("wheels")->setText(tr("L %1  R %2 m/s").arg(fixed(m.wheels.left, 3), fixed(m.wheels.right, 3)));
    value("ground")->setText(tr("%1 · raw %2 %3 %4")
                                 .arg(ground_name(m.ground_decision), fixed(m.ground[0], 2), fixed(m.ground[1], 2),
                                      fixed(m.ground[2], 2)));
    value("neighbours")->setText(QString::number(m.neighbours));
    const double length = std::hypot(m.attraction.x, m.attraction.y);
    value("attraction")->setText(length > 0 ? tr("%1 at %2").arg(fixed(length, 4), degrees(std::atan2(m.attraction.y, m.attraction.x)))
                                            : tr("0 (nobody heard)"));
    value("proximity")->setText(eight(r.proximity));
    value("light")->setText(eight(m.light));
  } else {
    // a tick rebuilt from the history: the run keeps poses and states of every tick, not readings
    for (const char* name : {"wheels", "ground", "neighbours", "attraction", "proximity", "light"})
      value(name)->setText(QStringLiteral("–"));
  }

  QStringList lines;
  for (int k = 0; k < static_cast<int>(last.size()) && k < kShownTransitions; ++k) {
    const RobotTransition& t = last[static_cast<size_t>(k)];
    lines << tr("%1 s (tick %2)  %3 → %4").arg(fixed(t.tick * tick_s_, 1)).arg(t.tick).arg(stateName(t.from), stateName(t.to));
  }
  value("transitions")->setText(lines.isEmpty() ? tr("none yet") : lines.join('\n'));
}

void RobotInspector::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // a wide, short dock gets columns; a tall one a single column
  const bool wide = event->size().width() > 1.6 * event->size().height() && event->size().width() > 560;
  const auto direction = wide ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
  if (columns_->direction() != direction) columns_->setDirection(direction);
}

}  // namespace automode::views
