#pragma once
/// The module palette of the FSM editor: the registry's behaviours and conditions as lists.
/// A click only chooses the current behaviour or condition (what the canvas uses for a
/// double-click and for a dragged transition); a behaviour is added as a state by dragging it
/// onto the canvas (kBehaviourMimeType) or by double-clicking it.
#include <QWidget>

class QListWidget;
class QListWidgetItem;

namespace automode::views {

/// MIME type of a behaviour dragged from the palette; the data is its id in ASCII digits.
inline constexpr char kBehaviourMimeType[] = "application/x-automode-behaviour";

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
  /// a behaviour was double-clicked: add a state with it
  void behaviourActivated(int behaviour);
  void currentBehaviourChanged(int behaviour);
  void currentConditionChanged(int condition);

 private:
  QListWidget* behaviours_;
  QListWidget* conditions_;
};

}  // namespace automode::views
