#pragma once
/// Automatic placement of the state nodes with Graphviz dot (the DOT text of core/fsm/fsm_dot.h).
#include <QPointF>
#include <QString>
#include <QVector>

#include <string>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// How Graphviz drew one transition, in canvas units: its curve (cubic Bézier points, 3k + 1 of
/// them, from the source's border to the arrow's base), the arrow's tip, and its label's centre.
struct EdgeRoute {
  QVector<QPointF> curve;
  QPointF tip;
  QPointF label;
  bool operator==(const EdgeRoute&) const = default;
};

/// One canvas position per state (index = state index) and the route of each transition (index
/// [state][edge]; an empty curve for an edge Graphviz did not draw: a self-loop, a target out of
/// range), or an error message.
struct FsmLayout {
  QVector<QPointF> positions;
  QVector<QVector<EdgeRoute>> routes;
  QString error;
  bool ok() const { return error.isEmpty(); }
};

/// A transition's label: its condition, and its parameters on a second line ("BlackFloor\nβ=1"),
/// as the canvas draws it and as dot sizes it.
QString edge_label_text(const PfsmEdge& edge);

/// The graph dot lays out: node S<i> per state at the size the canvas draws it (views/
/// fsm_node_size.h, in the application's font; a fixed size without a QGuiApplication), one edge
/// per transition (id "<state>_<edge>") with its label's text (condition and parameters, as the
/// canvas writes it), rankdir=LR as AutoMoDe draws it. Condition diamonds (fsm_to_dot) are left
/// out because the canvas draws transitions as arrows with a label; dot routes each arrow and
/// places each label where it sits on no other edge and no node.
std::string layout_dot(const Pfsm& fsm);

/// Lays out layout_dot(fsm) with dot and maps node S<i> to state i and edge "<i>_<j>" (its
/// spline, arrow tip and label position `lp`) to routes[i][j]; Graphviz's points with y up become
/// canvas units (1 pt = 1 unit) with y down, the states' centres' bounding box starting at
/// (0, 0). An empty FSM gives no positions.
FsmLayout layout_fsm(const Pfsm& fsm);

/// A plain row of count positions, for when Graphviz is unavailable.
QVector<QPointF> row_layout(int count);

/// layout_fsm's positions, or row_layout's when Graphviz fails.
QVector<QPointF> layout_or_row(const Pfsm& fsm);

}  // namespace automode::views
