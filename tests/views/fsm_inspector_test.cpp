// FsmInspector: a slider and a spin box per parameter over its range, in sync; a drag is one undo step.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_document.h"
#include "views/fsm_inspector.h"

using namespace automode;
using namespace automode::views;

class FsmInspectorTest : public QObject {
  Q_OBJECT

 private slots:
  void stateParametersHaveTheirRange() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showState(0);
    QCOMPARE(inspector.behaviourCombo()->currentData().toInt(), 4);
    QSlider* slider = inspector.parameterSlider("att");
    auto* box = qobject_cast<QDoubleSpinBox*>(inspector.parameterSpinBox("att"));
    QVERIFY(slider && box);
    QCOMPARE(box->minimum(), 1.0);
    QCOMPARE(box->maximum(), 5.0);
    QCOMPARE(box->value(), 5.0);
    QCOMPARE(slider->minimum(), 100);  // 0.01 steps
    QCOMPARE(slider->maximum(), 500);
    QCOMPARE(slider->value(), 500);
  }

  void aSliderDragIsOneMergedStepAndTheSpinBoxFollows() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showState(0);
    QSlider* slider = inspector.parameterSlider("att");
    auto* box = qobject_cast<QDoubleSpinBox*>(inspector.parameterSpinBox("att"));
    for (int v : {480, 455, 390, 325}) slider->setValue(v);
    QCOMPARE(doc.fsm().states[0].params.get("att"), std::optional<double>(3.25));
    QCOMPARE(box->value(), 3.25);
    QCOMPARE(doc.undoStack()->count(), 1);
    emit slider->sliderReleased();  // the drag ends
    slider->setValue(200);
    emit slider->sliderReleased();
    QCOMPARE(doc.undoStack()->count(), 2);
    // the spin box drives the slider
    box->setValue(1.5);
    QCOMPARE(slider->value(), 150);
    QCOMPARE(doc.fsm().states[0].params.get("att"), std::optional<double>(1.5));
    QCOMPARE(doc.undoStack()->count(), 3);
    // undo moves the controls back
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(box->value(), 3.25);
    QCOMPARE(slider->value(), 325);
  }

  void integerParametersUseASpinBox() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showState(1);
    inspector.behaviourCombo()->setCurrentIndex(inspector.behaviourCombo()->findData(0));
    QCOMPARE(doc.fsm().states[1].behaviour, 0);
    auto* box = qobject_cast<QSpinBox*>(inspector.parameterSpinBox("rwm"));
    QVERIFY(box);
    QCOMPARE(box->minimum(), 1);
    QCOMPARE(box->maximum(), 100);
    QCOMPARE(box->value(), 50);
    inspector.parameterSlider("rwm")->setValue(73);
    QCOMPARE(box->value(), 73);
    QCOMPARE(doc.fsm().states[1].params.get("rwm"), std::optional<double>(73));
  }

  void edgesShowConditionTargetAndParameters() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showEdge(1, 0);
    QCOMPARE(inspector.conditionCombo()->currentData().toInt(), 5);
    QCOMPARE(inspector.targetCombo()->count(), 1);  // no self-loop offered
    QCOMPARE(inspector.targetCombo()->currentData().toInt(), 0);
    inspector.conditionCombo()->setCurrentIndex(inspector.conditionCombo()->findData(3));
    QCOMPARE(doc.fsm().states[1].edges[0].condition, 3);
    QVERIFY(qobject_cast<QSpinBox*>(inspector.parameterSpinBox("p")));        // ξ integer 1..10
    QVERIFY(qobject_cast<QDoubleSpinBox*>(inspector.parameterSpinBox("w")));  // η real [0, 20]
    inspector.parameterSlider("w")->setValue(1234);
    QCOMPARE(doc.fsm().states[1].edges[0].params.get("w"), std::optional<double>(12.34));
  }

  void makeInitialAsksToSelectStateZero() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showState(1);
    QSignalSpy request(&inspector, &FsmInspector::selectionRequested);
    inspector.makeInitialButton()->click();
    QCOMPARE(doc.fsm().states[0].behaviour, 1);
    QCOMPARE(request.count(), 1);
    QCOMPARE(request[0][0].toInt(), 0);
  }

  void aRemovedSelectionClearsThePane() {
    FsmDocument doc;
    doc.reset(test::fig2());
    FsmInspector inspector(&doc);
    inspector.showEdge(1, 1);
    QVERIFY(doc.removeState(0));
    QCOMPARE(inspector.shownState(), -1);
    QVERIFY(!inspector.conditionCombo());
  }
};

QTEST_MAIN(FsmInspectorTest)
#include "fsm_inspector_test.moc"
