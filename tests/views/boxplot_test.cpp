// Box statistics against R's boxplot.stats (R 4, options(digits = 17)); the painter and widget.
#include <QImage>
#include <QtTest>
#include <cmath>

#include "views/boxplot.h"

using namespace automode::views;

namespace {

bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

void check(const BoxStats& s, std::array<double, 5> stats, double conf_lo, double conf_hi,
           std::vector<double> out, int n) {
  QCOMPARE(s.n, n);
  QCOMPARE(s.lower_whisker, stats[0]);
  QCOMPARE(s.lower_hinge, stats[1]);
  QCOMPARE(s.median, stats[2]);
  QCOMPARE(s.upper_hinge, stats[3]);
  QCOMPARE(s.upper_whisker, stats[4]);
  QVERIFY2(near(s.notch_low, conf_lo), qPrintable(QString::number(s.notch_low, 'g', 17)));
  QVERIFY2(near(s.notch_high, conf_hi), qPrintable(QString::number(s.notch_high, 'g', 17)));
  QCOMPARE(s.outliers, out);
}

}  // namespace

class BoxplotTest : public QObject {
  Q_OBJECT

 private slots:
  void tiesWithoutOutliers() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(3,1,4,1,5,9,2,6,5,3))'
    check(box_stats({3, 1, 4, 1, 5, 9, 2, 6, 5, 3}), {1.0, 2.0, 3.5, 5.0, 9.0}, 2.0010803890801885,
          4.9989196109198115, {}, 10);
  }

  void outliersOnBothSides() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(-20,1,2,3,4,5,6,7,8,9,40,41))'
    check(box_stats({-20, 1, 2, 3, 4, 5, 6, 7, 8, 9, 40, 41}), {1.0, 2.5, 5.5, 8.5, 9.0}, 2.7633597240411736,
          8.2366402759588269, {-20, 40, 41}, 12);
  }

  void zeroSpreadMakesEveryOtherValueAnOutlier() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(1,2,2,2,2,2,10))'
    check(box_stats({1, 2, 2, 2, 2, 2, 10}), {2, 2, 2, 2, 2}, 2, 2, {1, 10}, 7);
  }

  void singleValue() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(7))'
    check(box_stats({7}), {7, 7, 7, 7, 7}, 7, 7, {}, 1);
  }

  void evenCountAveragesTheHingeDepths() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(0.5,1.25,2,3.75,4,10,11.5,30))'
    check(box_stats({0.5, 1.25, 2, 3.75, 4, 10, 11.5, 30}), {0.5, 1.625, 3.875, 10.75, 11.5}, -1.2223560088785241,
          8.9723560088785241, {30}, 8);
  }

  void outliersKeepTheInputOrderAndTiesAtTheMedian() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(12.5,3,3,3,-1,8,3,27,3,0.25,3))'
    check(box_stats({12.5, 3, 3, 3, -1, 8, 3, 27, 3, 0.25, 3}), {0.25, 3.0, 3.0, 5.5, 8.0}, 1.8090301889178335,
          4.1909698110821667, {12.5, -1.0, 27.0}, 11);
  }

  void nanIsDroppedAsRDropsNa() {
    // Rscript -e 'options(digits=17); boxplot.stats(c(3,1,NA,4,1,5,9,2,6,5,3))' equals the first case
    check(box_stats({3, 1, NAN, 4, 1, 5, 9, 2, 6, 5, 3}), {1.0, 2.0, 3.5, 5.0, 9.0}, 2.0010803890801885,
          4.9989196109198115, {}, 10);
    const BoxStats empty = box_stats({});
    QCOMPARE(empty.n, 0);
    QVERIFY(std::isnan(empty.median));
  }

  void paintsWideAndNarrowBoxesSideBySide() {
    QImage img(400, 300, QImage::Format_ARGB32);
    img.fill(Qt::black);
    std::vector<BoxSeries> series{box_series("A", {1, 2, 3, 4, 5, 6, 7, 8, 9, 40}, BoxWidth::Wide, Qt::red),
                                  box_series("A", {2, 3, 4, 5, 6}, BoxWidth::Narrow, Qt::blue),
                                  box_series("B", {5, 5, 6, 7, 7, 8}, BoxWidth::Wide, Qt::red)};
    series[2].failures = 2;
    {
      QPainter p(&img);
      BoxplotOptions o;
      o.notches = false;
      paint_boxplots(p, QRectF(0, 0, 400, 300), series, o);
    }
    QCOMPARE(img.size(), QSize(400, 300));
    // the background is painted, and the boxes' fills appear: red-ish and blue-ish columns
    QCOMPARE(QColor(img.pixel(2, 2)), QColor(Qt::white));
    int red_cols = 0, blue_cols = 0, first_red = -1, first_blue = -1;
    for (int x = 0; x < img.width(); ++x) {
      bool red = false, blue = false;
      for (int y = 0; y < img.height(); ++y) {
        const QColor c(img.pixel(x, y));
        red = red || (c.red() > 200 && c.green() < 180 && c.blue() < 180);
        blue = blue || (c.blue() > 200 && c.red() < 120 && c.green() < 120);
      }
      if (red && first_red < 0) first_red = x;
      if (blue && first_blue < 0) first_blue = x;
      red_cols += red;
      blue_cols += blue;
    }
    QVERIFY(red_cols > 0 && blue_cols > 0);
    QVERIFY(first_blue > first_red);        // the narrow box is right of the wide one
    QVERIFY(blue_cols < red_cols / 2 + 4);  // narrow: half the width of one wide box, two wide boxes
  }

  // issue 11 B8: three runs of a score that cannot be below 0 gave a notch down to about −450 and an
  // axis to −500; the notch is cut at the whiskers, the axis stays on the data, and a note says so
  void aNotchBeyondTheDataIsCutAtTheWhiskersAndNamedUnderThePlot() {
    const BoxSeries s = box_series("few", {0, 5, 1000}, BoxWidth::Wide, Qt::red);
    QVERIFY(s.stats.notch_low < -400);  // R's notch, kept in the statistics
    const DrawnNotch n = drawn_notch(s.stats);
    QVERIFY(n.clipped);
    QCOMPARE(n.low, 0.0);
    QCOMPARE(n.high, s.stats.notch_high);  // the upper end lies within the data

    QImage img(400, 300, QImage::Format_ARGB32);
    img.fill(Qt::black);
    BoxplotLayout layout = [&] {
      QPainter p(&img);
      return paint_boxplots(p, QRectF(0, 0, 400, 300), {s});
    }();
    QVERIFY2(layout.frame.y().lo >= 0, qPrintable(QString::number(layout.frame.y().lo)));
    QCOMPARE(layout.notes.size(), qsizetype(1));
    QVERIFY(layout.notes[0].contains("cut at the whiskers") && layout.notes[0].contains("few"));
    // no fill below the lowest score
    const int zero_row = static_cast<int>(std::ceil(layout.frame.yToPixel(0)));
    int fill_rows = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QColor c(img.pixel(x, y));
        if (c.red() > 200 && c.green() < 200 && c.green() > 60 && c.blue() < 200 && std::abs(c.green() - c.blue()) < 20) {
          QVERIFY2(y <= zero_row + 1, qPrintable(QString("fill at row %1, the score 0 is at row %2").arg(y).arg(zero_row)));
          ++fill_rows;
        }
      }
    QVERIFY(fill_rows > 0);
  }

  void enoughRunsDrawRsNotchWithoutANote() {
    std::vector<double> v;
    for (int k = 0; k < 30; ++k) v.push_back(10 + (k * 7) % 13);
    const BoxSeries s = box_series("many", v);
    const DrawnNotch n = drawn_notch(s.stats);
    QVERIFY(!n.clipped && !n.beyond_hinges);
    QCOMPARE(n.low, s.stats.notch_low);
    QCOMPARE(n.high, s.stats.notch_high);
    QImage img(300, 200, QImage::Format_ARGB32);
    QPainter p(&img);
    QVERIFY(paint_boxplots(p, QRectF(0, 0, 300, 200), {s}).notes.isEmpty());
  }

  void aMinimisedTaskSaysLowerIsBetterOnTheAxis() {
    QImage img(300, 200, QImage::Format_ARGB32);
    QPainter p(&img);
    BoxplotOptions o;
    QCOMPARE(paint_boxplots(p, QRectF(0, 0, 300, 200), {box_series("d", {1, 2, 3})}, o).y_label, QString("F"));
    o.lower_is_better = true;
    QVERIFY(paint_boxplots(p, QRectF(0, 0, 300, 200), {box_series("d", {1, 2, 3})}, o).y_label.contains("lower is better"));
  }

  void pointsAreDrawnOverTheBox() {
    BoxSeries s = box_series("d", {1, 2, 3, 4, 5, 6});
    s.points = {1, 2, 3, 4, 5, 6};
    ScoreBoxplot w;
    w.resize(260, 200);
    BoxplotOptions o;
    o.lower_is_better = true;
    w.setOptions(o);
    w.setSeries({s});
    const QImage with_points = w.grab().toImage();
    s.points.clear();
    w.setSeries({s});
    const QImage without = w.grab().toImage();
    int dark_with = 0, dark_without = 0;
    for (int y = 0; y < with_points.height(); ++y)
      for (int x = 0; x < with_points.width(); ++x) {
        dark_with += qGray(with_points.pixel(x, y)) < 90;
        dark_without += qGray(without.pixel(x, y)) < 90;
      }
    QVERIFY2(dark_with > dark_without + 20, qPrintable(QString("%1 vs %2").arg(dark_with).arg(dark_without)));
  }

  void widgetShowsTheScores() {
    ScoreBoxplot w;
    w.resize(260, 200);
    w.setScores({1, 2, 3, 4, 5});
    QCOMPARE(w.series().size(), size_t(1));
    QCOMPARE(w.series()[0].stats.median, 3.0);
    const QImage img = w.grab().toImage();
    QCOMPARE(img.size(), QSize(260, 200) * w.devicePixelRatioF());
    int non_white = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) non_white += QColor(img.pixel(x, y)) != QColor(Qt::white);
    QVERIFY(non_white > 200);
  }
};

QTEST_MAIN(BoxplotTest)
#include "boxplot_test.moc"
