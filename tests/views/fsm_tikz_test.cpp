// Export of the graph as TikZ (issue 11, item 5): a standalone picture with one node per state where
// the canvas draws it, the initial state marked, one arrow and one label per transition, and the
// text escaped for LaTeX.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_tikz.h"

using namespace automode;
using namespace automode::views;

namespace {

int count(const QString& text, const QString& pattern) {
  return static_cast<int>(text.count(QRegularExpression(pattern, QRegularExpression::MultilineOption)));
}

}  // namespace

class FsmTikzTest : public QObject {
  Q_OBJECT

 private slots:
  void fig2IsAStandalonePictureOfItsStatesAndTransitions() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    editor.canvas()->selectState(1);  // a selection is not exported
    QTemporaryDir dir;
    const QString path = dir.filePath("fig2.tex");
    QString error;
    QVERIFY2(editor.exportTikz(path, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString tex = QString::fromUtf8(f.readAll());
    QVERIFY(tex.contains("\\documentclass[tikz, border=4pt]{standalone}"));
    QCOMPARE(count(tex, "\\\\begin\\{tikzpicture\\}"), 1);
    QCOMPARE(count(tex, "\\\\end\\{tikzpicture\\}"), 1);
    QCOMPARE(count(tex, "^  \\\\node\\[state"), 2);      // one per state
    QCOMPARE(count(tex, "^  \\\\draw\\[transition\\]"), 3);  // one per transition
    QCOMPARE(count(tex, "^  \\\\node\\[condition\\]"), 3);   // its label
    QCOMPARE(count(tex, "^  \\\\node\\[state, initial"), 1);  // S0 only
    QVERIFY(tex.contains("(s0) at (" + QString::number(editor.document()->position(0).x(), 'f', 2)));
    QVERIFY(tex.contains("\\draw[transition] (s0) .. controls"));
    QVERIFY(tex.contains("(s1);"));
    // the parameters in math, the paper's symbols as TeX's
    QVERIFY(tex.contains("S0: Attraction\\\\ $\\alpha=5$"));
    QVERIFY(tex.contains("FixedProbability\\\\ $\\beta=0.25$"));
    QVERIFY(!tex.contains(QChar(0x03b1)));  // no raw α
    QVERIFY(tex.contains("% " + editor.canonical()));
    QCOMPARE(tex.count('{'), tex.count('}'));
    QCOMPARE(tex, editor.tikz());
  }

  void latexSpecialCharactersAreEscaped() {
    QCOMPARE(tikz_escape("50% a_b & {c} $d #e ~f ^g \\h"),
             QString("50\\% a\\_b \\& \\{c\\} \\$d \\#e \\textasciitilde{}f \\^{}g \\textbackslash{}h"));
  }

  void nothingToExportIsRefused() {
    FsmEditor editor;
    QTemporaryDir dir;
    QString error;
    QVERIFY(!editor.exportTikz(dir.filePath("empty.tex"), &error));
    QVERIFY(error.contains("no state"));
    QVERIFY(!QFile::exists(dir.filePath("empty.tex")));
  }
};

QTEST_MAIN(FsmTikzTest)
#include "fsm_tikz_test.moc"
