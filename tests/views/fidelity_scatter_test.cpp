// The fidelity scatter: a pair with equal medians sits on the identity line, one range serves both
// axes, pairs outside the tolerance band get the second colour, and the SVG names both axes.
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "experiments/analysis/fidelity_analysis.h"
#include "views/fidelity_scatter.h"
#include "views/offscreen_render.h"

using namespace automode;
using namespace automode::views;

namespace {

FidelityAnalysis sample() {
  // medians here/there: 100/100 (on the identity), 50/200 (far below), 300/280 (within 15 %);
  // the other task's pair must not be drawn
  return analyze_fidelity({{"AAC", "EQ", "", {100, 100, 100}, {100, 100, 100}},
                           {"AAC", "LOW", "", {200, 200, 200}, {50, 50, 50}},
                           {"AAC", "NEAR", "", {280, 280, 280}, {300, 300, 300}},
                           {"SCA", "X", "", {1}, {2}}},
                          0.15);
}

bool orange(const QColor& c) { return c.red() > 180 && c.green() > 60 && c.green() < 140 && c.blue() < 60; }

}  // namespace

class FidelityScatterTest : public QObject {
  Q_OBJECT

 private slots:
  void pointsOnOneRangeWithTheIdentityDiagonal() {
    QImage img(fidelity_scatter_size(), QImage::Format_ARGB32);
    img.fill(Qt::black);
    FidelityScatterLayout layout;
    {
      QPainter p(&img);
      layout = paint_fidelity_scatter(p, QRectF(QPointF(0, 0), QSizeF(img.size())), sample(), "AAC");
    }
    QCOMPARE(QColor(img.pixel(2, 2)), QColor(Qt::white));
    QCOMPARE(layout.points.size(), size_t(3));
    QVERIFY(layout.axis.lo <= 0 && layout.axis.hi >= 300);
    for (const QPointF& q : layout.points) QVERIFY(layout.plot.contains(q));
    // equal medians: on the identity line (zero cross product with its direction)
    const QPointF eq = layout.points[0], d = layout.identity_to - layout.identity_from, e = eq - layout.identity_from;
    const double off = (d.x() * e.y() - d.y() * e.x()) / std::hypot(d.x(), d.y());
    QVERIFY2(std::abs(off) < 0.5, qPrintable(QString::number(off)));
    QVERIFY(layout.identity_from.x() < layout.identity_to.x() && layout.identity_from.y() > layout.identity_to.y());
    // the pair far below: right of the equal one, below the diagonal, in the outside colour
    const QPointF low = layout.points[1];
    QVERIFY(low.x() > eq.x() && low.y() > eq.y());
    QVERIFY(orange(QColor(img.pixel(low.toPoint()))));
    QVERIFY(!orange(QColor(img.pixel(layout.points[2].toPoint()))));
  }

  void svgNamesTheAxesAndTheReference() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.svg"));
    FidelityScatterOptions o;
    o.reference_label = QStringLiteral("ARGoS");
    o.lower_is_better = true;
    const FidelityAnalysis a = sample();
    QString error;
    QVERIFY2(render_svg(path, fidelity_scatter_size(),
                        [&](QPainter& p, QRectF area) { paint_fidelity_scatter(p, area, a, "AAC", o); }, &error),
             qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(f.readAll());
    QVERIFY(svg.contains(QStringLiteral("median in ARGoS (lower is better)")));
    QVERIFY(svg.contains(QStringLiteral("median here")));
    QVERIFY(svg.contains(QStringLiteral("AAC \u2014 3 pairs")));
    QVERIFY(svg.contains(QStringLiteral("LOW")));    // outside: labelled
    QVERIFY(!svg.contains(QStringLiteral("NEAR")));  // within: not
  }
};

QTEST_MAIN(FidelityScatterTest)
#include "fidelity_scatter_test.moc"
