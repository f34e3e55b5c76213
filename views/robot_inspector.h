#pragma once
/// The robot selected in the arena, tick by tick: its PFSM state, pose, sensor readings (8
/// proximity, 8 light, ground, neighbour count, the attraction vector), wheel speeds and its last
/// transitions, with a "follow" switch for the arena. Lays itself out in columns when it is wide
/// and short (a bottom dock) and in one column when tall (a side dock).
#include <QHash>
#include <QStringList>
#include <QWidget>
#include <vector>

#include "views/arena_snapshot.h"

class QBoxLayout;
class QCheckBox;
class QLabel;

namespace automode::views {

/// One transition a robot took: at tick `tick` (the tick whose step changed the state) from → to.
struct RobotTransition {
  int tick = 0;
  int from = 0;
  int to = 0;
  bool operator==(const RobotTransition&) const = default;
};

class RobotInspector : public QWidget {
  Q_OBJECT

 public:
  explicit RobotInspector(QWidget* parent = nullptr);

  /// names of the PFSM states ("S0 exploration"), for the state line and the transitions
  void setStateLabels(QStringList labels);
  /// seconds per tick, for the times of the transitions
  void setTickSeconds(double seconds) { tick_s_ = seconds; }
  /// Shows robot `robot` (0-based) of `snapshot`; `last` are its latest transitions, newest first.
  /// A robot out of range shows the hint to click one.
  void showRobot(int robot, const ArenaSnapshot& snapshot, const std::vector<RobotTransition>& last);
  void clear();
  int robot() const { return robot_; }

  bool follow() const;
  void setFollow(bool on);

  /// the text of one field, by name: "title", "note" (readings not recorded), "state", "pose",
  /// "proximity", "light", "ground", "neighbours", "attraction", "wheels", "transitions"
  QString field(const QString& name) const;

 signals:
  void followChanged(bool on);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  QLabel* value(const QString& name) const;
  QString stateName(int state) const;

  QHash<QString, QLabel*> fields_;
  QStringList labels_;
  double tick_s_ = 0.1;
  int robot_ = -1;
  QBoxLayout* columns_;
  QLabel* title_;
  QCheckBox* follow_;
  QWidget* body_;
};

}  // namespace automode::views
