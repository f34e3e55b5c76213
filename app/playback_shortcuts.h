#pragma once
/// Space plays and pauses wherever the keyboard focus is in a window, except in text fields: a
/// focused button, check box, slider or list would otherwise take the key for itself (a button
/// clicks, a check box toggles). An event filter on the application sees the key before the
/// focused widget does; the window's QAction with the Space shortcut covers every other case.
#include <QObject>

class QAction;
class QWidget;

namespace automode::studio {

/// true for widgets that type a space: line edits, text edits, spin boxes, editable combo boxes
bool takes_typed_space(const QWidget* widget);

/// While `owner` lives, Space pressed in `owner`'s window (its floating docks included) triggers
/// `play_pause` unless the focus is in a text field or a dialog, menu or other popup is open.
/// Installs one event filter on the application, parented to `owner`.
void install_space_to_play(QWidget* owner, QAction* play_pause);

}  // namespace automode::studio
