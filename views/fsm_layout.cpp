#include "views/fsm_layout.h"

#include <graphviz/gvc.h>

#include <QGuiApplication>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "views/fsm_labels.h"
#include "views/fsm_node_size.h"

namespace automode::views {

namespace {

// horizontal distance of row_layout, about what dot leaves between two states and a diamond
constexpr double kRowSpacing = 220;

// a DOT string literal
std::string quoted(const QString& text) {
  std::string out = "\"";
  for (const char c : text.toStdString()) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

QString edge_label_text(const PfsmEdge& edge) {
  QString text = condition_label(edge.condition);
  if (const QString params = params_text(find_condition(edge.condition), edge.params); !params.isEmpty())
    text += "\n" + params;
  return text;
}

std::string layout_dot(const Pfsm& fsm) {
  // A labelled edge spans two ranks in dot (its label is a node of the middle one), so ranksep is
  // small: the label ranks make the room. Font size in points = canvas units: the canvas's label
  // font is 13 px plus a box round it, which dot's 14 pt estimate covers (it sizes a label by its
  // text alone); nodesep keeps parallel labels and curves apart. These values leave no label on
  // another curve, label or node in 44 designs of 2 to 4 states, random and the paper's
  // (tests/views/fsm_edge_labels_test.cpp checks some). Every edge sets ranks: dot turns the ones
  // closing a cycle round itself, and routes them with their labels in mind (with
  // constraint=false it did not, and curves crossed labels). arrowsize 1.2: 12-unit arrow heads.
  std::string dot =
      "digraph fsm_layout {rankdir=LR; nodesep=0.5; ranksep=0.2; "
      "node [shape=ellipse, fixedsize=true, width=1.9, height=0.8]; edge [fontsize=14, arrowsize=1.2];";
  const int n = static_cast<int>(fsm.states.size());
  // node sizes in inches, as the canvas draws them (with the initial state's ring)
  const bool fonts = QGuiApplication::instance() != nullptr;
  for (int i = 0; i < n; ++i) {
    dot += " S" + std::to_string(i);
    if (fonts) {
      const QSizeF size = state_outline_size(fsm, i, QGuiApplication::font());
      dot += " [width=" + std::to_string(size.width() / 72) + ", height=" + std::to_string(size.height() / 72) + "]";
    }
    dot += ";";
  }
  for (int i = 0; i < n; ++i)
    for (size_t j = 0; j < fsm.states[i].edges.size(); ++j) {
      const int t = fsm.states[i].edges[j].target;
      if (t < 0 || t >= n || t == i) continue;
      const QString label = edge_label_text(fsm.states[i].edges[j]);
      dot += " S" + std::to_string(i) + " -> S" + std::to_string(t) + " [id=\"" + std::to_string(i) + "_" +
             std::to_string(j) + "\", label=" + quoted(label) + "];";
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
  if (!gvc) return {{}, {}, "Graphviz: could not create a context"};
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) return {{}, {}, "Graphviz could not read the DOT text of the FSM"};
  if (gvLayout(gvc, graph, "dot") != 0) {
    agclose(graph);
    return {{}, {}, "Graphviz could not lay out the FSM (is the dot layout plugin installed?)"};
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
  for (const PfsmState& s : fsm.states) result.routes.push_back(QVector<EdgeRoute>(static_cast<int>(s.edges.size())));
  auto canvas_point = [](pointf p) { return QPointF(p.x, -p.y); };
  for (Agnode_t* node = agfstnode(graph); node && result.ok(); node = agnxtnode(graph, node))
    for (Agedge_t* edge = agfstout(graph, node); edge; edge = agnxtout(graph, edge)) {
      char id_key[] = "id";
      const char* id = agget(edge, id_key);
      int i = -1, j = -1;
      if (!id || std::sscanf(id, "%d_%d", &i, &j) != 2) continue;
      if (i < 0 || i >= result.routes.size() || j < 0 || j >= result.routes[i].size()) continue;
      const textlabel_t* label = ED_label(edge);
      const splines* spl = ED_spl(edge);
      if (!label || !label->set || !spl || spl->size < 1 || spl->list[0].size < 4) continue;
      // dot draws one Bézier per edge between two plain nodes; the arrow ends it (eflag)
      const bezier& b = spl->list[0];
      EdgeRoute route;
      for (int k = 0; k < b.size; ++k) route.curve.push_back(canvas_point(b.list[k]));
      route.tip = b.eflag ? canvas_point(b.ep) : route.curve.back();
      route.label = canvas_point(label->pos);
      result.routes[i][j] = std::move(route);
    }
  gvFreeLayout(gvc, graph);
  agclose(graph);
  if (!result.ok()) {
    result.positions.clear();
    return result;
  }
  const QPointF origin(min_x, min_y);
  for (QPointF& p : result.positions) p -= origin;
  for (auto& edges : result.routes)
    for (EdgeRoute& r : edges) {
      for (QPointF& p : r.curve) p -= origin;
      r.tip -= origin;
      r.label -= origin;
    }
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
