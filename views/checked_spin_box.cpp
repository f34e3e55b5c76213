#include "views/checked_spin_box.h"

#include <cmath>

namespace automode::views {

namespace {

QString number_text(double v) { return QString::number(v, 'g', 10); }

}  // namespace

QString spin_box_refusal(const QString& text, double min, double max, int decimals, bool* out_of_range,
                         const QLocale& locale) {
  if (out_of_range) *out_of_range = false;
  const QString t = text.trimmed();
  const QString range = QString("[%1, %2]").arg(number_text(min), number_text(max));
  if (t.isEmpty() || ((t == "-" || t == "+") && min < 0)) return {};
  bool ok = false;
  double value = locale.toDouble(t, &ok);
  if (!ok) value = t.toDouble(&ok);  // "1.5" in a locale with a decimal comma
  if (!ok) return QString("'%1' is not a number in %2").arg(t, range);
  if (value < min || value > max) {
    if (out_of_range) *out_of_range = true;
    return QString("value %1 outside %2").arg(t, range);
  }
  if (decimals == 0 && value != std::floor(value)) return QString("value %1: integers only, in %2").arg(t, range);
  const double scale = std::pow(10.0, decimals);
  if (std::abs(value * scale - std::round(value * scale)) > 1e-6)
    return QString("value %1: at most %2 decimals").arg(t).arg(decimals);
  return {};
}

namespace {

// what both boxes do with Qt's verdict: a refusal is reported and the refused text stays in the
// field (Intermediate, where Qt would drop the keystroke) so the user sees what was refused; the
// commit then falls back to the box's value
template <typename Box>
QValidator::State checked(const Box* box, QValidator::State qt, const QString& text, int decimals) {
  if (qt == QValidator::Acceptable) return qt;
  const QString why = spin_box_refusal(text, box->minimum(), box->maximum(), decimals, nullptr, box->locale());
  if (why.isEmpty()) return qt;
  emit const_cast<Box*>(box)->refused(why);  // validate is const in Qt's interface; the signal changes nothing
  return QValidator::Intermediate;
}

}  // namespace

CheckedSpinBox::CheckedSpinBox(QWidget* parent) : QSpinBox(parent) { setKeyboardTracking(false); }

QValidator::State CheckedSpinBox::validate(QString& text, int& pos) const {
  return checked(this, QSpinBox::validate(text, pos), text, 0);
}

CheckedDoubleSpinBox::CheckedDoubleSpinBox(QWidget* parent) : QDoubleSpinBox(parent) { setKeyboardTracking(false); }

QValidator::State CheckedDoubleSpinBox::validate(QString& text, int& pos) const {
  return checked(this, QDoubleSpinBox::validate(text, pos), text, decimals());
}

}  // namespace automode::views
