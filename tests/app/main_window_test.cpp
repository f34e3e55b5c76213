// The main window's wiring: a task and a design reach the arena, the tests and the session; an
// edit in the editor replaces the played design; a network goes to the arena, not the editor.
#include <QDockWidget>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSplitter>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <algorithm>
#include <thread>
#include <QUndoStack>
#include <QtTest>

#include "app/arena_panel.h"
#include "app/main_window.h"
#include "app/autosave.h"
#include "views/fsm_file.h"
#include "app/session_panel.h"
#include "experiments/records/session_record.h"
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

/// answers the unsaved-changes question with `choice` and remembers what was asked
struct ScriptedPrompt {
  UnsavedChoice choice = UnsavedChoice::Cancel;
  QStringList asked;
  UnsavedPrompt prompt() {
    return [this](const QString& action, const QString&) {
      asked << action;
      return choice;
    };
  }
};

QMenu* menu_named(QMainWindow& w, const QString& title) {
  for (QAction* a : w.menuBar()->actions())
    if (a->menu() && a->text().remove('&') == title) return a->menu();
  return nullptr;
}

/// a window on AAC with the Fig. 2 design as its unmodified baseline, autosaving under `root`
std::unique_ptr<MainWindow> baseline_window(const QString& root) {
  auto w = std::make_unique<MainWindow>(nullptr, root);
  if (!w->loadTask("aac") || !w->loadDesign(QString::fromStdString(kFig2Fsm))) return nullptr;
  w->markDesignUnmodified();
  return w;
}

const char kChildEnv[] = "AUTOMODE_MAIN_WINDOW_CHILD";
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // QSettings and the autosave folder in a test location
  }
  void init() { QSettings("AutoMoDe", "Studio").clear(); }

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

  // B6: "Save as mydesign" writes mydesign.fsm, and the Open dialog's filter lists it
  void saveAsAddsTheFsmSuffix() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->saveFsmTo(dir.filePath("mydesign")));
    QVERIFY(QFileInfo::exists(dir.filePath("mydesign.fsm")));
    QVERIFY(!QFileInfo::exists(dir.filePath("mydesign")));
    QCOMPARE(w->currentFile(), dir.filePath("mydesign.fsm"));
    QCOMPARE(MainWindow::withFsmSuffix("a/b.txt"), QString("a/b.txt"));  // a chosen suffix is kept
    QVERIFY(MainWindow::fsmFileFilter().split(";;").first().contains("*.fsm"));
    QVERIFY(w->openFsmFile(dir.filePath("mydesign.fsm")));
  }

  // B7: quitting with unsaved edits asks; Cancel keeps the window, Discard closes it
  void quitWithUnsavedEditsAsks() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    ScriptedPrompt prompt;
    w->setUnsavedPrompt(prompt.prompt());
    QVERIFY(w->close());  // nothing edited: no question
    QVERIFY(prompt.asked.isEmpty());
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    prompt.choice = UnsavedChoice::Cancel;
    QVERIFY(!w->close());
    QCOMPARE(prompt.asked, QStringList({"Quit"}));
    QVERIFY(w->editor()->isModified());
    prompt.choice = UnsavedChoice::Discard;
    QVERIFY(w->close());
  }

  // B7: Save in the question saves to the file before quitting
  void quitCanSaveFirst() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->saveFsmTo(dir.filePath("d.fsm")));
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    ScriptedPrompt prompt;
    prompt.choice = UnsavedChoice::Save;
    w->setUnsavedPrompt(prompt.prompt());
    QVERIFY(w->close());
    views::FsmFileContent saved;
    QString error;
    QVERIFY2(views::load_fsm_file(dir.filePath("d.fsm"), &saved, &error), qPrintable(error));
    QCOMPARE(QString::fromStdString(write_fsm(saved.fsm)), w->editor()->canonical());
  }

  // B7: opening a file, New, importing and another task all ask before a modified design goes
  void replacingAModifiedDesignAsks() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->saveFsmTo(dir.filePath("other.fsm")));
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    const QString edited = w->editor()->canonical();
    ScriptedPrompt prompt;
    w->setUnsavedPrompt(prompt.prompt());
    QVERIFY(!w->openFsmFile(dir.filePath("other.fsm")));
    QVERIFY(!w->newFsm());
    QCOMPARE(w->editor()->canonical(), edited);  // cancelled: nothing replaced
    QCOMPARE(prompt.asked.size(), 2);
    QVERIFY(prompt.asked[0].startsWith("Open other.fsm"));
    QCOMPARE(prompt.asked[1], QString("New design"));
    prompt.choice = UnsavedChoice::Discard;
    QVERIFY(w->newFsm());
    QCOMPARE(w->editor()->document()->stateCount(), 0);
    QVERIFY(!w->editor()->isModified());
    QVERIFY(w->currentFile().isEmpty());
  }

  // B7 and C4: the task combo asks first; a C-Human session fixes its task
  void theTaskAsksAndASessionFixesIt() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    auto* combo = w->tasks()->findChild<QComboBox*>();
    QVERIFY(combo);
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    ScriptedPrompt prompt;
    w->setUnsavedPrompt(prompt.prompt());
    const int sca = combo->findText("sca", Qt::MatchFixedString);
    QVERIFY(sca >= 0);
    combo->setCurrentIndex(sca);
    emit combo->activated(sca);  // as a user's choice in the combo
    QCOMPARE(prompt.asked.size(), 1);
    QCOMPARE(w->tasks()->taskId(), QString("AAC"));  // cancelled
    QCOMPARE(combo->currentText().toUpper(), QString("AAC"));
    prompt.choice = UnsavedChoice::Discard;
    w->sessions()->setDesigner("tester");
    w->sessions()->setRecordPath(dir.filePath("s.jsonl"));
    QVERIFY(w->sessions()->startSession());
    QVERIFY(!combo->isEnabled());
    QString error;
    QVERIFY(!w->loadTask("sca", &error));
    QVERIFY2(error.contains("session"), qPrintable(error));
    QCOMPARE(w->tasks()->taskId(), QString("AAC"));
    QVERIFY(w->sessions()->submit());
    QVERIFY(combo->isEnabled());
    QVERIFY(w->loadTask("sca"));
  }

  // B7: quitting during a C-Human session asks; Cancel keeps it running
  void quitDuringASessionAsks() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    w->sessions()->setDesigner("tester");
    w->sessions()->setRecordPath(dir.filePath("s.jsonl"));
    QVERIFY(w->sessions()->startSession());
    ScriptedPrompt prompt;
    w->setUnsavedPrompt(prompt.prompt());
    QVERIFY(!w->close());
    QCOMPARE(prompt.asked, QStringList({"Quit"}));
    QCOMPARE(w->sessions()->state(), SessionPanel::State::Running);
    prompt.choice = UnsavedChoice::Discard;  // quit, resume later
    QVERIFY(w->close());
    w.reset();
    // the clean quit left the session to be offered on the next start
    const auto left = Autosaver::orphans(dir.filePath("autosave"));
    QCOMPARE(left.size(), 1);
    QCOMPARE(left[0].session_record, QFileInfo(dir.filePath("s.jsonl")).absoluteFilePath());
  }

  // C4: the title names the file and marks unsaved edits
  void theTitleShowsTheFileAndTheModifiedMarker() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->windowTitle().startsWith("Untitled"));
    QVERIFY(!w->isWindowModified());
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    QVERIFY(w->isWindowModified());
    QVERIFY(w->saveFsmTo(dir.filePath("named.fsm")));
    QVERIFY(w->windowTitle().startsWith("named.fsm[*]"));  // Qt draws [*] as the marker
    QVERIFY(!w->isWindowModified());
    w->editor()->document()->undoStack()->undo();
    QVERIFY(w->isWindowModified());
  }

  // C4 and item 3: View toggles every dock and resets the layout; Help lists shortcuts and the version
  void viewAndHelpMenus() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QMenu* view = menu_named(*w, "View");
    QVERIFY(view);
    const auto docks = w->findChildren<QDockWidget*>();
    QVERIFY(docks.size() >= 6);  // task, test, design, session, protocol, controller (and any newer one)
    for (QDockWidget* d : docks) QVERIFY2(view->actions().contains(d->toggleViewAction()), qPrintable(d->windowTitle()));
    QDockWidget* test = w->findChild<QDockWidget*>("testDock");
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    test->toggleViewAction()->trigger();
    QVERIFY(!test->isVisible());
    w->resetLayout();
    QVERIFY(test->isVisible());
    QMenu* help = menu_named(*w, "Help");
    QVERIFY(help);
    QStringList names;
    for (const auto& [name, keys] : w->shortcutList()) names << name + " " + keys;
    QVERIFY2(names.filter("Save FSM").size() >= 1, qPrintable(names.join(", ")));
    QVERIFY2(names.filter("Undo").size() >= 1, qPrintable(names.join(", ")));
  }

  // item 3: the dock layout and the splitter come back on the next start
  void theLayoutIsRestored() {
    QTemporaryDir dir;
    QList<int> sizes;
    {
      auto w = baseline_window(dir.filePath("autosave"));
      QVERIFY(w);
      w->resize(1280, 800);
      w->show();
      QVERIFY(QTest::qWaitForWindowExposed(w.get()));
      w->findChild<QDockWidget*>("protocolDock")->hide();
      auto* split = w->findChild<QSplitter*>("editorArenaSplit");
      split->setSizes({300, 700});
      sizes = split->sizes();
      QVERIFY(w->close());
    }
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->restoreLayout());
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QVERIFY(!w->findChild<QDockWidget*>("protocolDock")->isVisible());
    QCOMPARE(w->findChild<QSplitter*>("editorArenaSplit")->sizes(), sizes);
  }

  // item 2: every edit is autosaved without blocking, and a clean save or close leaves nothing
  void editsAreAutosaved() {
    QTemporaryDir dir;
    auto w = baseline_window(dir.filePath("autosave"));
    QVERIFY(w);
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    w->autosaver()->flush();
    QFile saved(w->autosaver()->folder() + "/design.fsm");
    QVERIFY(saved.open(QIODevice::ReadOnly));
    views::FsmFileContent content;
    QString error;
    QVERIFY2(views::parse_fsm_file(saved.readAll(), "autosave", &content, &error), qPrintable(error));
    QCOMPARE(QString::fromStdString(write_fsm(content.fsm)), w->editor()->canonical());
    QVERIFY(w->editor()->document()->moveState(0, {40, 80}));  // a move is an edit too
    w->autosaver()->flush();
    saved.close();  // the autosave replaced the file: read the new one
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QVERIFY(views::parse_fsm_file(saved.readAll(), "autosave", &content, &error));
    QCOMPARE(content.positions[0], QPointF(40, 80));
    qInfo("autosave held the GUI thread at most %lld us per edit", static_cast<long long>(w->maxAutosaveMicros()));
    QVERIFY(w->saveFsmTo(dir.filePath("clean.fsm")));
    w->autosaver()->flush();
    QVERIFY(!QFileInfo::exists(w->autosaver()->folder() + "/design.fsm"));  // the file holds it now
  }

  // item 2: a studio killed with SIGKILL mid-edit and mid-session: its design and session come back
  void aKilledStudioIsRecovered() {
    QTemporaryDir dir;
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(kChildEnv, dir.path());
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {"childEditsThenWaits"});
    QByteArray out;
    while (!out.contains("ready ") || !out.endsWith('\n')) {
      QVERIFY2(child.waitForReadyRead(60000), child.readAllStandardError().constData());
      out += child.readAllStandardOutput();
    }
    child.kill();  // SIGKILL: no close event, no destructor
    QVERIFY(child.waitForFinished(10000));
    const QString edited = QString::fromUtf8(out.mid(out.indexOf("ready ") + 6)).trimmed();

    const auto orphans = Autosaver::orphans(dir.filePath("autosave"));
    QCOMPARE(orphans.size(), 1);
    MainWindow w(nullptr, dir.filePath("autosave"));
    QVERIFY(w.loadTask("sca"));
    QString error;
    QVERIFY2(w.resumeSessionRecord(orphans[0].session_record, &error), qPrintable(error));
    QCOMPARE(w.tasks()->taskId(), QString("AAC"));  // the session's task
    QCOMPARE(w.sessions()->state(), SessionPanel::State::Running);
    QVERIFY2(w.recoverDesign(orphans[0], &error), qPrintable(error));
    QCOMPARE(w.editor()->canonical(), edited);
    QVERIFY(w.editor()->isModified());  // recovered, not yet saved
    QVERIFY(w.sessions()->submit());
    auto summary = SessionRecord::read(orphans[0].session_record.toStdString());
    QVERIFY(summary.ok());
    QCOMPARE(summary->resumes, 1);
    QCOMPARE(QString::fromStdString(summary->submitted_fsm), edited);
  }

  // item 2: two crashed studios: one design comes back per start, the other waits; No discards,
  // an unreadable autosave is kept
  void crashedStudiosAreOfferedOneDesignPerStart() {
    QTemporaryDir dir;
    const QString root = dir.filePath("autosave");
    const Pfsm one = read_fsm("--nstates 1 --s0 0 --rwm0 50")->fsm;
    const Pfsm two = read_fsm("--nstates 1 --s0 1")->fsm;
    for (const Pfsm& fsm : {one, two}) {
      Autosaver crashed(root);
      crashed.save(views::fsm_file_json(fsm, {QPointF(0, 0)}), {});
      crashed.flush();
      crashed.keepFolder();  // as a studio that ended without its clean close
    }
    QCOMPARE(Autosaver::orphans(root).size(), 2);
    const QStringList expected = {QString::fromStdString(write_fsm(one)), QString::fromStdString(write_fsm(two))};
    QStringList recovered;
    for (int start = 0; start < 2; ++start) {
      auto w = baseline_window(root);
      QVERIFY(w);
      int asked = 0;
      w->setRecoveryQuestion([&](const QString&, const QString&) { return ++asked > 0; });
      QCOMPARE(w->offerRecovery(), 1);
      QCOMPARE(asked, 1);
      QVERIFY(w->editor()->isModified());
      recovered << w->editor()->canonical();
      QCOMPARE(Autosaver::orphans(root).size(), 1 - start);
    }
    std::sort(recovered.begin(), recovered.end());
    QStringList sorted = expected;
    std::sort(sorted.begin(), sorted.end());
    QCOMPARE(recovered, sorted);

    {
      Autosaver crashed(root);
      crashed.save("{ not json", {});
      crashed.flush();
      crashed.keepFolder();
    }
    {
      auto w = baseline_window(root);
      QVERIFY(w);
      w->setRecoveryQuestion([](const QString&, const QString&) { return true; });
      QCOMPARE(w->offerRecovery(), 0);
      QCOMPARE(Autosaver::orphans(root).size(), 1);  // kept: nothing was lost by a failed recovery
      w->setRecoveryQuestion([](const QString&, const QString&) { return false; });
      QCOMPARE(w->offerRecovery(), 0);
      QVERIFY(Autosaver::orphans(root).isEmpty());  // declined: removed
    }
  }

  // the child of aKilledStudioIsRecovered: edits, starts a session, says so, and waits to be killed
  void childEditsThenWaits() {
    const QString dir = qEnvironmentVariable(kChildEnv);
    if (dir.isEmpty()) QSKIP("runs as the child process of aKilledStudioIsRecovered");
    auto w = baseline_window(dir + "/autosave");
    QVERIFY(w);
    w->sessions()->setDesigner("tester");
    w->sessions()->setRecordPath(dir + "/session.jsonl");
    QVERIFY(w->sessions()->startSession());
    QVERIFY(w->editor()->document()->setBehaviour(1, 0));
    w->autosaver()->flush();
    std::printf("ready %s\n", qPrintable(w->editor()->canonical()));
    std::fflush(stdout);
    while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
