// FsmDocument: every edit is one undo step, the paper's limits are refused with a message.
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_document.h"

using namespace automode;
using namespace automode::views;

namespace {

// §6.4: four states, targets absolute in the model
const char* kFourStates =
    "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
    "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
    "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20";

Pfsm parse(const char* text) {
  auto r = read_fsm(text);
  if (!r) qFatal("fixture does not parse: %s", r.error().message.c_str());
  return r->fsm;
}

QVector<QPointF> grid(int n) {
  QVector<QPointF> p;
  for (int i = 0; i < n; ++i) p.push_back(QPointF(100 * i, 10 * i));
  return p;
}

}  // namespace

class FsmDocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void startsEmpty() {
    FsmDocument doc;
    QCOMPARE(doc.stateCount(), 0);
    QVERIFY(doc.canonical().isEmpty());
    QCOMPARE(doc.undoStack()->count(), 0);
  }

  void addStateGetsDefaultsAndUndoes() {
    FsmDocument doc;
    QSignalSpy changed(&doc, &FsmDocument::changed);
    QVERIFY(doc.addState(0, QPointF(10, 20)));
    QVERIFY(doc.addState(4, QPointF(200, 20)));
    QCOMPARE(changed.count(), 2);
    QCOMPARE(doc.undoStack()->count(), 2);
    QCOMPARE(doc.fsm().states[0].behaviour, 0);
    QCOMPARE(doc.fsm().states[0].params.get("rwm"), std::optional<double>(50));  // mid-range of 1..100
    QCOMPARE(doc.fsm().states[1].params.get("att"), std::optional<double>(5));   // Fig. 2
    QCOMPARE(doc.position(1), QPointF(200, 20));
    QCOMPARE(doc.canonical(), QString("--nstates 2 --s0 0 --rwm0 50 --s1 4 --att1 5"));
    doc.undoStack()->undo();
    QCOMPARE(doc.stateCount(), 1);
    QCOMPARE(doc.positions().size(), 1);
    doc.undoStack()->redo();
    QCOMPARE(doc.stateCount(), 2);
    QCOMPARE(doc.position(1), QPointF(200, 20));
  }

  void fifthStateIsRefusedWithAMessage() {
    FsmDocument doc;
    for (int i = 0; i < 4; ++i) QVERIFY(doc.addState(1, QPointF(i * 50, 0)));
    QSignalSpy refused(&doc, &FsmDocument::refused);
    QSignalSpy changed(&doc, &FsmDocument::changed);
    QVERIFY(!doc.addState(1, QPointF()));
    QCOMPARE(refused.count(), 1);
    QVERIFY2(refused[0][0].toString().contains("at most 4 states"), qPrintable(refused[0][0].toString()));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(doc.stateCount(), 4);
    QCOMPARE(doc.undoStack()->count(), 4);
  }

  void unknownBehaviourIsRefused() {
    FsmDocument doc;
    QSignalSpy refused(&doc, &FsmDocument::refused);
    QVERIFY(!doc.addState(6, QPointF()));
    QVERIFY(refused[0][0].toString().contains("behaviour id 6"));
  }

  void removeStateDropsItsEdgesAndRenumbersTargets() {
    FsmDocument doc;
    doc.reset(parse(kFourStates), grid(4));
    const Pfsm before = doc.fsm();
    QVERIFY(doc.removeState(1));
    const Pfsm& m = doc.fsm();
    QCOMPARE(m.states.size(), size_t(3));
    // old 3 (Stop, edge to old 1) is new 2 and lost its only edge, which led into the removed state
    QCOMPARE(m.states[2].behaviour, 1);
    QVERIFY(m.states[2].edges.empty());
    // old 0 → old 3 is now 0 → 2; old 2 → old 3 is now 1 → 2
    QCOMPARE(m.states[0].edges.size(), size_t(1));
    QCOMPARE(m.states[0].edges[0].target, 2);
    QCOMPARE(m.states[1].behaviour, 0);
    QCOMPARE(m.states[1].edges[0].target, 2);
    QCOMPARE(doc.positions(), (QVector<QPointF>{QPointF(0, 0), QPointF(200, 20), QPointF(300, 30)}));
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), before);
    QCOMPARE(doc.positions(), grid(4));
    doc.undoStack()->redo();
    QCOMPARE(doc.stateCount(), 3);
  }

  void removingTheInitialStateMakesTheNextOneInitial() {
    FsmDocument doc;
    doc.reset(test::fig2());
    QVERIFY(doc.removeState(0));
    QCOMPARE(doc.stateCount(), 1);
    QCOMPARE(doc.fsm().states[0].behaviour, 1);
    QVERIFY(doc.fsm().states[0].edges.empty());  // both edges led to the removed state 0
    QCOMPARE(doc.canonical(), QString("--nstates 1 --s0 1"));
  }

  void moveIsOneStep() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.moveState(1, QPointF(-40, 75)));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.position(1), QPointF(-40, 75));
    doc.undoStack()->undo();
    QCOMPARE(doc.position(1), QPointF(100, 10));
    doc.undoStack()->redo();
    QCOMPARE(doc.position(1), QPointF(-40, 75));
  }

  void setBehaviourResetsParametersToDefaults() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.setBehaviour(0, 5));
    QCOMPARE(doc.fsm().states[0].behaviour, 5);
    QCOMPARE(doc.fsm().states[0].params, (ModuleParams{{{"rep", 3}}}));  // mid-range of [1, 5]
    QCOMPARE(doc.fsm().states[0].edges.size(), size_t(1));              // edges untouched
    QVERIFY(doc.setBehaviour(0, 2));
    QVERIFY(doc.fsm().states[0].params.values.empty());
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void consecutiveParameterChangesMergeIntoOneStep() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    for (double v : {4.5, 4.0, 3.25, 2.0}) QVERIFY(doc.setStateParameter(0, "att", v));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.fsm().states[0].params.get("att"), std::optional<double>(2.0));
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
    doc.undoStack()->redo();
    QCOMPARE(doc.fsm().states[0].params.get("att"), std::optional<double>(2.0));

    // a new drag (after endParameterMerge) is a new step
    doc.endParameterMerge();
    QVERIFY(doc.setStateParameter(0, "att", 1.5));
    QCOMPARE(doc.undoStack()->count(), 2);

    // an edge parameter: another parameter, another step; its own changes merge
    QVERIFY(doc.setEdgeParameter(1, 0, "p", 0.5));
    QVERIFY(doc.setEdgeParameter(1, 0, "p", 0.75));
    QCOMPARE(doc.undoStack()->count(), 3);
    QCOMPARE(doc.fsm().states[1].edges[0].params.get("p"), std::optional<double>(0.75));
    // a different edge's parameter does not merge with it
    QVERIFY(doc.setEdgeParameter(1, 1, "p", 0.5));
    QCOMPARE(doc.undoStack()->count(), 4);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm().states[1].edges[0].params.get("p"), std::optional<double>(0.25));
    QCOMPARE(doc.fsm().states[1].edges[1].params.get("p"), std::optional<double>(1));
  }

  void aDragBackToTheStartLeavesNoStep() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.setEdgeParameter(0, 0, "p", 0.3));
    QVERIFY(doc.setEdgeParameter(0, 0, "p", 1));
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void parametersOutsideTheModuleOrItsDomainAreRefused() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QSignalSpy refused(&doc, &FsmDocument::refused);
    QVERIFY(!doc.setStateParameter(0, "att", 5.5));
    QVERIFY2(refused.last()[0].toString().contains("[1, 5]"), qPrintable(refused.last()[0].toString()));
    QVERIFY(!doc.setStateParameter(1, "rwm", 10));  // Stop has no parameter
    QVERIFY(refused.last()[0].toString().contains("Stop has no parameter 'rwm'"));
    QVERIFY(!doc.setEdgeParameter(0, 0, "w", 1));  // BlackFloor has only β
    QVERIFY(!doc.setEdgeParameter(0, 3, "p", 0.5));
    QVERIFY(refused.last()[0].toString().contains("no transition 3"));
    QVERIFY(doc.setBehaviour(1, 0));
    QVERIFY(!doc.setStateParameter(1, "rwm", 7.5));  // integer 1..100
    QCOMPARE(doc.undoStack()->count(), 1);
  }

  void addEdgeGetsConditionDefaultsAndUndoes() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.addEdge(0, 1, 3));
    const PfsmEdge& e = doc.fsm().states[0].edges[1];
    QCOMPARE(e.target, 1);
    QCOMPARE(e.condition, 3);
    QCOMPARE(e.params, (ModuleParams{{{"p", 5}, {"w", 10}}}));  // ξ mid of 1..10 rounded down, η mid of [0, 20]
    QVERIFY(doc.addEdge(1, 0, 5));
    QCOMPARE(doc.fsm().states[1].edges[2].params, (ModuleParams{{{"p", 0.25}}}));  // Fig. 2
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void selfLoopAndFifthEdgeAreRefused() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QSignalSpy refused(&doc, &FsmDocument::refused);
    QVERIFY(!doc.addEdge(1, 1, 0));
    QVERIFY2(refused.last()[0].toString().contains("self-loop"), qPrintable(refused.last()[0].toString()));
    QVERIFY(doc.addEdge(1, 0, 0));
    QVERIFY(doc.addEdge(1, 0, 2));
    QCOMPARE(doc.fsm().states[1].edges.size(), size_t(4));
    QVERIFY(!doc.addEdge(1, 0, 1));
    QVERIFY2(refused.last()[0].toString().contains("at most 4 outgoing transitions"),
             qPrintable(refused.last()[0].toString()));
    QCOMPARE(refused.count(), 2);
    QCOMPARE(doc.fsm().states[1].edges.size(), size_t(4));
    QVERIFY(!doc.addEdge(0, 7, 0));
    QVERIFY(refused.last()[0].toString().contains("no state 7"));
  }

  void removeEdgeAndUndo() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.removeEdge(1, 0));
    QCOMPARE(doc.fsm().states[1].edges.size(), size_t(1));
    QCOMPARE(doc.fsm().states[1].edges[0].condition, 1);  // gray-floor moved up
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void setConditionResetsParametersToDefaults() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.setCondition(1, 0, 4));
    QCOMPARE(doc.fsm().states[1].edges[0].condition, 4);
    QCOMPARE(doc.fsm().states[1].edges[0].params, (ModuleParams{{{"p", 5}, {"w", 10}}}));
    QCOMPARE(doc.fsm().states[1].edges[0].target, 0);
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void setEdgeTargetRefusesASelfLoop() {
    FsmDocument doc;
    doc.reset(parse(kFourStates), grid(4));
    QSignalSpy refused(&doc, &FsmDocument::refused);
    QVERIFY(doc.setEdgeTarget(0, 0, 1));
    QCOMPARE(doc.fsm().states[0].edges[0].target, 1);
    QVERIFY(!doc.setEdgeTarget(0, 0, 0));
    QVERIFY(refused.last()[0].toString().contains("self-loop"));
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm().states[0].edges[0].target, 3);
  }

  void makeInitialSwapsStatesAndTargets() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QVERIFY(doc.makeInitial(1));
    QCOMPARE(doc.fsm().states[0].behaviour, 1);
    QCOMPARE(doc.fsm().states[0].edges[0].target, 1);
    QCOMPARE(doc.fsm().states[1].edges[0].target, 0);
    QCOMPARE(doc.position(0), QPointF(100, 10));
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
    QCOMPARE(doc.positions(), grid(2));
  }

  void replaceFromStringIsOneStep() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QString error;
    QVERIFY(doc.replaceFromString(kFourStates, &error));
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.canonical(), QString(kFourStates));
    QCOMPARE(doc.positions().size(), 4);  // laid out anew
    // the named dialect is read too; same state count keeps the positions
    const QVector<QPointF> laid = doc.positions();
    QVERIFY(doc.replaceFromString(QString::fromStdString(test::kFig2Named), &error));
    QCOMPARE(doc.fsm(), test::fig2());
    QCOMPARE(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    QCOMPARE(doc.canonical(), QString(kFourStates));
    QCOMPARE(doc.positions(), laid);
    doc.undoStack()->undo();
    QCOMPARE(doc.fsm(), test::fig2());
    QCOMPARE(doc.positions(), grid(2));
  }

  void aBadStringChangesNothing() {
    FsmDocument doc;
    doc.reset(test::fig2(), grid(2));
    QSignalSpy changed(&doc, &FsmDocument::changed);
    QString error;
    QVERIFY(!doc.replaceFromString("--nstates 2 --s0 9 --s1 1", &error));
    QVERIFY2(error.contains("token 3 '--s0'") && error.contains("'9'"), qPrintable(error));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.fsm(), test::fig2());
  }

  void replaceFsmRefusesAnInvalidMachine() {
    FsmDocument doc;
    QSignalSpy refused(&doc, &FsmDocument::refused);
    Pfsm loop{{PfsmState{1, {}, {PfsmEdge{0, 5, ModuleParams{{{"p", 0.5}}}}}}}};
    QVERIFY(!doc.replaceFsm(loop));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(doc.stateCount(), 0);
  }

  void autoLayoutIsOneStep() {
    FsmDocument doc;
    doc.reset(parse(kFourStates), QVector<QPointF>(4, QPointF(0, 0)));
    QString error;
    QVERIFY2(doc.autoLayout(&error), qPrintable(error));
    QCOMPARE(doc.undoStack()->count(), 1);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) QVERIFY(doc.position(i) != doc.position(j));
    doc.undoStack()->undo();
    QCOMPARE(doc.positions(), QVector<QPointF>(4, QPointF(0, 0)));
  }

  void resetRefusesAnInvalidMachine() {
    FsmDocument doc;
    doc.reset(test::fig2());
    QSignalSpy refused(&doc, &FsmDocument::refused);
    Pfsm dangling{{PfsmState{1, {}, {PfsmEdge{3, 5, ModuleParams{{{"p", 0.5}}}}}}, PfsmState{1, {}, {}}}};
    QVERIFY(!doc.reset(dangling));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(doc.fsm(), test::fig2());
    QVERIFY(doc.reset(Pfsm{}));  // a new, empty design
    QCOMPARE(doc.stateCount(), 0);
  }

  void resetClearsTheUndoStack() {
    FsmDocument doc;
    QVERIFY(doc.addState(0, QPointF()));
    doc.reset(test::fig2());
    QCOMPARE(doc.undoStack()->count(), 0);
    QCOMPARE(doc.positions().size(), 2);
    QCOMPARE(doc.canonical().toStdString(), test::kFig2Canonical);
  }
};

QTEST_MAIN(FsmDocumentTest)
#include "fsm_document_test.moc"
