// The arena painter: image size, robots at their mapped positions in their state colours, no
// mirroring (+y up, +x right), the overlays.
#include <QImage>
#include <QtTest>
#include <cmath>
#include <memory>

#include "simulation/design.h"
#include "simulation/epuck_geometry.h"
#include "simulation/simulation.h"
#include "tasks/task_catalog.h"
#include "views/arena_painter.h"
#include "views/state_colours.h"

using namespace automode;
using namespace automode::views;

namespace {

// robots 0–3 at the four compass points, the others on a grid around the centre
std::vector<Pose> known_poses() {
  std::vector<Pose> p{{0, 0.9, 0}, {0, -0.9, 0}, {0.9, 0, std::numbers::pi / 2}, {-0.9, 0, 1.0}};
  for (int i = 0; i < 16; ++i) p.push_back({-0.45 + 0.3 * (i % 4), -0.45 + 0.3 * (i / 4), 0});
  return p;
}

int count_colour(const QImage& img, QColor c, double* mean_x = nullptr, double* mean_y = nullptr) {
  int n = 0;
  double sx = 0, sy = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (QColor(img.pixel(x, y)) == c) ++n, sx += x, sy += y;
  if (mean_x) *mean_x = n ? sx / n : -1;
  if (mean_y) *mean_y = n ? sy / n : -1;
  return n;
}

}  // namespace

class ArenaPainterTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    auto task = find_task("aac");
    QVERIFY2(task.ok(), task.ok() ? "" : task.error().message.c_str());
    world_ = std::make_shared<World>(*task);
    auto design = parse_design("--nstates 1 --s0 0 --rwm0 5");
    QVERIFY2(design.ok(), design.ok() ? "" : design.error().message.c_str());
    design_ = std::make_unique<Design>(std::move(*design));
    SimulationOptions options;
    options.initial_poses = known_poses();
    auto sim = Simulation::create(*world_, *design_, 7, options);
    QVERIFY2(sim.ok(), sim.ok() ? "" : sim.error().message.c_str());
    sim_ = std::move(*sim);
  }

  void paintsAnImageOfTheRequestedSize() {
    QImage img(640, 480, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    const ArenaTransform t(QRectF(0, 0, 640, 480), world_half_extent(*world_));
    const ArenaSnapshot s = take_snapshot(*sim_, world_->task.tick_s);
    ArenaOverlays o;
    o.region = false;  // the target disc's tint would cover the black patch
    {
      QPainter p(&img);
      paint_arena(p, t, world_.get(), &s, o);
    }
    QCOMPARE(img.size(), QSize(640, 480));
    // every pixel painted, and more than a flat fill: floor grey, black and white patches
    QCOMPARE(count_colour(img, Qt::transparent), 0);
    QVERIFY(count_colour(img, QColor(127, 127, 127)) > 1000);  // floor base 127/255
    QVERIFY(count_colour(img, QColor(0, 0, 0)) > 500);         // AAC's black disc
    QVERIFY(count_colour(img, QColor(255, 255, 255)) > 500);   // and its white disc
  }

  void robotPixelHasItsStateColour() {
    QImage img(600, 600, QImage::Format_ARGB32);
    const ArenaTransform t(QRectF(0, 0, 600, 600), world_half_extent(*world_));
    ArenaSnapshot s = take_snapshot(*sim_, world_->task.tick_s);
    QCOMPARE(s.robots.size(), size_t(20));
    QCOMPARE(s.robots[2].pose, (Pose{0.9, 0, std::numbers::pi / 2}));
    QCOMPARE(s.robots[2].state, 0);
    s.robots[3].state = 5;  // another state, painted in its own colour
    {
      QPainter p(&img);
      paint_arena(p, t, world_.get(), &s, ArenaOverlays{});
    }
    // half a radius behind the centre: inside the disc, off the heading line
    for (int i : {2, 3}) {
      const Pose& pose = s.robots[static_cast<size_t>(i)].pose;
      const double back = 0.5 * epuck::kRadius;
      const QPointF px = t.toPixel({pose.x - back * std::cos(pose.theta), pose.y - back * std::sin(pose.theta)});
      QCOMPARE(QColor(img.pixel(px.toPoint())), state_colour(s.robots[static_cast<size_t>(i)].state));
    }
  }

  void notMirrored() {
    QImage img(500, 500, QImage::Format_ARGB32);
    const ArenaTransform t(QRectF(0, 0, 500, 500), world_half_extent(*world_));
    ArenaSnapshot s = take_snapshot(*sim_, world_->task.tick_s);
    // robot 0 at +y, 1 at −y, 2 at +x, 3 at −x, each in a colour of its own
    s.robots[0].state = 1;
    s.robots[1].state = 2;
    s.robots[2].state = 3;
    s.robots[3].state = 4;
    ArenaOverlays o;
    o.region = false;  // translucent regions could blend into a state colour
    {
      QPainter p(&img);
      paint_arena(p, t, world_.get(), &s, o);
    }
    double x_up, y_up, x_down, y_down, x_east, y_east, x_west, y_west;
    QVERIFY(count_colour(img, state_colour(1), &x_up, &y_up) > 20);
    QVERIFY(count_colour(img, state_colour(2), &x_down, &y_down) > 20);
    QVERIFY(count_colour(img, state_colour(3), &x_east, &y_east) > 20);
    QVERIFY(count_colour(img, state_colour(4), &x_west, &y_west) > 20);
    QVERIFY(y_up < 250 && y_down > 250);   // +y is painted above −y
    QVERIFY(x_east > 250 && x_west < 250);  // +x to the right
    QVERIFY(std::abs(x_up - 250) < 10 && std::abs(y_east - 250) < 10);
  }

  void overlaysAddRaysLinksAndTrails() {
    const ArenaTransform t(QRectF(0, 0, 400, 400), world_half_extent(*world_));
    ArenaSnapshot s = take_snapshot(*sim_, world_->task.tick_s);
    s.robots[4].proximity.fill(1.0);
    s.robots[4].links = {{5}, {19}};
    std::vector<QPolygonF> trails(20);
    trails[0] << QPointF(0, 0.9) << QPointF(0.5, 0.5) << QPointF(0.8, -0.3);
    auto render = [&](ArenaOverlays o) {
      QImage img(400, 400, QImage::Format_ARGB32);
      QPainter p(&img);
      paint_arena(p, t, world_.get(), &s, o, trails);
      return img;
    };
    ArenaOverlays none;
    none.region = false;
    const QImage base = render(none);
    for (int k = 0; k < 3; ++k) {
      ArenaOverlays o = none;
      (k == 0 ? o.proximity_rays : k == 1 ? o.rab_links : o.trails) = true;
      QVERIFY2(render(o) != base, k == 0 ? "rays" : k == 1 ? "links" : "trails");
    }
    ArenaOverlays regions = none;
    regions.region = true;
    QVERIFY(render(regions) != base);  // AAC's target disc
  }

  void snapshotCopiesTheRun() {
    const ArenaSnapshot s0 = take_snapshot(*sim_, 0.1);
    QCOMPARE(s0.tick, 0);
    QCOMPARE(s0.total_ticks, 1200);
    QCOMPARE(s0.seed, uint64_t(7));
    QVERIFY(sim_->step());
    QVERIFY(sim_->step());
    const ArenaSnapshot s = take_snapshot(*sim_, 0.1);
    QCOMPARE(s.tick, 2);
    QCOMPARE(s.time_s, 0.2);
    QCOMPARE(s.objective, sim_->objective_now().value);
    for (size_t i = 0; i < s.robots.size(); ++i) {
      QCOMPARE(s.robots[i].pose, sim_->poses()[i]);
      for (const RabLink& l : s.robots[i].links) QVERIFY(l.sender >= 0 && l.sender < 20 && l.sender != int(i));
    }
  }

 private:
  std::shared_ptr<World> world_;
  std::unique_ptr<Design> design_;
  std::unique_ptr<Simulation> sim_;
};

QTEST_MAIN(ArenaPainterTest)
#include "arena_painter_test.moc"
