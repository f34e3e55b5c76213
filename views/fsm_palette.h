#pragma once
/// The module palette of the FSM editor: the registry's behaviours and conditions as lists.
/// Clicking a behaviour asks for a new state; the current behaviour and condition are what the
/// canvas uses for a double-click and for a dragged transition.
#include <QWidget>

class QListWidget;
class QListWidgetItem;

namespace automode::views {

class FsmPalette : public QWidget {
  Q_OBJECT

 public:
  explicit FsmPalette(QWidget* parent = nullptr);

  int currentBehaviour() const;
  void setCurrentBehaviour(int behaviour);
  int currentCondition() const;
  void setCurrentCondition(int condition);

  QListWidget* behaviourList() const { return behaviours_; }
  QListWidget* conditionList() const { return conditions_; }

 signals:
  /// a behaviour was clicked: add a state with it
  void behaviourActivated(int behaviour);
  void currentBehaviourChanged(int behaviour);
  void currentConditionChanged(int condition);

 private:
  QListWidget* behaviours_;
  QListWidget* conditions_;
};

}  // namespace automode::views
