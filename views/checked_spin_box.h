#pragma once
/// Spin boxes that never turn a keystroke into another value silently. Qt's own boxes drop the
/// keystroke that would leave the range (typing 150 in 1..100 leaves 15, which they then apply);
/// these keep the typed text, report why it is refused, and on Enter or focus-out fall back to the
/// value they had (the caller's model is unchanged). Keyboard tracking is off: a value reaches the
/// model only when the edit is committed, so the digits typed on the way are never applied.
#include <QDoubleSpinBox>
#include <QLocale>
#include <QSpinBox>
#include <QString>

namespace automode::views {

/// Why text cannot be a value of a box over [min, max] with `decimals` decimals (0: an integer
/// box), e.g. "value 150 outside [1, 100]"; empty when the text is a value of the box or a start
/// of one ("", or "-" for a range below zero). `out_of_range` tells a number outside the range.
QString spin_box_refusal(const QString& text, double min, double max, int decimals, bool* out_of_range = nullptr,
                         const QLocale& locale = QLocale());

class CheckedSpinBox : public QSpinBox {
  Q_OBJECT

 public:
  explicit CheckedSpinBox(QWidget* parent = nullptr);
  QValidator::State validate(QString& text, int& pos) const override;

 signals:
  /// the text typed is refused: on the keystroke, and again when the edit is committed
  void refused(const QString& why);
};

class CheckedDoubleSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit CheckedDoubleSpinBox(QWidget* parent = nullptr);
  QValidator::State validate(QString& text, int& pos) const override;

 signals:
  void refused(const QString& why);
};

}  // namespace automode::views
