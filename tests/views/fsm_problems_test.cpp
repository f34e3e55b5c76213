// The editor's problems list (issue 11, item 5): every violation of the paper's limits at once, for
// the document or for the FSM string being typed; clicking one selects its state or transition.
#include <QListWidget>
#include <QPlainTextEdit>
#include <QTest>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_problems.h"
#include "views/fsm_text_pane.h"

using namespace automode;
using namespace automode::views;

namespace {

QStringList texts(const FsmProblems& p) {
  QStringList out;
  for (const FsmIssue& i : p.problems()) out << QString::fromStdString(i.message);
  return out;
}

bool any_contains(const QStringList& list, const QString& part) {
  for (const QString& s : list)
    if (s.contains(part)) return true;
  return false;
}

}  // namespace

class FsmProblemsTest : public QObject {
  Q_OBJECT

 private slots:
  void aDesignInTheSpaceHasNoProblems() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QVERIFY(editor.problems()->problems().empty());
    FsmEditor empty;
    QVERIFY(any_contains(texts(*empty.problems()), "no initial state"));
  }

  void anUnreachableStateIsAWarningAndAClickSelectsIt() {
    FsmEditor editor;
    Pfsm fsm = test::fig2();
    fsm.states.push_back(PfsmState{0, ModuleParams{{{"rwm", 5}}}, {}});  // S2: no transition leads to it
    editor.document()->reset(fsm);
    const auto& problems = editor.problems()->problems();
    QCOMPARE(problems.size(), size_t(1));
    QVERIFY(!problems[0].error);
    QVERIFY(QString::fromStdString(problems[0].message).contains("unreachable"));
    QListWidget* list = editor.problems()->list();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
    QCOMPARE(editor.canvas()->selectedState(), 2);
    // mended: the list follows the document
    QVERIFY(editor.document()->addEdge(0, 2, 0));
    QVERIFY(editor.problems()->problems().empty());
  }

  void everyProblemOfATypedStringAtOnce() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    // five states, τ = 150, β = 2 on a transition: the reader stops at the first, the list shows all
    editor.textPane()->editor()->setPlainText(
        "--nstates 5 --s0 0 --rwm0 150 --n0 1 --n0x0 0 --c0x0 5 --p0x0 2 --s1 1 --s2 1 --s3 1 --s4 1");
    QVERIFY(!editor.textPane()->applyNow());
    QVERIFY(editor.problems()->showsText());
    const QStringList found = texts(*editor.problems());
    QVERIFY2(any_contains(found, "5 states"), qPrintable(found.join(" | ")));
    QVERIFY2(any_contains(found, "rwm = 150"), qPrintable(found.join(" | ")));
    QVERIFY2(any_contains(found, "p = 2"), qPrintable(found.join(" | ")));
    QCOMPARE(editor.document()->fsm(), test::fig2());  // the document keeps its FSM
    // the string mended: the document's (no) problems again
    editor.textPane()->editor()->setPlainText(QString::fromStdString(test::kFig2Canonical));
    QVERIFY(editor.textPane()->applyNow());
    QVERIFY(!editor.problems()->showsText());
    QVERIFY(editor.problems()->problems().empty());
  }

  void aStringThatDoesNotReadGivesTheReadersError() {
    const auto problems = text_problems("--nstates two");
    QCOMPARE(problems.size(), size_t(1));
    QVERIFY(problems[0].error);
  }
};

QTEST_MAIN(FsmProblemsTest)
#include "fsm_problems_test.moc"
