#pragma once
/// Where the FSM canvas draws a transition: a straight or bent quadratic curve between two
/// elliptical nodes, with its arrow tip and label anchor. Pure geometry, no scene.
#include <QPainterPath>
#include <QPointF>
#include <QPolygonF>
#include <QSizeF>
#include <vector>

#include "core/fsm/pfsm.h"
#include "views/fsm_layout.h"

namespace automode::views {

/// Distance between two curves joining the same pair of states.
inline constexpr double kEdgeBendStep = 36;

/// Sideways offset of every edge, indexed [state][edge]: 0 (straight) for a lone edge; when the
/// two states are joined both ways every edge bends to its own left, k-th one further out, so
/// the two directions separate; several edges one way fan out symmetrically.
std::vector<std::vector<double>> edge_bends(const Pfsm& fsm);

struct EdgeShape {
  QPainterPath path;    ///< from the source node's border to the arrow tip
  QPolygonF arrow;      ///< the arrow head
  QPointF label;        ///< the label's centre: the middle of the curve, or where Graphviz put it
};

/// A node's ellipse, as an obstacle for the transitions that do not join it.
struct NodeEllipse {
  QPointF centre;
  QSizeF size;
};

/// `bend`, or the nearest bend (in kEdgeBendStep steps, its own side first) whose curve from
/// `from` to `to` keeps clear of every obstacle; `bend` itself when none within reach is clear.
double clear_bend(QPointF from, QPointF to, double bend, const std::vector<NodeEllipse>& obstacles);

/// The curve from the node at `from` (ellipse of size from_size) to the node at `to`, bent by
/// `bend` to the left of the direction of travel (y down).
EdgeShape edge_shape(QPointF from, QSizeF from_size, QPointF to, QSizeF to_size, double bend);

/// The curve, arrow and label of a transition as Graphviz routed it.
EdgeShape route_shape(const EdgeRoute& route);

}  // namespace automode::views
