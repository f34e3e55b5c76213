#include "views/fsm_node_size.h"

#include <QFontMetricsF>

#include <algorithm>

#include "core/modules/module_registry.h"
#include "views/fsm_labels.h"

namespace automode::views {

namespace {

constexpr double kMinNodeWidth = 110;
constexpr double kNodePadding = 28;  // the text's room inside the ellipse, left and right together

}  // namespace

QFont canvas_font(const QFont& base, int pixels, bool bold) {
  QFont f = base;
  f.setPixelSize(pixels);
  f.setBold(bold);
  return f;
}

QSizeF state_node_size(const Pfsm& fsm, int state, const QFont& base) {
  const PfsmState& s = fsm.states[static_cast<size_t>(state)];
  const QString params = params_text(find_behaviour(s.behaviour), s.params);
  // bold for every state: a node does not change size when it becomes the initial one
  const QFontMetricsF label(canvas_font(base, kStateFontPixels, true));
  const QFontMetricsF detail(canvas_font(base, kDetailFontPixels));
  const double w = std::max({kMinNodeWidth, label.horizontalAdvance(state_label(fsm, state)) + kNodePadding,
                             detail.horizontalAdvance(params) + kNodePadding});
  return QSizeF(w, params.isEmpty() ? 46 : 62);
}

QSizeF state_outline_size(const Pfsm& fsm, int state, const QFont& base) {
  const QSizeF size = state_node_size(fsm, state, base);
  return state == 0 ? size + QSizeF(2 * kInitialRing, 2 * kInitialRing) : size;
}

}  // namespace automode::views
