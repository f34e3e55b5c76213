#pragma once
/// One colour per PFSM state index, shared by the arena view (robots, legend) and the FSM editor
/// (state nodes), so a robot's colour names the state it is in. Colour-blind-safe (Okabe–Ito).
#include <QColor>

namespace automode::views {

inline QColor state_colour(int state) {
  static const QColor palette[] = {QColor(0, 114, 178), QColor(230, 159, 0), QColor(0, 158, 115),
                                   QColor(204, 121, 167), QColor(86, 180, 233), QColor(213, 94, 0),
                                   QColor(240, 228, 66), QColor(0, 0, 0)};
  const int n = static_cast<int>(sizeof palette / sizeof palette[0]);
  return palette[((state % n) + n) % n];
}

}  // namespace automode::views
