// The arena panel: a scrubbed tick is the one shown everywhere (arena, slider, time, F, the plot's
// cursor) with its real F; after a run at max with visualisation off, trails and the F plot hold
// every tick; the controls fit beside the editor at 1280×800; Space plays and pauses wherever the
// focus is but in a text field; the playback actions carry their shortcuts.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QAbstractSpinBox>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtTest>
#include <cmath>
#include <memory>

#include "app/arena_panel.h"
#include "app/main_window.h"
#include "core/fsm/reference_fsms.h"
#include "simulation/evaluation.h"
#include "tasks/task_catalog.h"
#include "views/arena_view.h"
#include "views/series_plot.h"

using namespace automode;
using namespace automode::studio;

namespace {
constexpr int kTimeoutMs = 60000;

std::shared_ptr<const World> world_of(const char* id) {
  auto task = find_task(id);
  return task ? std::make_shared<const World>(*task) : nullptr;
}

std::shared_ptr<const Design> fig2() {
  auto design = parse_design(kFig2Fsm);
  return design ? std::make_shared<const Design>(std::move(*design)) : nullptr;
}

/// F a headless run of the same seed has after each tick (index tick − 1)
std::vector<double> headless_f(const World& world, const Design& design, uint64_t seed) {
  std::vector<double> f;
  auto run = evaluate_run(world, design, seed, {}, [&](const Simulation& s) { f.push_back(s.objective_now().value); });
  return run ? f : std::vector<double>{};
}

template <class T>
T* child(QWidget& parent, const char* name) {
  return parent.findChild<T*>(QString::fromLatin1(name));
}

/// waits until the panel's frame timer has fired `frames` more times (the panel had its chances to redraw)
bool let_frames_pass(ArenaPanel& panel, int frames) {
  for (QTimer* t : panel.findChildren<QTimer*>()) {
    if (t->interval() != 16) continue;
    QSignalSpy ticks(t, &QTimer::timeout);
    return QTest::qWaitFor([&] { return ticks.count() >= frames; }, kTimeoutMs);
  }
  return false;
}

/// A panel on `task` with the Fig. 2 design, seed 3, in a shown window
struct Fixture {
  QWidget window;
  ArenaPanel* panel = new ArenaPanel;
  QLineEdit* text = new QLineEdit;  // a text field beside the panel, as the docks have
  std::shared_ptr<const World> world;
  std::shared_ptr<const Design> design = fig2();
  explicit Fixture(const char* task = "aac") : world(world_of(task)) {
    auto* layout = new QVBoxLayout(&window);
    layout->addWidget(panel);
    layout->addWidget(text);
    window.resize(900, 700);
    panel->setDesign(design, {"S0", "S1"});
    child<QSpinBox>(*panel, "seed")->setValue(3);
    panel->setWorld(world);
    window.show();
  }
  /// runs the live run to `tick` at 100× and pauses there or a little after
  bool playTo(int tick) {
    panel->speedChoice()->setCurrentIndex(9);  // 100×
    panel->playback()->play();
    const bool ok = QTest::qWaitFor([&] { return panel->playback()->tick() >= tick; }, kTimeoutMs);
    panel->playback()->pause();
    return ok;
  }
};
}  // namespace

class ArenaPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aScrubbedTickIsShownEverywhereAndStays() {  // B1
    Fixture f;
    QVERIFY(f.playTo(300));
    const int live = f.panel->playback()->tick();
    QSignalSpy shown(f.panel, &ArenaPanel::frameShown);
    f.panel->timeSlider()->setValue(100);  // what a drag of the handle does
    QVERIFY(let_frames_pass(*f.panel, 10));
    QCOMPARE(f.panel->playback()->tick(), live);  // the live run waits
    QCOMPARE(f.panel->timeSlider()->value(), 100);
    QCOMPARE(child<QLabel>(*f.panel, "time")->text(), QString("10.0 / 120 s"));
    QCOMPARE(f.panel->view()->snapshot()->tick, 100);
    QCOMPARE(f.panel->shownTick(), 100);
    QVERIFY(f.panel->plot()->cursorTime().has_value());
    QCOMPARE(*f.panel->plot()->cursorTime(), 10.0);
    QVERIFY(f.panel->plot()->cursorValue().has_value());  // F at the cursor: the tick's, not a neighbour's
    QCOMPARE(QString::number(*f.panel->plot()->cursorValue(), 'g', 6), child<QLabel>(*f.panel, "objective")->text());
    QCOMPARE(shown.count(), 1);
    QCOMPARE(shown.at(0).at(0).value<views::ArenaSnapshot>().tick, 100);
  }

  void aScrubbedTickShowsItsF_data() {  // B2
    QTest::addColumn<QString>("task");
    QTest::newRow("aac") << "aac";
    QTest::newRow("lcn (coverage)") << "lcn";
  }
  void aScrubbedTickShowsItsF() {
    QFETCH(QString, task);
    Fixture f(task.toLatin1().constData());
    const std::vector<double> headless = headless_f(*f.world, *f.design, 3);
    QVERIFY(!headless.empty());
    QVERIFY(f.playTo(400));
    for (int tick : {250, 37, 399}) {
      f.panel->timeSlider()->setValue(tick);
      QCOMPARE(f.panel->view()->snapshot()->objective, headless[tick - 1]);
      QCOMPARE(child<QLabel>(*f.panel, "objective")->text(), QString::number(headless[tick - 1], 'g', 6));
    }
  }

  void playAfterAScrubGoesBackToTheLiveTick() {  // B1: the run cannot rewind
    Fixture f;
    QVERIFY(f.playTo(200));
    const int live = f.panel->playback()->tick();
    f.panel->timeSlider()->setValue(50);
    QVERIFY(f.panel->scrubbed());
    f.panel->playPauseAction()->trigger();
    QVERIFY(!f.panel->scrubbed());
    QVERIFY(f.panel->shownTick() >= live);
    QVERIFY(QTest::qWaitFor([&] { return f.panel->shownTick() > live + 5; }, kTimeoutMs));
    QVERIFY(f.panel->timeSlider()->value() > live);
    f.panel->playback()->pause();
  }

  void stepWhileScrubbedWalksThroughTheRecording() {
    Fixture f;
    QVERIFY(f.playTo(100));
    const int live = f.panel->playback()->tick();
    f.panel->timeSlider()->setValue(10);
    child<QAbstractButton>(*f.panel, "step")->click();
    QCOMPARE(f.panel->shownTick(), 11);
    QCOMPARE(f.panel->timeSlider()->value(), 11);
    QCOMPARE(f.panel->playback()->tick(), live);  // nothing simulated
  }

  void theSliderCannotGoPastWhatWasSimulated() {
    Fixture f;
    QVERIFY(f.playTo(50));
    const int live = f.panel->playback()->tick();
    f.panel->timeSlider()->setValue(900);
    QCOMPARE(f.panel->timeSlider()->value(), live);
    QCOMPARE(f.panel->shownTick(), live);
  }

  void aRunAtMaxWithVisualisationOffEndsWithEveryTickDrawn() {  // B3
    Fixture f;
    f.panel->findChild<QAction*>("trails")->setChecked(true);
    child<QCheckBox>(*f.panel, "visualisation")->setChecked(false);
    f.panel->speedChoice()->setCurrentIndex(f.panel->speedChoice()->count() - 1);  // max
    QSignalSpy finished(f.panel, &ArenaPanel::runFinished);
    f.panel->playback()->play();
    QVERIFY(finished.wait(kTimeoutMs));
    const int ticks = f.panel->playback()->totalTicks();
    // every robot's trail has a point per tick, each where the robot was
    const auto& trails = f.panel->view()->trails();
    QCOMPARE(static_cast<int>(trails.size()), f.world->task.robot_count);
    for (const QPolygonF& t : trails) QCOMPARE(static_cast<int>(t.size()), ticks + 1);
    views::ArenaSnapshot mid;
    QVERIFY(f.panel->playback()->historySnapshot(600, mid));
    QCOMPARE(trails[4][600], QPointF(mid.robots[4].pose.x, mid.robots[4].pose.y));
    // the F plot: one F per pixel column or denser, each the F of its tick
    QTRY_VERIFY_WITH_TIMEOUT(!f.panel->plotRefilling(), kTimeoutMs);
    const std::vector<QPointF>& series = f.panel->plot()->series();
    const std::vector<double> headless = headless_f(*f.world, *f.design, 3);
    QVERIFY(static_cast<int>(series.size()) >= std::min(ticks, f.panel->plot()->width()) - 1);
    double widest = 0;
    for (size_t i = 1; i < series.size(); ++i) widest = std::max(widest, series[i].x() - series[i - 1].x());
    QVERIFY2(widest <= 120.0 / std::min(ticks, f.panel->plot()->width()) * 1.5 + 0.1, qPrintable(QString::number(widest)));
    QCOMPARE(series.back().x(), 120.0);
    for (const QPointF& p : series) {
      const int tick = static_cast<int>(std::lround(p.x() * 10));
      if (tick > 0) QCOMPARE(p.y(), headless[tick - 1]);
    }
  }

  void visualisationBackOnDrawsTheTicksThatWentBy() {  // B3, mid-run
    Fixture f;
    f.panel->findChild<QAction*>("trails")->setChecked(true);
    auto* vis = child<QCheckBox>(*f.panel, "visualisation");
    vis->setChecked(false);
    QVERIFY(f.playTo(500));
    vis->setChecked(true);
    QVERIFY(let_frames_pass(*f.panel, 3));  // paused: the next frame shows where the run stopped
    const int shown = f.panel->shownTick();
    QCOMPARE(shown, f.panel->playback()->tick());
    for (const QPolygonF& t : f.panel->view()->trails()) QCOMPARE(static_cast<int>(t.size()), shown + 1);
    QTRY_VERIFY_WITH_TIMEOUT(!f.panel->plotRefilling(), kTimeoutMs);
    const std::vector<QPointF>& series = f.panel->plot()->series();
    QVERIFY(series.size() > 100);
    QVERIFY(series.back().x() >= 49.9);
  }

  void everyControlFitsBesideTheEditorAt1280x800() {  // B4
    QTemporaryDir autosave;
    QSettings("AutoMoDe", "Studio").clear();
    MainWindow w(nullptr, autosave.path());
    QVERIFY(w.loadTask("aac"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCoreApplication::processEvents();
    QCOMPARE(w.size(), QSize(1280, 800));  // nothing's minimum size pushes the window wider or taller
    ArenaPanel* panel = w.arena();
    QVERIFY(panel->isVisible());
    QVERIFY(w.rect().contains(QRect(panel->mapTo(&w, QPoint(0, 0)), panel->size())));
    panel->playback()->play();  // the real-time factor shows while playing
    QVERIFY(QTest::qWaitFor([&] { return !child<QLabel>(*panel, "rtf")->text().isEmpty(); }, kTimeoutMs));
    panel->playback()->pause();
    QList<QWidget*> controls;
    for (QWidget* c : panel->findChildren<QWidget*>())
      if (c->isVisible() && (qobject_cast<QAbstractButton*>(c) || qobject_cast<QComboBox*>(c) ||
                             qobject_cast<QSpinBox*>(c) || qobject_cast<QSlider*>(c) || qobject_cast<QLabel*>(c) ||
                             c == panel->view() || c == panel->plot()))
        controls << c;
    QVERIFY(controls.size() >= 12);
    const QRect inside = panel->rect();
    for (QWidget* c : controls) {
      const QRect r(c->mapTo(panel, QPoint(0, 0)), c->size());
      QVERIFY2(inside.contains(r), qPrintable(c->objectName() + " leaves the panel"));
      // a control narrower than it asks for cuts its text (the stray "s" of "120 s")
      if (c != panel->view() && c != panel->plot() && !(qobject_cast<QLabel*>(c) && static_cast<QLabel*>(c)->wordWrap())) {
        QVERIFY2(c->width() >= c->minimumSizeHint().width() && c->width() >= c->sizeHint().width() - 1,
                 qPrintable(QString("%1 is %2 px wide, needs %3").arg(c->objectName()).arg(c->width()).arg(c->sizeHint().width())));
        QVERIFY2(c->height() >= c->minimumSizeHint().height(), qPrintable(c->objectName() + " is cut"));
      }
      for (QWidget* d : controls) {
        if (d == c || d->isAncestorOf(c) || c->isAncestorOf(d)) continue;
        const QRect s(d->mapTo(panel, QPoint(0, 0)), d->size());
        QVERIFY2(!r.intersects(s), qPrintable(c->objectName() + " overlaps " + d->objectName()));
      }
    }
    QVERIFY(panel->view()->width() >= 200 && panel->view()->height() >= 200);
    QVERIFY(panel->plot()->width() >= 140 && panel->plot()->height() >= 120);
  }

  void spacePlaysAndPausesWhereverTheFocusIs() {  // B5
    Fixture f;
    QApplication::setActiveWindow(&f.window);
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    auto* step = child<QAbstractButton>(*f.panel, "step");
    auto* vis = child<QCheckBox>(*f.panel, "visualisation");
    for (QWidget* focus : std::initializer_list<QWidget*>{step, vis, f.panel->timeSlider(), f.panel->speedChoice(),
                                                         f.panel->view()}) {
      focus->setFocus();
      QCOMPARE(QApplication::focusWidget(), focus);
      QTest::keyClick(focus, Qt::Key_Space);
      QVERIFY2(f.panel->playback()->playing(), qPrintable(focus->objectName()));
      QTest::keyClick(focus, Qt::Key_Space);
      QVERIFY2(!f.panel->playback()->playing(), qPrintable(focus->objectName()));
    }
    QVERIFY(vis->isChecked());  // the check box did not take the key
    // a text field types the space
    f.text->setFocus();
    QTest::keyClick(f.text, Qt::Key_Space);
    QVERIFY(!f.panel->playback()->playing());
    QCOMPARE(f.text->text(), QString(" "));
    auto* seed = child<QSpinBox>(*f.panel, "seed");
    seed->setFocus();
    QTest::keyClick(seed, Qt::Key_Space);
    QVERIFY(!f.panel->playback()->playing());
  }

  void spacePlaysFromAnyDockOfTheMainWindow() {  // B5, in the studio's own window
    QTemporaryDir autosave;
    QSettings("AutoMoDe", "Studio").clear();
    MainWindow w(nullptr, autosave.path());
    QVERIFY(w.loadTask("aac"));
    QVERIFY(w.loadDesign(QString::fromStdString(kFig2Fsm)));
    w.resize(1280, 800);
    w.show();
    QApplication::setActiveWindow(&w);
    QVERIFY(QTest::qWaitForWindowActive(&w));
    PlaybackController* playback = w.arena()->playback();
    int pressed = 0;
    for (QAbstractButton* b : w.findChildren<QAbstractButton*>()) {
      if (!b->isVisible() || !b->isEnabled() || w.arena()->isAncestorOf(b) || b->focusPolicy() == Qt::NoFocus) continue;
      b->setFocus();
      if (QApplication::focusWidget() != b) continue;
      QSignalSpy clicked(b, &QAbstractButton::clicked);
      QTest::keyClick(b, Qt::Key_Space);
      QVERIFY2(playback->playing(), qPrintable(b->text()));
      QTest::keyClick(b, Qt::Key_Space);
      QVERIFY2(!playback->playing(), qPrintable(b->text()));
      QCOMPARE(clicked.count(), 0);  // the button never took the key
      if (++pressed == 4) break;
    }
    QVERIFY(pressed >= 2);
    int typed = 0;
    for (QAbstractSpinBox* box : w.findChildren<QAbstractSpinBox*>()) {
      if (!box->isVisible() || !box->isEnabled()) continue;
      box->setFocus();
      QTest::keyClick(box, Qt::Key_Space);
      QVERIFY2(!playback->playing(), qPrintable(box->objectName()));
      ++typed;
    }
    QVERIFY(typed >= 1);
  }

  void thePlaybackActionsCarryTheirShortcuts() {  // B5
    Fixture f;
    QApplication::setActiveWindow(&f.window);
    QVERIFY(QTest::qWaitForWindowActive(&f.window));
    const QList<QAction*> actions = f.panel->playbackActions();
    QCOMPARE(actions.size(), 6);
    for (QAction* a : actions) {
      QVERIFY2(!a->shortcut().isEmpty(), qPrintable(a->text()));
      QVERIFY2(a->toolTip().contains(a->shortcut().toString(QKeySequence::NativeText)), qPrintable(a->toolTip()));
    }
    QVERIFY(child<QAbstractButton>(*f.panel, "play")->toolTip().contains("Space"));
    f.panel->view()->setFocus();
    QTest::keyClick(f.panel->view(), Qt::Key_Period);  // step
    QTRY_COMPARE_WITH_TIMEOUT(f.panel->shownTick(), 1, kTimeoutMs);
    const int speed = f.panel->speedChoice()->currentIndex();
    QTest::keyClick(f.panel->view(), Qt::Key_BracketRight);
    QCOMPARE(f.panel->speedChoice()->currentIndex(), speed + 1);
    QTest::keyClick(f.panel->view(), Qt::Key_BracketLeft);
    QTest::keyClick(f.panel->view(), Qt::Key_BracketLeft);
    QCOMPARE(f.panel->speedChoice()->currentIndex(), speed - 1);
    QTest::keyClick(f.panel->view(), Qt::Key_R, Qt::ControlModifier);  // reset
    QCOMPARE(f.panel->playback()->tick(), 0);
    QCOMPARE(f.panel->shownTick(), 0);
  }

  void frameShownCarriesEachNewTick() {
    Fixture f;
    QSignalSpy shown(f.panel, &ArenaPanel::frameShown);
    f.panel->playback()->stepOnce();
    QVERIFY(shown.wait(kTimeoutMs));
    QCOMPARE(shown.last().at(0).value<views::ArenaSnapshot>().tick, 1);
    QCOMPARE(static_cast<int>(shown.last().at(0).value<views::ArenaSnapshot>().robots.size()),
             f.world->task.robot_count);
    // at 1x (pictures glide between ticks) each tick is announced once and in order (a stalled GUI
    // thread, as on a loaded machine or under the sanitizers, may skip one: never repeat or go back)
    shown.clear();
    f.panel->playback()->play();
    QVERIFY(QTest::qWaitFor([&] { return shown.count() >= 6; }, kTimeoutMs));
    f.panel->playback()->pause();
    for (int i = 1; i < shown.count(); ++i)
      QVERIFY(shown.at(i).at(0).value<views::ArenaSnapshot>().tick >
              shown.at(i - 1).at(0).value<views::ArenaSnapshot>().tick);
  }
};

QTEST_MAIN(ArenaPanelTest)
#include "arena_panel_test.moc"
