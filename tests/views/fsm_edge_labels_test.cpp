// Transitions routed and labelled by Graphviz (issue 11, item 5): after a layout no label sits on
// another transition, another label or a node, and each lies beside its own curve; a state the user
// moves keeps working (its transitions get the canvas's own curves, the others keep Graphviz's).
#include <QPainterPathStroker>
#include <QTest>
#include <QUndoStack>

#include "core/fsm/fsm_reader.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_file.h"

using namespace automode;
using namespace automode::views;

namespace {

Pfsm read(const char* text) {
  auto r = read_fsm(text);
  return r.ok() ? r->fsm : Pfsm{};
}

// designs with the crowding the paper's limits allow: both directions, parallel edges, four states
const char* const kDesigns[] = {
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1",
    "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
    "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
    "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20",
    "--nstates 3 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 1 --c0x1 3 --p0x1 4 --w0x1 10.5 "
    "--s1 1 --n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2 --n2 2 --n2x0 0 --c2x0 1 --p2x0 1 --n2x1 1 --c2x1 5 --p2x1 0.5",
    "--nstates 4 --s0 0 --rwm0 50 --n0 3 --n0x0 0 --c0x0 0 --p0x0 1 --n0x1 1 --c0x1 1 --p0x1 1 --n0x2 2 --c0x2 2 "
    "--p0x2 1 --s1 2 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.5 --n1x1 1 --c1x1 4 --p1x1 5 --w1x1 2 --s2 3 --n2 1 "
    "--n2x0 0 --c2x0 5 --p2x0 0.3 --s3 4 --att3 3 --n3 2 --n3x0 0 --c3x0 0 --p3x0 1 --n3x1 1 --c3x1 1 --p3x1 0.5",
    // random four-state designs
    "--nstates 4 --s0 0 --rwm0 29 --n0 1 --n0x0 2 --c0x0 4 --p0x0 7 --w0x0 1.01 --s1 1 --n1 0 --s2 4 --att2 1.68 "
    "--n2 2 --n2x0 0 --c2x0 3 --p2x0 9 --w2x0 2.41 --n2x1 1 --c2x1 4 --p2x1 9 --w2x1 16.71 --s3 5 --rep3 1.92 "
    "--n3 0",
    "--nstates 4 --s0 4 --att0 4.27 --n0 2 --n0x0 0 --c0x0 2 --p0x0 0.7 --n0x1 0 --c0x1 5 --p0x1 0.72 --s1 0 "
    "--rwm1 80 --n1 1 --n1x0 2 --c1x0 3 --p1x0 9 --w1x0 8.75 --s2 2 --n2 3 --n2x0 1 --c2x0 4 --p2x0 6 --w2x0 6.13 "
    "--n2x1 0 --c2x1 1 --p2x1 0.89 --n2x2 0 --c2x2 1 --p2x2 0.73 --s3 2 --n3 4 --n3x0 1 --c3x0 3 --p3x0 8 --w3x0 "
    "5.89 --n3x1 0 --c3x1 4 --p3x1 2 --w3x1 10.48 --n3x2 0 --c3x2 3 --p3x2 6 --w3x2 3.11 --n3x3 1 --c3x3 3 --p3x3 "
    "1 --w3x3 19.7",
    "--nstates 4 --s0 0 --rwm0 98 --n0 3 --n0x0 2 --c0x0 2 --p0x0 0.44 --n0x1 1 --c0x1 4 --p0x1 10 --w0x1 16.32 "
    "--n0x2 0 --c0x2 3 --p0x2 2 --w0x2 19.34 --s1 2 --n1 3 --n1x0 2 --c1x0 5 --p1x0 0.08 --n1x1 2 --c1x1 0 --p1x1 "
    "0.89 --n1x2 2 --c1x2 2 --p1x2 0.73 --s2 5 --rep2 3.28 --n2 2 --n2x0 1 --c2x0 5 --p2x0 0.85 --n2x1 0 --c2x1 2 "
    "--p2x1 0.59 --s3 2 --n3 1 --n3x0 0 --c3x0 4 --p3x0 8 --w3x0 1.2",
    "--nstates 4 --s0 3 --n0 2 --n0x0 1 --c0x0 5 --p0x0 0.44 --n0x1 1 --c0x1 4 --p0x1 8 --w0x1 2.51 --s1 0 --rwm1 "
    "63 --n1 3 --n1x0 1 --c1x0 3 --p1x0 5 --w1x0 1.75 --n1x1 0 --c1x1 1 --p1x1 0.95 --n1x2 2 --c1x2 2 --p1x2 0.33 "
    "--s2 3 --n2 1 --n2x0 0 --c2x0 4 --p2x0 4 --w2x0 19.47 --s3 4 --att3 2.85 --n3 1 --n3x0 2 --c3x0 5 --p3x0 "
    "0.03",
    "--nstates 4 --s0 2 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.66 --s1 2 --n1 1 --n1x0 0 --c1x0 2 --p1x0 0.68 --s2 4 "
    "--att2 4.98 --n2 4 --n2x0 2 --c2x0 2 --p2x0 0.28 --n2x1 0 --c2x1 4 --p2x1 4 --w2x1 16.75 --n2x2 2 --c2x2 3 "
    "--p2x2 4 --w2x2 4.09 --n2x3 1 --c2x3 4 --p2x3 6 --w2x3 14.97 --s3 0 --rwm3 4 --n3 2 --n3x0 1 --c3x0 3 --p3x0 "
    "4 --w3x0 14.18 --n3x1 1 --c3x1 4 --p3x1 8 --w3x1 16.55",
    "--nstates 4 --s0 2 --n0 3 --n0x0 0 --c0x0 0 --p0x0 0.13 --n0x1 1 --c0x1 1 --p0x1 0.25 --n0x2 0 --c0x2 2 "
    "--p0x2 0.61 --s1 4 --att1 4.12 --n1 0 --s2 3 --n2 2 --n2x0 0 --c2x0 5 --p2x0 0.84 --n2x1 1 --c2x1 0 --p2x1 "
    "1.0 --s3 5 --rep3 4.84 --n3 1 --n3x0 0 --c3x0 3 --p3x0 7 --w3x0 16.16",
};

QPainterPath stroke(const QPainterPath& path) {
  QPainterPathStroker s;
  s.setWidth(2);
  return s.createStroke(path);
}

QPainterPath node_shape(const FsmCanvas& canvas, int state) {
  const QSizeF size = canvas.nodeSize(state);
  QPainterPath p;
  p.addEllipse(QRectF(canvas.document()->position(state) - QPointF(size.width() / 2, size.height() / 2), size));
  return p;
}

// every way a label of canvas is drawn over something else
QStringList label_collisions(const FsmCanvas& canvas) {
  QStringList found;
  const Pfsm& fsm = canvas.document()->fsm();
  const int n = static_cast<int>(fsm.states.size());
  auto name = [](int i, int j) { return QString("S%1 edge %2").arg(i).arg(j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < static_cast<int>(fsm.states[i].edges.size()); ++j) {
      const QRectF box = canvas.edgeLabelRect(i, j);
      for (int k = 0; k < n; ++k) {
        if (node_shape(canvas, k).intersects(box)) found << name(i, j) + QString("'s label on S%1").arg(k);
        for (int m = 0; m < static_cast<int>(fsm.states[k].edges.size()); ++m) {
          if (k == i && m == j) continue;
          if (stroke(canvas.edgePath(k, m)).intersects(box)) found << name(i, j) + "'s label on " + name(k, m);
          if (canvas.edgeLabelRect(k, m).intersects(box) && (k < i || (k == i && m < j)))
            found << name(i, j) + "'s label on " + name(k, m) + "'s label";
        }
      }
    }
  return found;
}

}  // namespace

class FsmEdgeLabelsTest : public QObject {
  Q_OBJECT

 private slots:
  void afterALayoutNoLabelSitsOnAnotherEdge() {
    for (const char* text : kDesigns) {
      FsmDocument doc;
      QVERIFY(doc.reset(read(text)));  // laid out by Graphviz
      FsmCanvas canvas(&doc);
      const QStringList collisions = label_collisions(canvas);
      QVERIFY2(collisions.isEmpty(), qPrintable(collisions.join("; ") + " in " + text));
    }
  }

  void eachLabelLiesBesideItsOwnCurve() {
    for (const char* text : kDesigns) {
      FsmDocument doc;
      QVERIFY(doc.reset(read(text)));
      FsmCanvas canvas(&doc);
      for (int i = 0; i < doc.stateCount(); ++i)
        for (int j = 0; j < static_cast<int>(doc.fsm().states[i].edges.size()); ++j) {
          QVERIFY(doc.edgeRoute(i, j));
          const QRectF near = canvas.edgeLabelRect(i, j).adjusted(-8, -8, 8, 8);
          QVERIFY2(canvas.edgePath(i, j).intersects(near), qPrintable(QString("S%1 edge %2 in %3").arg(i).arg(j).arg(text)));
        }
    }
  }

  void aMovedStateKeepsWorking() {
    FsmDocument doc;
    QVERIFY(doc.reset(read(kDesigns[1])));
    FsmCanvas canvas(&doc);
    // move S2: its transitions (in or out) are drawn by the canvas, the others stay Graphviz's
    const int moved = 2;
    std::vector<std::pair<int, int>> touching, others;
    for (int i = 0; i < doc.stateCount(); ++i)
      for (int j = 0; j < static_cast<int>(doc.fsm().states[i].edges.size()); ++j) {
        QVERIFY(doc.edgeRoute(i, j));
        const bool touches = i == moved || doc.fsm().states[i].edges[j].target == moved;
        (touches ? touching : others).push_back({i, j});
      }
    QVERIFY(!touching.empty() && !others.empty());
    std::vector<QPointF> before;
    for (auto [i, j] : others) before.push_back(canvas.edgePoint(i, j));
    QVERIFY(doc.moveState(moved, doc.position(moved) + QPointF(0, 300)));
    for (size_t k = 0; k < others.size(); ++k) {
      QVERIFY(doc.edgeRoute(others[k].first, others[k].second));
      QCOMPARE(canvas.edgePoint(others[k].first, others[k].second), before[k]);
    }
    for (auto [i, j] : touching) {
      QVERIFY(!doc.edgeRoute(i, j));
      // the canvas's curve joins the moved state where it is now
      const int t = doc.fsm().states[i].edges[j].target;
      const QPointF middle = (doc.position(i) + doc.position(t)) / 2;
      QVERIFY2(QLineF(canvas.edgePoint(i, j), middle).length() < 150,
               qPrintable(QString("S%1 edge %2: label %3 from the middle").arg(i).arg(j).arg(
                   QLineF(canvas.edgePoint(i, j), middle).length())));
    }
    // undo puts the state back where Graphviz had it, with its routes
    doc.undoStack()->undo();
    for (auto [i, j] : touching) QVERIFY(doc.edgeRoute(i, j));
  }

  void autoLayoutPlacesTheLabelsAgain() {
    FsmDocument doc;
    QVERIFY(doc.reset(test::fig2(), {QPointF(0, 0), QPointF(30, 400)}));  // positions of a file: the canvas places labels
    QVERIFY(!doc.edgeRoute(0, 0));
    QVERIFY(doc.autoLayout());
    QVERIFY(doc.edgeRoute(0, 0) && doc.edgeRoute(1, 0) && doc.edgeRoute(1, 1));
    FsmCanvas canvas(&doc);
    QVERIFY2(label_collisions(canvas).isEmpty(), qPrintable(label_collisions(canvas).join("; ")));
    doc.undoStack()->undo();
    QVERIFY(!doc.edgeRoute(0, 0));
  }

  void aFileWithGraphvizPositionsGetsItsRoutesBack() {
    FsmDocument doc;
    QVERIFY(doc.reset(read(kDesigns[1])));
    FsmFileContent content;
    QString error;
    QVERIFY2(parse_fsm_file(fsm_file_json(doc.fsm(), doc.positions()), "saved", &content, &error), qPrintable(error));
    FsmDocument opened;
    QVERIFY(opened.reset(content.fsm, content.positions));
    QVERIFY(opened.edgeRoute(0, 0));
    QCOMPARE(*opened.edgeRoute(0, 0), *doc.edgeRoute(0, 0));
  }
};

QTEST_MAIN(FsmEdgeLabelsTest)
#include "fsm_edge_labels_test.moc"
