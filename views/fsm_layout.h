#pragma once
/// Automatic placement of the state nodes with Graphviz dot (the DOT text of core/fsm/fsm_dot.h).
#include <QPointF>
#include <QString>
#include <QVector>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// One canvas position per state (index = state index), or an error message.
struct FsmLayout {
  QVector<QPointF> positions;
  QString error;
  bool ok() const { return error.isEmpty(); }
};

/// Lays out fsm_to_dot(fsm) with dot (condition diamonds included, so labels get room) and maps
/// node S<i> to state i; Graphviz's points with y up become canvas units with y down, the
/// states' bounding box starting at (0, 0). An empty FSM gives no positions.
FsmLayout layout_fsm(const Pfsm& fsm);

/// A plain row of count positions, for when Graphviz is unavailable.
QVector<QPointF> row_layout(int count);

/// layout_fsm's positions, or row_layout's when Graphviz fails.
QVector<QPointF> layout_or_row(const Pfsm& fsm);

}  // namespace automode::views
