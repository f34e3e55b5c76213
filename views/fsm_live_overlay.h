#pragma once
/// The running swarm drawn over the PFSM graph: per state a count badge and a halo whose strength
/// is the state's share of the swarm, a flash on each transition a robot has just taken, and a ring
/// on the state of the robot selected in the arena. Painted by FsmCanvas under and over its scene
/// (never into an SVG/PNG export); the numbers come from app/live_link.
#include <QPainterPath>
#include <QRectF>
#include <vector>

class QPainter;

namespace automode::views {

class FsmCanvas;

struct FsmLiveState {
  /// a transition taken from state `from` to state `to`; strength fades from 1 (just taken) to 0
  struct Flash {
    int from = 0;
    int to = 0;
    double strength = 1;
    bool operator==(const Flash&) const = default;
  };
  std::vector<int> counts;  ///< robots per state (index = state); empty: no live run, nothing drawn
  int robots = 0;           ///< swarm size (the shares' denominator)
  int selected_robot = -1;  ///< the robot selected in the arena (0-based), -1 for none
  int selected_state = -1;  ///< its current state
  std::vector<Flash> flashes;
  bool active() const { return !counts.empty(); }
  bool operator==(const FsmLiveState&) const = default;
};

/// Where the graph's pieces are drawn, in scene coordinates: one rectangle per state node, and the
/// curve of every edge with the pair of states it joins.
struct FsmLiveGeometry {
  struct Edge {
    int from = 0;
    int to = 0;
    QPainterPath path;
  };
  std::vector<QRectF> nodes;
  std::vector<Edge> edges;
};

/// The canvas's current drawing (document positions and the node and edge shapes last built).
FsmLiveGeometry live_geometry(const FsmCanvas& canvas);

/// The layer under the graph, in the painter's (scene) coordinates: the halos and the flashes. The
/// edges, their labels and the nodes are drawn over it, so a lit edge glows round its line and never
/// hides a label. A flash lights every edge from → to: the engine does not say which of two
/// parallel edges fired.
void paint_fsm_live_underlay(QPainter& painter, const FsmLiveState& state, const FsmLiveGeometry& geometry);
/// The layer over the graph: the count badges, the selected robot's ring and its name.
void paint_fsm_live_overlay(QPainter& painter, const FsmLiveState& state, const FsmLiveGeometry& geometry);

/// The count badge of a node drawn in `node` (for hit tests and tests).
QRectF live_count_badge(const QRectF& node);
/// Width of the halo round a state holding `share` (0..1) of the swarm; 0 for an empty state.
double live_halo_width(double share);

}  // namespace automode::views
