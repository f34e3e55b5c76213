// The studio's U-Human loop (issue 6): the Controller dock builds a controller project with CMake,
// hands its library to the arena, and a controller that crashes stops its run, not the studio.
#include "app/controller_panel.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/arena_panel.h"
#include "app/main_window.h"
#include "app/playback_controller.h"
#include "core/fsm/reference_fsms.h"

using namespace automode::studio;

namespace {

// a project as a user writes it: the SDK header from this tree, one class
void write_project(const QString& dir, const QByteArray& step_body) {
  QFile cmake(dir + "/CMakeLists.txt");
  QVERIFY(cmake.open(QIODevice::WriteOnly));
  cmake.write("cmake_minimum_required(VERSION 3.16)\nproject(Probe LANGUAGES CXX)\nset(CMAKE_CXX_STANDARD 17)\n"
              "add_library(Probe MODULE Probe.cpp)\n"
              "target_include_directories(Probe PRIVATE \"" AUTOMODE_SOURCE_DIR "/core/sdk\")\n"
              "set_target_properties(Probe PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})\n");
  QFile source(dir + "/Probe.cpp");
  QVERIFY(source.open(QIODevice::WriteOnly));
  source.write("#include <automode/controller.h>\nusing namespace automode::sdk;\n"
               "class Probe : public Controller {\n public:\n  Wheels step(const Inputs&, Random&) override { " +
               step_body + " }\n};\nAUTOMODE_CONTROLLER(Probe)\n");
}

constexpr int kBuildTimeoutMs = 240000;  // a CMake configure and one compile on a loaded 2-core machine

}  // namespace

class ControllerPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void buildsTheProjectThenHandsItsLibraryToTheArena() {
    QTemporaryDir dir;
    write_project(dir.path(), "return {0.1, 0.1};");
    ControllerPanel panel;
    panel.setProject(dir.path());
    QVERIFY(panel.library().isEmpty());
    QSignalSpy built(&panel, &ControllerPanel::buildFinished);
    QSignalSpy requested(&panel, &ControllerPanel::designRequested);
    QVERIFY(panel.build());
    QVERIFY(built.wait(kBuildTimeoutMs));
    QCOMPARE(built.first().first().toBool(), true);
    QCOMPARE(requested.count(), 1);
    const QString lib = dir.path() + "/build/libProbe.so";
    QVERIFY(QFile::exists(lib));
    QCOMPARE(requested.first().first().toString(), "controller:" + lib);
    QVERIFY(panel.log().filter("built libProbe.so").size() == 1);
    // the build is in the project's log.jsonl, as run.sh writes it
    QFile log(dir.path() + "/log.jsonl");
    QVERIFY(log.open(QIODevice::ReadOnly));
    const QJsonObject event = QJsonDocument::fromJson(log.readLine()).object();
    QCOMPARE(event.value("event").toString(), QString("build"));
    QCOMPARE(event.value("ok").toBool(), true);
    // the project's own library stands for the project, so Build & play can rebuild it
    ControllerPanel other;
    other.setProject(lib);
    QCOMPARE(other.project(), dir.path());
    QCOMPARE(other.library(), lib);
  }

  void aBrokenBuildIsReportedAndNothingIsPlayed() {
    QTemporaryDir dir;
    write_project(dir.path(), "return {0.1, 0.1}  // missing semicolon");
    ControllerPanel panel;
    panel.setProject(dir.path());
    QSignalSpy built(&panel, &ControllerPanel::buildFinished);
    QSignalSpy requested(&panel, &ControllerPanel::designRequested);
    QVERIFY(panel.build());
    QVERIFY(built.wait(kBuildTimeoutMs));
    QCOMPARE(built.first().first().toBool(), false);
    QCOMPARE(requested.count(), 0);
    QVERIFY(!panel.log().filter("build failed").isEmpty());
  }

  void aDirectoryWithoutAProjectIsRefused() {
    QTemporaryDir dir;
    ControllerPanel panel;
    panel.setProject(dir.path());
    QVERIFY(!panel.build());
    QVERIFY(panel.log().last().contains("no CMakeLists.txt"));
  }

  void aCrashingControllerStopsItsRunAndTheStudioGoesOn() {
    MainWindow window;
    QVERIFY(window.loadTask("aac"));
    QString error;
    QVERIFY2(window.loadDesign("controller:" AUTOMODE_LIB_DIR "/libcontroller_crash.so", &error), qPrintable(error));
    PlaybackController* playback = window.arena()->playback();
    QSignalSpy failed(window.arena(), &ArenaPanel::runFailed);
    playback->setSpeed(PlaybackController::kMaxSpeed);
    playback->play();
    QVERIFY(failed.wait(60000));
    const QString message = failed.first().first().toString();
    QVERIFY2(message.startsWith("seed 1: controller "), qPrintable(message));
    QVERIFY2(message.contains("while computing tick 5"), qPrintable(message));
    QVERIFY(playback->finished());
    QVERIFY(!window.controllers()->log().filter("run stopped").isEmpty());
    // the same window plays an FSM to its end afterwards
    QVERIFY(window.loadDesign(QString::fromStdString(automode::kFig2Fsm)));
    QSignalSpy finished(playback, &PlaybackController::runFinished);
    playback->setSpeed(PlaybackController::kMaxSpeed);
    playback->play();
    QVERIFY(finished.wait(60000));
    QVERIFY(playback->failure().isEmpty());
  }
};

QTEST_MAIN(ControllerPanelTest)
#include "controller_panel_test.moc"
