#pragma once
/// How big the FSM canvas draws a state's node: an ellipse wide enough for its label
/// ("S0: Attraction", bold for the initial state) and its parameters, in the canvas's label fonts.
/// Graphviz lays the nodes out at these sizes (views/fsm_layout.h), so that the transitions it
/// routes end on the nodes' borders as drawn.
#include <QFont>
#include <QSizeF>

#include "core/fsm/pfsm.h"

namespace automode::views {

/// label fonts in scene units (pixels at zoom 1): state names, and parameters and transition labels
inline constexpr int kStateFontPixels = 15;
inline constexpr int kDetailFontPixels = 13;
/// the initial state's second ellipse lies this far outside its node (as DOT's doublecircle)
inline constexpr double kInitialRing = 5;

/// base at `pixels` pixels, bold or not
QFont canvas_font(const QFont& base, int pixels, bool bold = false);

/// the node's ellipse, without the initial state's ring
QSizeF state_node_size(const Pfsm& fsm, int state, const QFont& base);

/// the node's outline: its ellipse, and for state 0 the ring round it
QSizeF state_outline_size(const Pfsm& fsm, int state, const QFont& base);

}  // namespace automode::views
