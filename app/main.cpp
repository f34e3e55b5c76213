// automode-studio: the Qt studio. With no arguments it opens AAC with the paper's Fig. 2 design,
// ready to play (the main job on a machine with a display).
#include <QApplication>
#include <QCommandLineParser>
#include <QScreen>
#include <QTimer>
#include <cstdio>

#include "app/main_window.h"
#include "app/playback_benchmark.h"
#include "app/screenshot_tour.h"
#include "core/fsm/reference_fsms.h"
#include "core/version.h"
#include "views/fsm_editor.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("AutoMoDe Studio");
  QApplication::setOrganizationName("AutoMoDe");
  QApplication::setApplicationVersion(automode::kAutomodeVersion);

  QCommandLineParser cli;
  cli.setApplicationDescription("AutoMoDe Studio: design control software for robot swarms.");
  cli.addHelpOption();
  cli.addVersionOption();
  QCommandLineOption task({"t", "task"}, "Task: a built-in id or a task file (default aac).", "task", "aac");
  QCommandLineOption fsm("fsm", "FSM string to load (default: the paper's Fig. 2 design).", "string");
  QCommandLineOption open("open", "An .fsm file to open.", "file");
  QCommandLineOption controller("controller",
                                "A U-Human controller project directory or library (.so) to build, load and play.",
                                "path");
  QCommandLineOption shots("screenshots", "Save a screenshot of each main view into DIR, then quit.", "dir");
  QCommandLineOption bench("bench-playback", "Measure playback at max speed against headless runs, then quit.");
  cli.addOptions({task, fsm, open, controller, shots, bench});
  cli.process(app);

  automode::studio::MainWindow window;
  QString error;
  if (!window.loadTask(cli.value(task), &error)) {
    std::fprintf(stderr, "automode-studio: %s\n", qPrintable(error));
    return 2;
  }
  if (cli.isSet(controller)) {
    if (!window.loadController(cli.value(controller), &error)) {
      std::fprintf(stderr, "automode-studio: --controller: %s\n", qPrintable(error));
      return 2;
    }
  } else if (cli.isSet(open)) {
    if (!window.editor()->openFile(cli.value(open), &error)) {
      std::fprintf(stderr, "automode-studio: %s\n", qPrintable(error));
      return 2;
    }
  } else if (!window.loadDesign(cli.isSet(fsm) ? cli.value(fsm) : QString::fromStdString(automode::kFig2Fsm), &error)) {
    std::fprintf(stderr, "automode-studio: --fsm: %s\n", qPrintable(error));
    return 2;
  } else {
    window.markDesignUnmodified();  // the design the studio opened on is nothing to save yet
  }
  if (cli.isSet(bench)) return automode::studio::run_playback_benchmark(window);
  if (cli.isSet(shots)) {  // the whole screen, as a user on it sees the window; nothing offered back
    if (window.screen()) window.resize(window.screen()->availableGeometry().size());
    window.show();
    automode::studio::start_screenshot_tour(window, cli.value(shots));
    return app.exec();
  }
  window.restoreLayout();
  window.show();
  // after a crash: the autosaved design and a C-Human session left running, offered back
  QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  return app.exec();
}
