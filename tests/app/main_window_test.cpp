// The main window's wiring: a task and a design reach the arena, the tests and the session; an
// edit in the editor replaces the played design; a network goes to the arena, not the editor.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "app/arena_panel.h"
#include "app/main_window.h"
#include "app/session_panel.h"
#include "app/session_record.h"
#include "app/task_panel.h"
#include "app/test_panel.h"
#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "core/fsm/reference_fsms.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"

using namespace automode;
using namespace automode::studio;

namespace {
QString canonical(const std::string& text) {
  auto fsm = read_fsm(text);
  return fsm ? QString::fromStdString(write_fsm(fsm->fsm)) : QString();
}
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void opensATaskAndTheFig2Design() {
    MainWindow w;
    QVERIFY(w.loadTask("aac"));
    QCOMPARE(w.tasks()->taskId(), QString("AAC"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    QCOMPARE(w.currentDesign(), canonical(kFig2Fsm));
    QCOMPARE(w.editor()->canonical(), canonical(kFig2Fsm));
    QCOMPARE(w.tests()->design(), canonical(kFig2Fsm));
    QVERIFY(w.arena()->playback()->loaded());
    QCOMPARE(w.arena()->playback()->totalTicks(), 1200);  // AAC: 120 s of 0.1 s ticks
  }

  void theLegendNamesEachStatesBehaviour() {
    auto design = parse_design(kFig2Fsm);
    QVERIFY(design.ok());
    QCOMPARE(state_labels(*design), QStringList({"S0 attraction", "S1 stop"}));
  }

  void anEditReplacesThePlayedDesign() {
    MainWindow w;
    QVERIFY(w.loadTask("aac"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    w.arena()->playback()->stepOnce();
    QVERIFY(QTest::qWaitFor([&] { return w.arena()->playback()->tick() == 1; }, 30000));
    QVERIFY(w.editor()->document()->setBehaviour(1, 0));  // S1: stop → exploration
    QVERIFY(w.currentDesign() != canonical(kFig2Fsm));
    QCOMPARE(w.currentDesign(), w.editor()->canonical());
    QCOMPARE(w.arena()->playback()->tick(), 0);  // the new design starts from its placement
    QCOMPARE(w.tests()->design(), w.currentDesign());
    w.editor()->document()->undoStack()->undo();
    QCOMPARE(w.currentDesign(), canonical(kFig2Fsm));
  }

  void aNetworkGoesToTheArenaNotTheEditor() {
    MainWindow w;
    QVERIFY(w.loadTask("aac"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    QString weights = "weights:";
    for (int i = 0; i < 50; ++i) weights += (i ? " " : "") + QString::number((i % 11 - 5) * 0.5);
    QVERIFY(w.loadDesign(weights));
    QCOMPARE(w.currentDesign(), weights);
    QCOMPARE(w.editor()->canonical(), canonical(kFig2Fsm));  // the graph stays as it was
    QVERIFY(w.arena()->playback()->loaded());
  }

  void aSessionRecordsEditsTestsAndPlayedRuns() {
    QTemporaryDir dir;
    MainWindow w;
    QVERIFY(w.loadTask("aac"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    const QString path = dir.filePath("session.jsonl");
    w.sessions()->setDesigner("tester");
    w.sessions()->setRecordPath(path);
    QVERIFY(w.sessions()->startSession());
    QVERIFY(w.editor()->document()->setBehaviour(1, 0));  // an edit
    QSignalSpy tested(w.tests(), &TestPanel::testFinished);
    w.tests()->setSeedCount(3);
    QVERIFY(w.tests()->run());
    QVERIFY(tested.wait(60000));  // a test of 3 seeds
    QSignalSpy played(w.arena(), &ArenaPanel::runFinished);
    w.arena()->playback()->setSpeed(PlaybackController::kMaxSpeed);
    w.arena()->playback()->play();
    QVERIFY(played.wait(60000));  // a run watched to its end
    auto summary = SessionRecord::read(path.toStdString());
    QVERIFY2(summary.ok(), summary.ok() ? "" : summary.error().message.c_str());
    QCOMPARE(summary->task_id, std::string("AAC"));
    QCOMPARE(summary->last_fsm, w.currentDesign().toStdString());
    QVERIFY(summary->edits >= 2);  // the design at the start, then the edit
    QCOMPARE(summary->tests.size(), size_t{2});
    QCOMPARE(summary->tests[0].seeds.size(), size_t{3});
    QCOMPARE(summary->tests[1].seeds.size(), size_t{1});
    QCOMPARE(summary->tests[1].scores[0], played.at(0).at(1).toDouble());
  }

  void badInputIsRefusedWithAMessage() {
    MainWindow w;
    QString error;
    QVERIFY(!w.loadTask("no-such-task", &error));
    QVERIFY2(error.contains("aac"), qPrintable(error));  // the message lists the known tasks
    QVERIFY(w.loadTask("aac"));
    QVERIFY(!w.loadDesign("--nstates 2 --s0 9", &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!w.loadDesign("weights: 1 2 3", &error));
    QVERIFY2(error.contains("50"), qPrintable(error));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
