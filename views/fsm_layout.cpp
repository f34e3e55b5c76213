#include "views/fsm_layout.h"

#include <graphviz/gvc.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "core/fsm/fsm_dot.h"

namespace automode::views {

namespace {

// horizontal distance of row_layout, about what dot leaves between two states and a diamond
constexpr double kRowSpacing = 220;

}  // namespace

FsmLayout layout_fsm(const Pfsm& fsm) {
  FsmLayout result;
  if (fsm.states.empty()) return result;
  const std::string dot = fsm_to_dot(fsm);
  std::unique_ptr<GVC_t, int (*)(GVC_t*)> gvc(gvContext(), gvFreeContext);
  if (!gvc) return {{}, "Graphviz: could not create a context"};
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) return {{}, "Graphviz could not read the DOT text of the FSM"};
  if (gvLayout(gvc.get(), graph, "dot") != 0) {
    agclose(graph);
    return {{}, "Graphviz could not lay out the FSM (is the dot layout plugin installed?)"};
  }
  double min_x = std::numeric_limits<double>::max(), min_y = std::numeric_limits<double>::max();
  for (size_t i = 0; i < fsm.states.size(); ++i) {
    std::string name = "S" + std::to_string(i);
    Agnode_t* node = agnode(graph, name.data(), 0);
    if (!node) {
      result.error = QString("Graphviz layout has no node %1").arg(QString::fromStdString(name));
      break;
    }
    // points, y up → canvas units, y down
    const QPointF p(ND_coord(node).x, -ND_coord(node).y);
    result.positions.push_back(p);
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
  }
  gvFreeLayout(gvc.get(), graph);
  agclose(graph);
  if (!result.ok()) {
    result.positions.clear();
    return result;
  }
  for (QPointF& p : result.positions) p -= QPointF(min_x, min_y);
  return result;
}

QVector<QPointF> row_layout(int count) {
  QVector<QPointF> positions;
  for (int i = 0; i < count; ++i) positions.push_back(QPointF(i * kRowSpacing, 0));
  return positions;
}

QVector<QPointF> layout_or_row(const Pfsm& fsm) {
  FsmLayout layout = layout_fsm(fsm);
  return layout.ok() ? layout.positions : row_layout(static_cast<int>(fsm.states.size()));
}

}  // namespace automode::views
