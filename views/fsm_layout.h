#pragma once
/// Automatic placement of the state nodes with Graphviz dot (the DOT text of core/fsm/fsm_dot.h).
#include <QPointF>
#include <QString>
#include <QVector>

#include <string>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// One canvas position per state (index = state index), or an error message.
struct FsmLayout {
  QVector<QPointF> positions;
  QString error;
  bool ok() const { return error.isEmpty(); }
};

/// The graph dot lays out: node S<i> per state, sized like the canvas's nodes, one edge per
/// transition, rankdir=LR as AutoMoDe draws it. Condition diamonds (fsm_to_dot) are left out
/// because the canvas draws transitions as direct arrows; the rank separation leaves room for
/// their labels instead.
std::string layout_dot(const Pfsm& fsm);

/// Lays out layout_dot(fsm) with dot and maps node S<i> to state i; Graphviz's points with y up
/// become canvas units (1 pt = 1 unit) with y down, the states' centres' bounding box starting
/// at (0, 0). An empty FSM gives no positions.
FsmLayout layout_fsm(const Pfsm& fsm);

/// A plain row of count positions, for when Graphviz is unavailable.
QVector<QPointF> row_layout(int count);

/// layout_fsm's positions, or row_layout's when Graphviz fails.
QVector<QPointF> layout_or_row(const Pfsm& fsm);

}  // namespace automode::views
