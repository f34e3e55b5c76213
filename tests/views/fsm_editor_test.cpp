// FsmEditor: files, import, export, actions, refused messages, recent files.
#include <QAction>
#include <QFile>
#include <QImage>
#include <QListWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_file.h"
#include "views/fsm_palette.h"

using namespace automode;
using namespace automode::views;

class FsmEditorTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // QSettings in a test location, not the user's
    QVERIFY(dir_.isValid());
  }

  void init() { QSettings("AutoMoDe", "Studio").remove("recentFiles"); }

  void saveAndOpenRoundTrip() {
    FsmEditor editor;
    QString error;
    QVERIFY2(editor.importString(QString::fromStdString(test::kFig2Named), &error), qPrintable(error));
    QVERIFY(editor.document()->moveState(1, QPointF(400, 120)));
    QVERIFY(editor.isModified());
    const QString path = dir_.filePath("fig2.fsm");
    QVERIFY2(editor.saveFile(path, &error), qPrintable(error));
    QVERIFY(!editor.isModified());
    QCOMPARE(editor.currentFile(), path);

    FsmEditor other;
    QSignalSpy design(&other, &FsmEditor::designChanged);
    QVERIFY2(other.openFile(path, &error), qPrintable(error));
    QCOMPARE(other.document()->fsm(), test::fig2());
    QCOMPARE(other.document()->position(1), QPointF(400, 120));
    QCOMPARE(other.document()->undoStack()->count(), 0);
    QCOMPARE(design.count(), 1);
    QCOMPARE(design[0][0].toString().toStdString(), test::kFig2Canonical);
  }

  void openErrorsReachTheCallerAndTheMessageLine() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    const QString path = dir_.filePath("bad.fsm");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"layout\": []}");
    f.close();
    QString error;
    QVERIFY(!editor.openFile(path, &error));
    QVERIFY2(error.contains("missing \"fsm\""), qPrintable(error));
    QCOMPARE(editor.message(), error);
    QCOMPARE(editor.document()->fsm(), test::fig2());
  }

  void importIsOneUndoStepAndNamesBadTokens() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QString error;
    QVERIFY(!editor.importString("--nstates 5 --s0 1", &error));
    QVERIFY2(error.contains("token 2 '5'") || error.contains("'--nstates'"), qPrintable(error));
    QVERIFY(editor.importString("--nstates 1 --s0 0 --rwm0 20", &error));
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    editor.undoAction()->trigger();
    QCOMPARE(editor.document()->fsm(), test::fig2());
    editor.redoAction()->trigger();
    QCOMPARE(editor.canonical(), QString("--nstates 1 --s0 0 --rwm0 20"));
  }

  void actionsHaveTheirShortcuts() {
    FsmEditor editor;
    QCOMPARE(editor.undoAction()->shortcut(), QKeySequence("Ctrl+Z"));
    QCOMPARE(editor.redoAction()->shortcut(), QKeySequence("Ctrl+Shift+Z"));
    QVERIFY(editor.deleteAction()->shortcuts().contains(QKeySequence(Qt::Key_Delete)));
    QVERIFY(!editor.autoLayoutAction()->shortcut().isEmpty());
  }

  void deleteAndAutoLayoutActions() {
    FsmEditor editor;
    editor.document()->reset(test::fig2(), {QPointF(0, 0), QPointF(0, 0)});
    editor.autoLayoutAction()->trigger();
    QVERIFY(editor.document()->position(0) != editor.document()->position(1));
    QCOMPARE(editor.document()->undoStack()->count(), 1);
    QVERIFY(!editor.deleteAction()->isEnabled());
    editor.canvas()->selectEdge(1, 0);
    QVERIFY(editor.deleteAction()->isEnabled());
    editor.deleteAction()->trigger();
    QCOMPARE(editor.document()->fsm().states[1].edges.size(), size_t(1));
    QVERIFY(!editor.deleteAction()->isEnabled());
  }

  void refusedEditsShowOnTheMessageLine() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QVERIFY(!editor.document()->addEdge(0, 0, 0));
    QVERIFY(editor.message().contains("self-loop"));
    QVERIFY(editor.document()->moveState(0, QPointF(1, 1)));
    QVERIFY(editor.message().isEmpty());  // the next change clears it
  }

  void exportsTheGraphAsSvgAndPng() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    editor.canvas()->selectState(0);
    QString error;
    const QString svg = dir_.filePath("fig2.svg"), png = dir_.filePath("fig2.png");
    QVERIFY2(editor.exportSvg(svg, &error), qPrintable(error));
    QVERIFY2(editor.exportPng(png, &error), qPrintable(error));
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("Attraction"));
    QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > 200 && image.height() > 50);
    QCOMPARE(editor.canvas()->selectedState(), 0);  // export leaves the selection alone
    FsmEditor empty;
    QVERIFY(!empty.exportPng(png, &error));
    QVERIFY(error.contains("no state"));
  }

  void recentFilesKeepTheLastEightMostRecentFirst() {
    FsmEditor editor;
    editor.document()->reset(test::fig2());
    QString error;
    for (int i = 0; i < 10; ++i) QVERIFY(editor.saveFile(dir_.filePath(QString("r%1.fsm").arg(i)), &error));
    QVERIFY(editor.openFile(dir_.filePath("r3.fsm"), &error));
    const QStringList recent = editor.recentFiles();
    QCOMPARE(recent.size(), 8);
    QCOMPARE(recent[0], dir_.filePath("r3.fsm"));
    QCOMPARE(recent[1], dir_.filePath("r9.fsm"));
    QCOMPARE(recent.count(dir_.filePath("r3.fsm")), 1);
    QVERIFY(!recent.contains(dir_.filePath("r0.fsm")));
    QCOMPARE(QSettings("AutoMoDe", "Studio").value("recentFiles").toStringList(), recent);
  }
};

QTEST_MAIN(FsmEditorTest)
#include "fsm_editor_test.moc"
