// Typing a parameter value in the inspector's spin boxes (issue 11, C1): a value outside the
// design-space range is refused with a message naming the range, never turned into another value.
#include <QAbstractSpinBox>
#include <QLineEdit>
#include <QTest>
#include <QUndoStack>

#include "core/modules/module_registry.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_inspector.h"
#include "views/fsm_labels.h"

using namespace automode;
using namespace automode::views;

namespace {

// one state of `behaviour`, or two states joined by an edge of `condition`, every parameter at its minimum
Pfsm with_module(const ModuleSpec& module) {
  ModuleParams params;
  for (const ParameterSpec& p : module.params) params.set(std::string(p.flag), p.min);
  if (module.kind == ModuleKind::Behaviour) return Pfsm{{PfsmState{module.id, params, {}}}};
  return Pfsm{{PfsmState{1, {}, {PfsmEdge{1, module.id, params}}}, PfsmState{1, {}, {}}}};
}

QString range_text(const ParameterSpec& p) { return QString("[%1, %2]").arg(p.min).arg(p.max); }

// replaces the box's text by typing `text` and presses Enter
void type_into(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Return);
}

}  // namespace

class FsmParameterEntryTest : public QObject {
  Q_OBJECT

 private slots:
  // the case: 150 for τ (rwm) in 1..100 became 15
  void aValueAboveTheRangeIsRefusedNotTruncated() {
    FsmEditor editor;
    editor.document()->reset(Pfsm{{PfsmState{0, ModuleParams{{{"rwm", 50}}}, {}}}});
    editor.resize(900, 600);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    editor.canvas()->selectState(0);
    QAbstractSpinBox* box = editor.inspector()->parameterSpinBox("rwm");
    QVERIFY(box);
    type_into(box, "150");
    QCOMPARE(editor.document()->fsm().states[0].params.get("rwm"), std::optional<double>(50));
    QCOMPARE(editor.document()->undoStack()->count(), 0);
    QVERIFY2(editor.message().contains("value 150 outside [1, 100]"), qPrintable(editor.message()));
    QVERIFY2(editor.message().contains("rwm"), qPrintable(editor.message()));
    QCOMPARE(box->text(), QString("50"));  // the box shows the value the document kept
    // a value inside the range is applied on Enter, in one step
    type_into(box, "73");
    QCOMPARE(editor.document()->fsm().states[0].params.get("rwm"), std::optional<double>(73));
    QCOMPARE(editor.document()->undoStack()->count(), 1);
  }

  // every parameter editor of every module: the digits typed on the way are not applied either
  void everyParameterRefusesAValueOutsideItsRange() {
    for (const auto& list : {behaviours(), conditions()})
      for (const ModuleSpec& module : list)
        for (const ParameterSpec& p : module.params) {
          const QString name = QString("%1 %2").arg(qstr(module.label), qstr(p.flag));
          FsmEditor editor;
          editor.document()->reset(with_module(module));
          editor.resize(900, 600);
          editor.show();
          QVERIFY(QTest::qWaitForWindowExposed(&editor));
          const bool behaviour = module.kind == ModuleKind::Behaviour;
          behaviour ? editor.canvas()->selectState(0) : editor.canvas()->selectEdge(0, 0);
          QAbstractSpinBox* box = editor.inspector()->parameterSpinBox(qstr(p.flag));
          QVERIFY2(box, qPrintable(name));
          const QString typed = QString::number(p.max * 10);  // its first digits may lie in the range
          type_into(box, typed);
          const ModuleParams& now =
              behaviour ? editor.document()->fsm().states[0].params : editor.document()->fsm().states[0].edges[0].params;
          QVERIFY2(now.get(std::string(p.flag)) == std::optional<double>(p.min), qPrintable(name));
          const QString expected = QString("value %1 outside %2").arg(typed, range_text(p));
          QVERIFY2(editor.message().contains(expected), qPrintable(name + ": " + editor.message()));
          // below the range too
          type_into(box, QString::number(p.min - 1));
          QVERIFY2(now.get(std::string(p.flag)) == std::optional<double>(p.min), qPrintable(name));
          QVERIFY2(editor.message().contains("outside " + range_text(p)), qPrintable(name + ": " + editor.message()));
        }
  }

  void tooManyDecimalsAreReportedNotDropped() {
    FsmEditor editor;
    editor.document()->reset(Pfsm{{PfsmState{4, ModuleParams{{{"att", 2}}}, {}}}});
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    editor.canvas()->selectState(0);
    QAbstractSpinBox* box = editor.inspector()->parameterSpinBox("att");
    type_into(box, "3.257");
    QVERIFY2(editor.message().contains("at most 2 decimals"), qPrintable(editor.message()));
    QCOMPARE(editor.document()->fsm().states[0].params.get("att"), std::optional<double>(2));
    type_into(box, "3x");
    QVERIFY2(editor.message().contains("not a number"), qPrintable(editor.message()));
    QCOMPARE(editor.document()->fsm().states[0].params.get("att"), std::optional<double>(2));
  }
};

QTEST_MAIN(FsmParameterEntryTest)
#include "fsm_parameter_entry_test.moc"
