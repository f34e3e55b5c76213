// Copy and paste of states (issue 11, item 5): the selected states go to the system clipboard with
// their outgoing transitions (kStatesMimeType) and as an AutoMoDe FSM string (text); pasting is one
// undo step, refused past the paper's 4 states, and works between two editors (two windows).
#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QMimeData>
#include <QTest>
#include <QUndoStack>

#include "core/fsm/fsm_reader.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_clipboard.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"

using namespace automode;
using namespace automode::views;

class FsmClipboardTest : public QObject {
  Q_OBJECT

 private slots:
  void init() { QGuiApplication::clipboard()->clear(); }

  void copiedStatesGoToTheClipboardAsMimeAndAsAnFsmString() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    editor.canvas()->selectState(0);
    editor.canvas()->toggleState(1);  // Ctrl+click
    QCOMPARE(editor.canvas()->selectedStates(), QVector<int>({0, 1}));
    QVERIFY(editor.copyAction()->isEnabled());
    editor.copyAction()->trigger();
    const QMimeData* data = QGuiApplication::clipboard()->mimeData();
    QVERIFY(data && data->hasFormat(kStatesMimeType));
    // the text is the copied states as an AutoMoDe string: here the whole of Fig. 2
    QCOMPARE(data->text().toStdString(), test::kFig2Canonical);
    QVERIFY(read_fsm(data->text().toStdString()).ok());
  }

  void pasteInTheSameWindowKeepsTransitionsToStatesNotCopied() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    editor.canvas()->selectState(1);
    QVERIFY(editor.canvas()->copySelection());
    QVERIFY(editor.canvas()->paste(QPointF(500, 300)));
    const Pfsm& fsm = editor.document()->fsm();
    QCOMPARE(fsm.states.size(), size_t(3));
    QCOMPARE(fsm.states[2].behaviour, fsm.states[1].behaviour);
    QCOMPARE(fsm.states[2].edges, fsm.states[1].edges);  // both still lead to S0
    QVERIFY(QLineF(editor.document()->position(2), QPointF(500, 300)).length() < 1e-6);
    QCOMPARE(editor.canvas()->selectedStates(), QVector<int>({2}));  // the copy is selected
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    editor.undoAction()->trigger();
    QCOMPARE(editor.document()->fsm(), test::fig2());
  }

  void pastingPastFourStatesIsRefusedWithAMessage() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    editor.canvas()->selectState(0);
    editor.canvas()->toggleState(1);
    QVERIFY(editor.canvas()->copySelection());
    QVERIFY(editor.canvas()->paste());  // 4 states
    QCOMPARE(editor.document()->stateCount(), 4);
    QVERIFY(!editor.canvas()->paste());
    QCOMPARE(editor.document()->stateCount(), 4);
    QVERIFY2(editor.message().contains("at most 4 states"), qPrintable(editor.message()));
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    // the copies of S0 and S1 are joined as the originals are
    const Pfsm& fsm = editor.document()->fsm();
    QCOMPARE(fsm.states[2].edges.size(), size_t(1));
    QCOMPARE(fsm.states[2].edges[0].target, 3);
    QCOMPARE(fsm.states[3].edges[0].target, 2);
    QCOMPARE(fsm.states[3].edges[1].target, 2);
  }

  void betweenTwoWindowsTransitionsToStatesNotCopiedAreLeftOut() {
    FsmEditor a, b;
    a.document()->reset(test::fig2());
    b.document()->reset(Pfsm{{PfsmState{0, ModuleParams{{{"rwm", 20}}}, {}}}});
    a.canvas()->selectState(1);  // Stop, two transitions to S0
    QVERIFY(a.canvas()->copySelection());
    QVERIFY(b.canvas()->paste());
    QCOMPARE(b.document()->stateCount(), 2);
    QCOMPARE(b.document()->fsm().states[1].behaviour, 1);
    QVERIFY(b.document()->fsm().states[1].edges.empty());  // b's S0 is not a's S0
    QVERIFY2(b.message().contains("2 transition"), qPrintable(b.message()));
    // both states copied: the transitions between them come along
    FsmEditor c;
    a.canvas()->selectAll();
    QVERIFY(a.canvas()->copySelection());
    QVERIFY(c.canvas()->paste());
    QCOMPARE(c.document()->fsm(), test::fig2());
  }

  void anFsmStringOnTheClipboardPastesAsStates() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QGuiApplication::clipboard()->setText("--nstates 1 --s0 5 --rep0 2");
    QVERIFY(editor.canvas()->paste());
    QCOMPARE(editor.document()->stateCount(), 3);
    QCOMPARE(editor.document()->fsm().states[2].behaviour, 5);
    QGuiApplication::clipboard()->setText("not an fsm");
    QVERIFY(!editor.canvas()->paste());
    QVERIFY2(editor.message().contains("not an FSM string"), qPrintable(editor.message()));
    QCOMPARE(editor.document()->stateCount(), 3);
  }

  void duplicateIsOneStepAndLeavesTheClipboardAlone() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QGuiApplication::clipboard()->setText("kept");
    editor.canvas()->selectState(0);
    editor.duplicateAction()->trigger();
    QCOMPARE(editor.document()->stateCount(), 3);
    QCOMPARE(editor.document()->fsm().states[2].behaviour, 4);
    QCOMPARE(editor.document()->fsm().states[2].edges, editor.document()->fsm().states[0].edges);
    QVERIFY(editor.document()->position(2) != editor.document()->position(0));
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    QCOMPARE(QGuiApplication::clipboard()->text(), QString("kept"));
  }

  void theActionsHaveTheirShortcuts() {
    FsmEditor editor;
    QCOMPARE(editor.copyAction()->shortcut(), QKeySequence(QKeySequence::Copy));
    QCOMPARE(editor.pasteAction()->shortcut(), QKeySequence(QKeySequence::Paste));
    QCOMPARE(editor.duplicateAction()->shortcut(), QKeySequence("Ctrl+D"));
    QCOMPARE(editor.selectAllAction()->shortcut(), QKeySequence(QKeySequence::SelectAll));
  }
};

QTEST_MAIN(FsmClipboardTest)
#include "fsm_clipboard_test.moc"
