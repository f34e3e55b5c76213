#include "app/screenshot_tour.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QListWidget>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <functional>
#include <memory>

#include "app/arena_panel.h"
#include "app/controller_panel.h"
#include "app/design_panel.h"
#include "app/design_runner.h"
#include "app/main_window.h"
#include "app/protocol_panel.h"
#include "app/session_panel.h"
#include "app/study_job_runner.h"
#include "app/tour_study.h"
#include "app/task_panel.h"
#include "app/test_panel.h"
#include "views/arena_view.h"
#include "views/fsm_editor.h"
#include "views/fsm_problems.h"
#include "views/fsm_text_pane.h"

namespace automode::studio {

namespace {

/// The tour as a list of steps; each step returns true when it is done and the next may start.
class Tour : public QObject {
 public:
  Tour(MainWindow& window, const QString& dir) : window_(window), dir_(dir) {
    QDir().mkpath(dir_);
    steps_ = {
        [this] { return save(&window_, "studio.png"); },
        [this] {
          ArenaPanel* arena = window_.arena();
          arena->view()->setOverlays({false, true, true, true});
          arena->speedChoice()->setCurrentIndex(6);  // 10x
          arena->playback()->play();
          return true;
        },
        [this] { return window_.arena()->playback()->tick() >= 400; },
        [this] {
          window_.arena()->playback()->pause();
          QApplication::processEvents();
          return save(window_.arena(), "arena.png") && save(&window_, "studio-playing.png");
        },
        [this] { return save(window_.editor(), "editor.png"); },
        [this] { return save(window_.tasks(), "task.png"); },
        [this] {
          // the live link: a robot clicked, its state ringed in the graph, the Robot dock
          window_.arena()->view()->setSelectedRobot(3);
          raise("robotDock");
          return true;
        },
        [this] { return save(&window_, "robot-inspector.png"); },
        [this] {
          // every overlay on, then a scrub back to tick 150 (the F of that tick, no sensor overlays)
          window_.arena()->view()->setOverlays({true, true, true, true});
          QApplication::processEvents();
          save(window_.arena(), "overlays.png");
          window_.arena()->timeSlider()->setValue(150);
          return true;
        },
        [this] { return window_.arena()->shownTick() == 150; },
        [this] {
          QApplication::processEvents();
          window_.arena()->view()->setSelectedRobot(-1);
          return save(&window_, "scrubbed.png");
        },
        [this] {
          // a typed string with values out of their ranges: every problem listed at once
          window_.editor()->textPane()->editor()->setPlainText(
              "--nstates 2 --s0 4 --att0 7 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1.5 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 3");
          return true;
        },
        [this] { return !window_.editor()->problems()->problems().empty(); },
        [this] {
          QApplication::processEvents();
          const bool ok = save(window_.editor(), "problems.png");
          // back to the design the tour plays (the document never took the refused string)
          window_.editor()->textPane()->editor()->setPlainText(window_.editor()->canonical());
          window_.editor()->textPane()->applyNow();
          window_.arena()->view()->setOverlays({false, true, true, true});
          return ok;
        },
        [this] {
          raise("testDock");
          window_.tests()->setSeedCount(10);
          return window_.tests()->run();
        },
        [this] { return !window_.tests()->running(); },
        [this] { return save(&window_, "test.png"); },
        [this] {
          raise("designDock");
          DesignPanel* d = window_.designs();
          d->setMethod("chocolate");
          d->setBudget(5000);
          d->setOutputDirectory(scratch_.filePath("design"));
          connect(&d->runner(), &DesignRunner::progress, this, [this](const DesignProgress& p) {
            has_best_ = has_best_ || (p.has_best && p.iteration >= 3);  // a few races on the plot
          });
          return d->start();
        },
        [this] { return has_best_; },  // the first race is over: a best so far to show
        [this] {
          bool ok = save(&window_, "design.png");
          window_.designs()->cancel();
          return ok;
        },
        [this] { return !window_.designs()->running(); },
        [this] {
          raise("sessionDock");
          SessionPanel* s = window_.sessions();
          s->setDesigner("tour");
          s->setRecordPath(scratch_.filePath("session.jsonl"));
          return s->startSession();
        },
        [this] { return save(&window_, "session.png"); },
        [this] {
          raise("protocolDock");
          // a fresh clone has no finished study: the tour runs a small one from the window, through
          // the engine of `automode study run`, and shows it analysed
          ProtocolPanel* p = window_.protocol();
          QString error;
          const QString file = write_tour_study(scratch_.path(), QStringLiteral("resources"), &error);
          study_clock_.start();
          connect(p, &ProtocolPanel::studyEnded, this, [this](bool complete) {
            study_done_ = true;
            std::printf("screenshots: the tour's study took %.1f s (%s)\n", static_cast<double>(study_clock_.elapsed()) / 1000.0,
                        complete ? "complete" : "incomplete");
            if (!complete) failed_ = true;
          });
          connect(&p->studyRunner(), &StudyJobRunner::progress, this, [this](const StudyJobProgress& g) {
            designs_started_ = designs_started_ || (g.phase == "design" && g.done >= 2 && g.has_design);
          });
          if (file.isEmpty() || !p->openStudy(file, &error) || !p->runStudy(scratch_.filePath("tour-study"), &error)) {
            std::fprintf(stderr, "screenshots: the tour's study: %s\n", qPrintable(error));
            failed_ = true;
            study_done_ = true;
          }
          return true;
        },
        [this] { return designs_started_ || study_done_; },
        [this] { return save(&window_, "protocol-running.png"); },
        [this] { return study_done_; },
        [this] {
          // the report's first boxplot panel beside the tables
          QListWidget* plots = window_.protocol()->plotList();
          const auto found = plots->findItems("boxplots-", Qt::MatchStartsWith);
          if (!found.isEmpty()) plots->setCurrentItem(found.front());
          QApplication::processEvents();
          return save(&window_, "protocol.png");
        },
        [this] {
          // the U-Human loop on the example controller, built in a scratch copy
          raise("controllerDock");
          const QString from = "resources/controllers/obstacle-avoidance", to = scratch_.filePath("obstacle-avoidance");
          QDir().mkpath(to);
          for (const QString& f : QDir(from).entryList(QDir::Files)) QFile::copy(from + "/" + f, to + "/" + f);
          window_.loadTask("sca");
          connect(window_.controllers(), &ControllerPanel::buildFinished, this, [this](bool ok) {
            built_ = true;
            built_ok_ = ok;
          });
          window_.controllers()->setProject(to);
          if (!window_.controllers()->build()) built_ = true;
          return true;
        },
        [this] { return built_ && (!built_ok_ || window_.arena()->playback()->tick() >= 300); },
        [this] {
          window_.arena()->playback()->pause();
          QApplication::processEvents();
          return save(&window_, "controller.png");
        },
    };
    connect(&timer_, &QTimer::timeout, this, &Tour::tick);
    timer_.start(100);
  }

 private:
  void tick() {
    if (next_ >= steps_.size()) {
      timer_.stop();
      std::printf("screenshots: %d saved in %s\n", saved_, qPrintable(dir_));
      QApplication::exit(failed_ ? 1 : 0);
      return;
    }
    if (steps_[next_]()) ++next_;
  }
  bool save(QWidget* w, const QString& name) {
    const QString path = QDir(dir_).filePath(name);
    if (!w->grab().save(path)) {
      std::fprintf(stderr, "screenshots: cannot write %s\n", qPrintable(path));
      failed_ = true;
    } else {
      ++saved_;
    }
    return true;
  }
  void raise(const char* dock) {
    if (auto* d = window_.findChild<QDockWidget*>(dock)) d->raise();
    QApplication::processEvents();
  }

  MainWindow& window_;
  QString dir_;
  QTemporaryDir scratch_;
  std::vector<std::function<bool()>> steps_;
  size_t next_ = 0;
  bool has_best_ = false;
  bool designs_started_ = false, study_done_ = false;  // the protocol part's study
  QElapsedTimer study_clock_;
  bool built_ = false, built_ok_ = false;
  int saved_ = 0;
  bool failed_ = false;
  QTimer timer_;
};

}  // namespace

void start_screenshot_tour(MainWindow& window, const QString& dir) { new Tour(window, dir); }

}  // namespace automode::studio
