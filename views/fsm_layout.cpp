#include "views/fsm_layout.h"

#include <graphviz/gvc.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>


namespace automode::views {

namespace {

// horizontal distance of row_layout, about what dot leaves between two states and a diamond
constexpr double kRowSpacing = 220;

// marks the edges that close a cycle in a depth-first walk from S0 (then from unreached states)
void mark_back_edges(const Pfsm& fsm, int state, std::vector<int>& mark, std::vector<std::vector<bool>>& back) {
  mark[state] = 1;  // on the stack
  const auto& edges = fsm.states[state].edges;
  for (size_t j = 0; j < edges.size(); ++j) {
    const int t = edges[j].target;
    if (t < 0 || t >= static_cast<int>(fsm.states.size())) continue;
    if (mark[t] == 1) back[state][j] = true;
    else if (mark[t] == 0) mark_back_edges(fsm, t, mark, back);
  }
  mark[state] = 2;  // done
}

}  // namespace

std::string layout_dot(const Pfsm& fsm) {
  // inches: about the canvas's node size; ranksep leaves a label's width between two ranks
  std::string dot =
      "digraph fsm_layout {rankdir=LR; nodesep=0.45; ranksep=1.5; "
      "node [shape=ellipse, fixedsize=true, width=1.9, height=0.8];";
  const int n = static_cast<int>(fsm.states.size());
  std::vector<int> mark(n, 0);
  std::vector<std::vector<bool>> back(n);
  for (int i = 0; i < n; ++i) back[i].assign(fsm.states[i].edges.size(), false);
  for (int i = 0; i < n; ++i)
    if (mark[i] == 0) mark_back_edges(fsm, i, mark, back);
  for (int i = 0; i < n; ++i) dot += " S" + std::to_string(i) + ";";
  // edges closing a cycle do not set ranks, so a loop back to S0 does not stretch the graph into a line
  for (int i = 0; i < n; ++i)
    for (size_t j = 0; j < fsm.states[i].edges.size(); ++j) {
      const int t = fsm.states[i].edges[j].target;
      if (t < 0 || t >= n || t == i) continue;
      dot += " S" + std::to_string(i) + " -> S" + std::to_string(t) + (back[i][j] ? " [constraint=false];" : ";");
    }
  return dot + "}";
}

namespace {
/// One Graphviz context for the whole process: Graphviz 2.42's text-size estimate keeps a font
/// name of the last context in a static, so a second context after gvFreeContext reads freed
/// memory (found by ASan). Layouts run on the GUI thread only.
GVC_t* graphviz_context() {
  static GVC_t* const context = gvContext();
  return context;
}
}  // namespace

FsmLayout layout_fsm(const Pfsm& fsm) {
  FsmLayout result;
  if (fsm.states.empty()) return result;
  const std::string dot = layout_dot(fsm);
  GVC_t* const gvc = graphviz_context();
  if (!gvc) return {{}, "Graphviz: could not create a context"};
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) return {{}, "Graphviz could not read the DOT text of the FSM"};
  if (gvLayout(gvc, graph, "dot") != 0) {
    agclose(graph);
    return {{}, "Graphviz could not lay out the FSM (is the dot layout plugin installed?)"};
  }
  double min_x = std::numeric_limits<double>::max(), min_y = std::numeric_limits<double>::max();
  for (size_t i = 0; i < fsm.states.size(); ++i) {
    std::string name = "S";  // not "S" + to_string(i), on which g++ 12 reports a false -Warray-bounds
    name += std::to_string(i);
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
  gvFreeLayout(gvc, graph);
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
