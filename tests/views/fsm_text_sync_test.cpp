// The FSM string pane and the graph stay in sync both ways; a bad string names its token and changes nothing.
#include <QCheckBox>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_text_pane.h"

using namespace automode;
using namespace automode::views;

class FsmTextSyncTest : public QObject {
  Q_OBJECT

 private:
  static void type(FsmTextPane* pane, const QString& text) {
    pane->editor()->selectAll();
    pane->editor()->insertPlainText(text);  // like typing or pasting: a user edit
  }

 private slots:
  void typingAStringReplacesTheDocumentInOneStep() {
    FsmEditor editor;
    QSignalSpy design(&editor, &FsmEditor::designChanged);
    FsmTextPane* pane = editor.textPane();
    type(pane, QString::fromStdString(test::kFig2Canonical));
    QVERIFY(pane->debounceTimer()->isActive());  // applied after the pause, not per keystroke
    QCOMPARE(editor.document()->stateCount(), 0);
    QVERIFY(pane->applyNow());
    QVERIFY(!pane->debounceTimer()->isActive());
    QCOMPARE(editor.document()->fsm(), test::fig2());
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    QCOMPARE(design.count(), 1);
    QCOMPARE(design[0][0].toString().toStdString(), test::kFig2Canonical);
    // the canvas redrew: both states and the three transitions have places
    QCOMPARE(editor.document()->positions().size(), 2);
    QVERIFY(editor.canvas()->nodeSize(1).width() > 0);
    QVERIFY(editor.canvas()->edgePoint(1, 1) != QPointF());
    QVERIFY(pane->errorMessage().isEmpty());
  }

  void thePaperDialectIsReadToo() {
    FsmEditor editor;
    type(editor.textPane(), QString::fromStdString(test::kFig2Named));
    QVERIFY(editor.textPane()->applyNow());
    QCOMPARE(editor.document()->fsm(), test::fig2());
    QCOMPARE(editor.canonical().toStdString(), test::kFig2Canonical);
  }

  void editingTheGraphRewritesTheString() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    FsmTextPane* pane = editor.textPane();
    QCOMPARE(pane->editor()->toPlainText().toStdString(), test::kFig2Canonical);
    QVERIFY(editor.document()->setEdgeParameter(1, 0, "p", 0.5));
    QCOMPARE(pane->editor()->toPlainText(),
             QString("--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 "
                     "--p1x0 0.5 --n1x1 0 --c1x1 1 --p1x1 1"));
    QVERIFY(!pane->debounceTimer()->isActive());  // the pane's own rewrite is not a user edit
    pane->setNamedDialect(true);
    QVERIFY(pane->editor()->toPlainText().contains("--s0 attraction --alpha0 5"));
    QVERIFY(pane->editor()->toPlainText().contains("--c1x0 fixed-probability --beta1x0 0.5"));
    QVERIFY(editor.document()->setBehaviour(1, 0));
    QVERIFY(pane->editor()->toPlainText().contains("--s1 exploration --tau1 50"));
    editor.document()->undoStack()->undo();
    QVERIFY(pane->editor()->toPlainText().contains("--s1 stop"));
  }

  void anErrorNamesTheTokenAndLeavesTheDocumentUnchanged() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QSignalSpy design(&editor, &FsmEditor::designChanged);
    FsmTextPane* pane = editor.textPane();
    type(pane, "--nstates 2 --s0 4 --att0 9 --s1 1");
    QVERIFY(!pane->applyNow());
    QVERIFY2(pane->errorMessage().contains("token 5 '--att0'"), qPrintable(pane->errorMessage()));
    QCOMPARE(pane->highlightedText(), QString("--att0 9"));
    QCOMPARE(editor.document()->fsm(), test::fig2());
    QCOMPARE(editor.document()->undoStack()->count(), 0);
    QCOMPARE(design.count(), 0);
    // the text stays as typed, to be corrected
    QCOMPARE(pane->editor()->toPlainText(), QString("--nstates 2 --s0 4 --att0 9 --s1 1"));
    // correcting it applies and clears the error
    type(pane, "--nstates 2 --s0 4 --att0 4 --s1 1");
    QVERIFY(pane->applyNow());
    QVERIFY(pane->errorMessage().isEmpty());
    QVERIFY(pane->highlightedText().isEmpty());
    QCOMPARE(editor.document()->fsm().states[0].params.get("att"), std::optional<double>(4));
  }

  void anUnknownTokenIsHighlightedAlone() {
    FsmEditor editor;
    FsmTextPane* pane = editor.textPane();
    type(pane, "--nstates 1\n--s0 0 --rwm0 20 --brd0 3");
    QVERIFY(!pane->applyNow());
    QVERIFY2(pane->errorMessage().contains("token 7 '--brd0'"), qPrintable(pane->errorMessage()));
    QCOMPARE(pane->highlightedText(), QString("--brd0"));
    QCOMPARE(editor.document()->stateCount(), 0);
  }

  void anEmptyTextKeepsTheDocument() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    type(editor.textPane(), "   ");
    QVERIFY(!editor.textPane()->applyNow());
    QVERIFY(!editor.textPane()->errorMessage().isEmpty());
    QCOMPARE(editor.document()->fsm(), test::fig2());
  }

  void aGraphEditDiscardsAPendingError() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    FsmTextPane* pane = editor.textPane();
    type(pane, "--nstates 2 --s0 12");
    QVERIFY(!pane->applyNow());
    QVERIFY(editor.document()->moveState(0, QPointF(5, 5)));
    QVERIFY(pane->errorMessage().isEmpty());
    QCOMPARE(pane->editor()->toPlainText().toStdString(), test::kFig2Canonical);
  }

  void errorRangeFindsTokensAcrossLines() {
    const QString text = "--nstates 2\n\t--s0   4 --att0 9";
    const TextRange r = error_range(text, "token 5 '--att0': expected att α real [1, 5] (design space), got '9'");
    QCOMPARE(text.mid(r.start, r.length), QString("--att0 9"));
    QCOMPARE(error_range(text, "missing '--nstates K'").length, 0);
    QCOMPARE(token_range(text, 9).length, 0);
  }
};

QTEST_MAIN(FsmTextSyncTest)
#include "fsm_text_sync_test.moc"
