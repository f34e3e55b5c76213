// layout_fsm: Graphviz dot places one node per state, at distinct positions.
#include <QTest>

#include "core/fsm/fsm_reader.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_layout.h"

using namespace automode;
using namespace automode::views;

class FsmLayoutTest : public QObject {
  Q_OBJECT

 private:
  static void checkDistinct(const QVector<QPointF>& p) {
    for (int i = 0; i < p.size(); ++i)
      for (int j = i + 1; j < p.size(); ++j)
        QVERIFY2(QLineF(p[i], p[j]).length() > 30, qPrintable(QString("states %1 and %2 overlap").arg(i).arg(j)));
  }

 private slots:
  void fig2HasOnePositionPerState() {
    FsmLayout layout = layout_fsm(test::fig2());
    QVERIFY2(layout.ok(), qPrintable(layout.error));
    QCOMPARE(layout.positions.size(), 2);
    checkDistinct(layout.positions);
    // rankdir=LR: the initial state comes first, left of state 1
    QVERIFY(layout.positions[0].x() < layout.positions[1].x());
  }

  void fourStatesIncludingAnUnreachableOne() {
    auto read = read_fsm(
        "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
        "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
        "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20");
    QVERIFY(read.ok());
    FsmLayout layout = layout_fsm(read->fsm);
    QVERIFY2(layout.ok(), qPrintable(layout.error));
    QCOMPARE(layout.positions.size(), 4);
    checkDistinct(layout.positions);
    for (const QPointF& p : layout.positions) QVERIFY(p.x() >= 0 && p.y() >= 0);
  }

  void everyTransitionHasItsRouteAndLabel() {
    // Fig. 2's edges back to S0: dot turns them round for the ranks itself
    const std::string dot = layout_dot(test::fig2());
    QVERIFY(dot.find("rankdir=LR") != std::string::npos);
    QVERIFY(dot.find("S0 -> S1 [id=\"0_0\", label=\"BlackFloor\\nβ=1\"];") != std::string::npos);
    QVERIFY(dot.find("S1 -> S0 [id=\"1_0\", label=\"FixedProbability\\nβ=0.25\"];") != std::string::npos);
    FsmLayout layout = layout_fsm(test::fig2());
    QVERIFY2(layout.ok(), qPrintable(layout.error));
    QCOMPARE(layout.routes.size(), 2);
    QCOMPARE(layout.routes[1].size(), 2);
    for (const auto& edges : layout.routes)
      for (const EdgeRoute& r : edges) {
        QVERIFY(r.curve.size() >= 4 && (r.curve.size() - 1) % 3 == 0);
        QVERIFY(r.label.x() > -50 && r.label.y() > -100);  // near the nodes, in canvas units
      }
    // the curve of S0 → S1 starts at S0's side and its arrow ends at S1's
    const EdgeRoute& r = layout.routes[0][0];
    QVERIFY(QLineF(r.curve.front(), layout.positions[0]).length() < QLineF(r.curve.front(), layout.positions[1]).length());
    QVERIFY(QLineF(r.tip, layout.positions[1]).length() < QLineF(r.tip, layout.positions[0]).length());
  }

  void oneStateAndNoState() {
    FsmLayout one = layout_fsm(Pfsm{{PfsmState{0, ModuleParams{{{"rwm", 20}}}, {}}}});
    QVERIFY(one.ok());
    QCOMPARE(one.positions, QVector<QPointF>{QPointF(0, 0)});
    FsmLayout none = layout_fsm(Pfsm{});
    QVERIFY(none.ok());
    QVERIFY(none.positions.isEmpty());
  }

  void rowLayoutIsDistinct() {
    QVector<QPointF> row = row_layout(4);
    QCOMPARE(row.size(), 4);
    checkDistinct(row);
  }
};

QTEST_MAIN(FsmLayoutTest)
#include "fsm_layout_test.moc"
