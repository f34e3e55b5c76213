#pragma once
/// The property pane of the FSM editor: for the selected state its behaviour and parameters, for
/// the selected transition its condition, target and parameters. Every parameter has a slider and
/// a spin box over its design-space range (integer or real, 0.01 steps), kept in sync; a slider
/// drag is one undo step (FsmDocument merges the changes until the slider is released). A typed
/// value reaches the document on Enter or focus-out; one outside the range is refused with a
/// message (views/checked_spin_box.h), never clamped or truncated.
#include <QString>
#include <QVector>
#include <QWidget>

class QAbstractSpinBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QVBoxLayout;

namespace automode {
struct ParameterSpec;
}

namespace automode::views {

class FsmDocument;

class FsmInspector : public QWidget {
  Q_OBJECT

 public:
  explicit FsmInspector(FsmDocument* document, QWidget* parent = nullptr);

  void showState(int state);
  void showEdge(int state, int edge);
  void clear();

  /// what is shown: (state, -1) for a state, (state, edge) for a transition, (-1, -1) for nothing
  int shownState() const { return state_; }
  int shownEdge() const { return edge_; }

  // the controls of what is shown (nullptr when absent), for the editor and tests
  QComboBox* behaviourCombo() const { return behaviour_; }
  QComboBox* conditionCombo() const { return condition_; }
  QComboBox* targetCombo() const { return target_; }
  QPushButton* makeInitialButton() const { return make_initial_; }
  QSlider* parameterSlider(const QString& flag) const;
  /// a QSpinBox for integer parameters, a QDoubleSpinBox for real ones
  QAbstractSpinBox* parameterSpinBox(const QString& flag) const;

  /// slider units per unit of a real parameter (two decimals, as irace's digits = 2)
  static constexpr int kRealScale = 100;

 signals:
  /// "make initial" moved the shown state to index 0: the canvas should select it
  void selectionRequested(int state, int edge);
  /// a value typed in a spin box was refused (outside the range, too many decimals, not a number),
  /// e.g. "S0 τ (rwm): value 150 outside [1, 100]"; the document keeps its value
  void refused(const QString& message);

 private:
  struct ParamRow {
    QString flag;
    const ParameterSpec* spec = nullptr;
    QSlider* slider = nullptr;
    QSpinBox* int_box = nullptr;
    QDoubleSpinBox* real_box = nullptr;
  };

  void documentChanged();
  void rebuild();
  void updateValues();
  QString structureKey() const;
  void addParameterRows(int module_id, bool behaviour, QWidget* form, QFormLayout* layout);
  void applyParameter(const QString& flag, double value);

  FsmDocument* document_;
  int state_ = -1;
  int edge_ = -1;
  QString built_key_;
  QVBoxLayout* layout_;
  QWidget* form_ = nullptr;
  QLabel* title_ = nullptr;
  QComboBox* behaviour_ = nullptr;
  QComboBox* condition_ = nullptr;
  QComboBox* target_ = nullptr;
  QPushButton* make_initial_ = nullptr;
  QLabel* description_ = nullptr;
  QVector<ParamRow> rows_;
};

}  // namespace automode::views
