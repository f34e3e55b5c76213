// Offscreen rendering: PNG and SVG files of the plots, written through a temporary file; the
// objective-over-time plot and its widget.
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "views/offscreen_render.h"
#include "views/series_plot.h"

using namespace automode::views;

class OffscreenRenderTest : public QObject {
  Q_OBJECT

 private slots:
  void pngHasTheRequestedSizeAndReplacesAtomically() {
    QTemporaryDir dir;
    const QString path = dir.filePath("plot.png");
    const std::vector<QPointF> series{{0, 0}, {10, 4}, {20, 9}, {30, 9}};
    auto paint = [&](QPainter& p, QRectF r) { paint_series_plot(p, r, series, {}); };
    QString error;
    QVERIFY2(render_png(path, QSize(320, 200), paint, &error), qPrintable(error));
    QVERIFY(!QFile::exists(path + ".tmp"));
    QImage img(path);
    QCOMPARE(img.size(), QSize(320, 200));
    // overwrite an existing file
    QVERIFY2(render_png(path, QSize(160, 100), paint, &error), qPrintable(error));
    QCOMPARE(QImage(path).size(), QSize(160, 100));
  }

  void svgIsWritten() {
    QTemporaryDir dir;
    const QString path = dir.filePath("plot.svg");
    QString error;
    QVERIFY2(render_svg(path, QSize(300, 200), [](QPainter& p, QRectF r) { p.fillRect(r.adjusted(10, 10, -10, -10), Qt::red); },
                        &error, "a plot"),
             qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray svg = f.readAll();
    QVERIFY(svg.contains("<svg"));
    QVERIFY(svg.contains("a plot"));
    QVERIFY(!QFile::exists(path + ".tmp"));
  }

  void badPathOrSizeFailsWithAMessage() {
    QString error;
    QVERIFY(!render_png("/nonexistent-dir/x.png", QSize(10, 10), {}, &error));
    QVERIFY(error.contains("/nonexistent-dir/x.png"));
    QVERIFY(!render_svg("/nonexistent-dir/x.svg", QSize(10, 10), {}, &error));
    QVERIFY(error.contains("x.svg"));
    QVERIFY(!render_png("/tmp/never.png", QSize(0, 10), {}, &error));
    QVERIFY(error.contains("size"));
  }

  void objectivePlotKeepsTheSeriesAndRestartsOnEarlierTime() {
    ObjectivePlot w;
    w.resize(300, 180);
    w.setDuration(120);
    QCOMPARE(w.options().duration_s, 120.0);
    w.append(0, 0);
    w.append(0.1, 1);
    w.append(0.2, 3);
    QCOMPARE(w.series().size(), size_t(3));
    w.append(0.0, 0);  // a new run
    QCOMPARE(w.series().size(), size_t(1));
    w.setSeries({{0, 1}, {60, 2}, {120, 5}});
    QCOMPARE(w.series().back(), QPointF(120, 5));
    const QImage img = w.grab().toImage();
    QCOMPARE(img.size(), QSize(300, 180) * w.devicePixelRatioF());
    // the line's colour appears
    const QColor line = w.options().colour;
    int hits = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) hits += QColor(img.pixel(x, y)) == line;
    QVERIFY(hits > 20);
    w.clear();
    QVERIFY(w.series().empty());
  }
};

QTEST_MAIN(OffscreenRenderTest)
#include "offscreen_render_test.moc"
