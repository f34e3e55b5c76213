#include "app/playback_shortcuts.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPointer>
#include <QTextEdit>

namespace automode::studio {

bool takes_typed_space(const QWidget* w) {
  if (!w) return false;
  if (qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w)) return true;
  if (const auto* e = qobject_cast<const QTextEdit*>(w)) return !e->isReadOnly();
  if (const auto* e = qobject_cast<const QPlainTextEdit*>(w)) return !e->isReadOnly();
  if (const auto* c = qobject_cast<const QComboBox*>(w)) return c->isEditable();
  // a graphics view whose focused item edits text in place
  if (const auto* v = qobject_cast<const QGraphicsView*>(w)) {
    const QGraphicsItem* item = v->scene() ? v->scene()->focusItem() : nullptr;
    return item && (item->flags() & QGraphicsItem::ItemAcceptsInputMethod);
  }
  return false;
}

namespace {

/// the main window a widget belongs to, counting a floating dock as part of it
const QWidget* home_window(const QWidget* w) {
  const QWidget* top = w->window();
  while (qobject_cast<const QDockWidget*>(top) && top->parentWidget()) top = top->parentWidget()->window();
  return top;
}

class SpaceToPlay : public QObject {
 public:
  SpaceToPlay(QWidget* owner, QAction* action) : QObject(owner), owner_(owner), action_(action) {}

  bool eventFilter(QObject* watched, QEvent* event) override {
    const QEvent::Type type = event->type();
    if (type != QEvent::KeyPress && type != QEvent::KeyRelease) return false;
    const auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() != Qt::Key_Space || (key->modifiers() & ~Qt::KeypadModifier) != Qt::NoModifier) return false;
    // the key reaches the window first, then the focused widget: act once, on the focused widget
    QWidget* focus = QApplication::focusWidget();
    if (watched != focus || !focus || !owner_ || !action_) return false;
    if (QApplication::activePopupWidget() || QApplication::activeModalWidget()) return false;
    if (qobject_cast<const QDialog*>(focus->window()) || home_window(focus) != home_window(owner_)) return false;
    if (takes_typed_space(focus)) return false;
    // the release is swallowed too, so a focused button never sees half a press
    if (type == QEvent::KeyPress && !key->isAutoRepeat() && action_->isEnabled()) action_->trigger();
    return true;
  }

 private:
  QPointer<QWidget> owner_;
  QPointer<QAction> action_;
};

}  // namespace

void install_space_to_play(QWidget* owner, QAction* play_pause) {
  qApp->installEventFilter(new SpaceToPlay(owner, play_pause));
}

}  // namespace automode::studio
