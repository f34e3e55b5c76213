#include "app/playback_benchmark.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QPainter>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <sys/resource.h>

#include "app/arena_panel.h"
#include "app/main_window.h"
#include "app/task_panel.h"
#include "simulation/evaluation.h"
#include "views/arena_view.h"
#include "views/series_plot.h"
#include "views/fsm_canvas.h"
#include "views/fsm_editor.h"

namespace automode::studio {

namespace {

/// Runs the event loop for `ms` of wall time (the benchmark, not a test).
/// CPU time of the calling thread so far, in ms
double thread_cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

/// plays `seed` at max on `playback` until its last tick; wall ms until the event loop returned
double play_to_end(PlaybackController& playback, const std::shared_ptr<const World>& world,
                   const std::shared_ptr<const Design>& design, uint64_t seed) {
  if (!playback.load(world, design, seed)) return -1;
  const auto start = std::chrono::steady_clock::now();
  {  // the event loop sleeps until the run's end arrives, as the studio's does
    QEventLoop loop;
    QObject::connect(&playback, &PlaybackController::runFinished, &loop, &QEventLoop::quit);
    playback.play();
    loop.exec();
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void run_event_loop_for(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace

int run_playback_benchmark(MainWindow& window, int runs) {
  window.show();
  auto world = window.tasks()->world();
  auto parsed = parse_design(window.currentDesign().toStdString());
  if (!world || !parsed) {
    std::fprintf(stderr, "bench-playback: no task or design loaded\n");
    return 2;
  }
  auto design = std::make_shared<const Design>(std::move(*parsed));
  std::printf("task %s, %d robots, %.0f s per run, design %s\n", world->task.id.c_str(), world->task.robot_count,
              world->task.duration_s, qPrintable(window.currentDesign().left(60)));

  // headless and studio runs alternate seed by seed, so a change in the machine's load hits both alike
  ArenaPanel* arena = window.arena();
  PlaybackController* playback = arena->playback();
  arena->speedChoice()->setCurrentIndex(arena->speedChoice()->count() - 1);  // max
  playback->setVisualisation(false);
  // a controller of its own, seen by no view: what the run thread costs without the window
  PlaybackController bare;
  bare.setSpeed(PlaybackController::kMaxSpeed);
  bare.setVisualisation(false);
  double headless_ms = 0, gui_ms = 0, gui_sim_ms = 0, gui_thread_ms = 0, bare_ms = 0;
  int mismatches = 0;
  for (int k = 1; k <= runs; ++k) {
    // the order alternates seed by seed too: the run right after another kind of run is slower
    // (caches, the scheduler), and that must hit each kind alike
    Expected<EvaluationResult> r = Error{"not run"};
    auto headless = [&] {
      r = evaluate_run(*world, *design, static_cast<uint64_t>(k));
      if (r) headless_ms += r->cpu_ms;
      return r.ok();
    };
    auto bare_run = [&] {
      if (play_to_end(bare, world, design, static_cast<uint64_t>(k)) < 0) return false;
      bare_ms += 1000 * bare.lastPlaySeconds();
      return true;
    };
    auto studio = [&] {  // the arena panel's own controller, its frame timer and event loop running
      const double gui_cpu_before = thread_cpu_ms();
      const double wall = play_to_end(*playback, world, design, static_cast<uint64_t>(k));
      if (wall < 0) return false;
      gui_thread_ms += thread_cpu_ms() - gui_cpu_before;
      gui_ms += wall;
      gui_sim_ms += 1000 * playback->lastPlaySeconds();
      return true;
    };
    const bool ok = k % 2 ? headless() && bare_run() && studio() : studio() && bare_run() && headless();
    if (!ok) return 2;
    if (playback->finalScore() != r->score || bare.finalScore() != r->score) ++mismatches;
  }
  const double headless_per = headless_ms / runs, gui_per = gui_ms / runs;
  const double seconds = world->task.duration_s;
  std::printf("headless:            %.2f ms per evaluation, real-time factor %.0f\n", headless_per,
              seconds * 1000 / headless_per);
  std::printf("studio, max, vis off: %.2f ms per evaluation, real-time factor %.0f (%.1f %% of headless)\n", gui_per,
              seconds * 1000 / gui_per, 100 * headless_per / gui_per);
  const double sim_per = gui_sim_ms / runs;
  std::printf("studio, max, vis off, play to last tick: %.2f ms per evaluation (%.1f %% of headless); the rest is the\n"
              "  end of the run on the GUI thread (final plot, status, session record) before the event loop returns\n",
              sim_per, 100 * headless_per / sim_per);
  std::printf("studio, GUI thread CPU during each of those runs (load, frames, end of run): %.2f ms\n",
              gui_thread_ms / runs);
  std::printf("a bare PlaybackController (no view), max, play to last tick: %.2f ms per evaluation (%.1f %% of headless)\n",
              bare_ms / runs, 100 * headless_per / (bare_ms / runs));
  std::printf("scores equal to headless: %d of %d\n", runs - mismatches, runs);

  // after a run at max with visualisation off: the F plot recomputed from the history (one F per pixel column)
  {
    if (play_to_end(*playback, world, design, 1) < 0) return 2;
    QElapsedTimer refill;
    refill.start();
    while (arena->plotRefilling()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    std::printf("F plot recomputed after the run (%d px wide): %lld ms on the GUI thread, in slices\n",
                arena->plot()->width(), static_cast<long long>(refill.elapsed()));
  }

  // 1x with visualisation: snapshots shown per second of wall time
  playback->setVisualisation(true);
  arena->speedChoice()->setCurrentIndex(3);  // 1x
  if (!playback->load(world, design, 1)) return 2;
  auto* view = arena->view();
  const long frames_before = arena->framesShown();
  QElapsedTimer wall;
  wall.start();
  playback->play();
  run_event_loop_for(5000);
  const double fps = (arena->framesShown() - frames_before) * 1000.0 / wall.elapsed();
  playback->pause();
  std::printf("1x, visualisation on: %.1f frames shown per second, real-time factor %.2f\n", fps,
              playback->measuredRealTimeFactor());

  // the same with the live link at work: the PFSM's counts and flashes repainted (as above), a
  // robot selected in the Robot dock and followed (the world layer redrawn for every frame)
  views::FsmCanvas* canvas = window.editor()->canvas();
  if (!playback->load(world, design, 1)) return 2;
  view->setSelectedRobot(0);
  view->setFollowSelected(true);
  const long linked_before = arena->framesShown();
  QElapsedTimer linked_wall;
  linked_wall.start();
  playback->play();
  run_event_loop_for(5000);
  const double linked_fps = (arena->framesShown() - linked_before) * 1000.0 / linked_wall.elapsed();
  playback->pause();
  std::printf("1x, live PFSM counts on, robot 1 selected and followed: %.1f frames shown per second\n", linked_fps);
  view->setFollowSelected(false);
  view->setSelectedRobot(-1);
  {  // one paint of the PFSM graph with the live overlay (counts and halos as the run left them)
    QImage graph(canvas->viewport()->size(), QImage::Format_ARGB32_Premultiplied);
    QElapsedTimer graph_clock;
    graph_clock.start();
    const int graph_paints = 200;
    for (int i = 0; i < graph_paints; ++i) {
      QPainter p(&graph);
      canvas->viewport()->render(&p);
    }
    std::printf("PFSM graph paint with the live overlay (%dx%d): %.2f ms\n", canvas->viewport()->width(),
                canvas->viewport()->height(), graph_clock.nsecsElapsed() / 1e6 / graph_paints);
  }

  // one paint of the arena with 20 robots, trails and rays on, into an image of the view's size
  view->setOverlays({true, true, true, true});
  QImage image(view->size(), QImage::Format_ARGB32_Premultiplied);
  const int paints = 200;
  QElapsedTimer paint_clock;
  paint_clock.start();
  for (int i = 0; i < paints; ++i) {
    QPainter p(&image);
    view->render(&p);
  }
  std::printf("arena paint (%dx%d, all overlays): %.2f ms\n", view->width(), view->height(),
              paint_clock.nsecsElapsed() / 1e6 / paints);
  return mismatches == 0 ? 0 : 1;
}

}  // namespace automode::studio
