// ArenaTransform: world metres ↔ pixels, seen from above without mirroring, zoom and pan.
#include <QtTest>

#include "views/arena_transform.h"

using automode::views::ArenaTransform;

class ArenaTransformTest : public QObject {
  Q_OBJECT

 private slots:
  void fitsTheWorldSquareIntoTheShorterSide() {
    const ArenaTransform t(QRectF(0, 0, 800, 400), 1.25);
    QCOMPARE(t.scale(), 400 / 2.5);
    QCOMPARE(t.toPixel({0, 0}), QPointF(400, 200));
    // the square's top and bottom edges touch the viewport's
    QCOMPARE(t.toPixel({0, 1.25}).y(), 0.0);
    QCOMPARE(t.toPixel({0, -1.25}).y(), 400.0);
  }

  void plusXIsRightAndPlusYIsUp() {
    const ArenaTransform t(QRectF(0, 0, 500, 500), 1.0);
    QVERIFY(t.toPixel({0.5, 0}).x() > t.toPixel({0, 0}).x());
    QVERIFY(t.toPixel({0, 0.5}).y() < t.toPixel({0, 0}).y());  // screen y grows downwards
    QCOMPARE(t.toPixel({0.5, 0.5}), QPointF(375, 125));
  }

  void roundTripsWithZoomAndPan() {
    ArenaTransform t(QRectF(10, 20, 640, 480), 1.3);
    t.setZoom(2.7);
    t.setPan({-35, 12.5});
    for (const QPointF w : {QPointF(0, 0), QPointF(1.2, -0.7), QPointF(-0.33, 0.91)}) {
      const QPointF back = t.toWorld(t.toPixel(w));
      QVERIFY(std::abs(back.x() - w.x()) < 1e-12);
      QVERIFY(std::abs(back.y() - w.y()) < 1e-12);
    }
    // the QTransform form is the same mapping
    const QPointF w(0.4, -0.2);
    const QPointF a = t.toQTransform().map(w), b = t.toPixel(w);
    QVERIFY(std::abs(a.x() - b.x()) < 1e-9 && std::abs(a.y() - b.y()) < 1e-9);
  }

  void zoomAroundAPointKeepsItFixed() {
    ArenaTransform t(QRectF(0, 0, 600, 400), 1.3);
    const QPointF cursor(123, 321);
    const QPointF world = t.toWorld(cursor);
    t.zoomAround(cursor, 1.8);
    QCOMPARE(t.zoom(), 1.8);
    QVERIFY(std::abs(t.toPixel(world).x() - cursor.x()) < 1e-9);
    QVERIFY(std::abs(t.toPixel(world).y() - cursor.y()) < 1e-9);
    t.zoomAround({500, 50}, 0.5);
    const QPointF w2 = t.toWorld({500, 50});
    t.zoomAround({500, 50}, 3);
    QVERIFY(std::abs(t.toPixel(w2).x() - 500) < 1e-9 && std::abs(t.toPixel(w2).y() - 50) < 1e-9);
  }

  void zoomIsClampedAndResetRestores() {
    ArenaTransform t(QRectF(0, 0, 300, 300), 1.0);
    const ArenaTransform fresh = t;
    t.zoomAround({10, 10}, 1e9);
    QCOMPARE(t.zoom(), ArenaTransform::kMaxZoom);
    t.setZoom(1e-9);
    QCOMPARE(t.zoom(), ArenaTransform::kMinZoom);
    t.zoomAround({10, 10}, -2);  // ignored
    QCOMPARE(t.zoom(), ArenaTransform::kMinZoom);
    const QPointF before = t.pan();
    t.panBy({5, -7});
    QCOMPARE(t.pan(), before + QPointF(5, -7));
    t.reset();
    QVERIFY(t == fresh);
  }

  void panShiftsEveryPointByThePixels() {
    ArenaTransform t(QRectF(0, 0, 300, 300), 1.0);
    const QPointF before = t.toPixel({0.2, 0.3});
    t.panBy({40, -25});
    QCOMPARE(t.toPixel({0.2, 0.3}), before + QPointF(40, -25));
  }
};

QTEST_MAIN(ArenaTransformTest)
#include "arena_transform_test.moc"
