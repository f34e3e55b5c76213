// The study report's painters and files (protocol-and-analysis.md §5.2–5.3): expected-rank rows
// ordered by R̄ with bars R̄ ± CD̄/2, the per-task boxes (wide = pseudo-reality, narrow = simulation,
// failures counted), and the report directory with its CSV tables and self-contained HTML.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "views/expected_rank_plot.h"
#include "views/offscreen_render.h"
#include "views/study_boxplots.h"
#include "views/study_report.h"

using namespace automode;
using namespace automode::views;

namespace {

// two tasks × 3 runs × 2 methods in pseudo-reality and simulation; B fails twice on t2 in pseudo-reality
const char* const kRuns =
    "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version\n"
    "1,t1,pseudo-reality,A,0,1,5,-5,,a,v1\n2,t1,pseudo-reality,B,0,1,3,-3,,b,v1\n"
    "3,t1,pseudo-reality,A,1,2,4,-4,,a,v1\n4,t1,pseudo-reality,B,1,2,4.5,-4.5,,b,v1\n"
    "5,t1,pseudo-reality,A,2,3,6,-6,,a,v1\n6,t1,pseudo-reality,B,2,3,2,-2,,b,v1\n"
    "7,t2,pseudo-reality,A,0,4,1,-1,,a,v1\n8,t2,pseudo-reality,B,0,4,0,inf,major_failure,b,v1\n"
    "9,t2,pseudo-reality,A,1,5,2,-2,,a,v1\n10,t2,pseudo-reality,B,1,5,0,inf,major_failure,b,v1\n"
    "11,t2,pseudo-reality,A,2,6,1.5,-1.5,,a,v1\n12,t2,pseudo-reality,B,2,6,3,-3,,b,v1\n"
    "13,t1,simulation,A,0,1,6,-6,,a,v1\n14,t1,simulation,B,0,1,5,-5,,b,v1\n"
    "15,t1,simulation,A,1,2,7,-7,,a,v1\n16,t1,simulation,B,1,2,4,-4,,b,v1\n"
    "17,t2,simulation,A,0,4,2,-2,,a,v1\n18,t2,simulation,B,0,4,1,-1,,b,v1\n";

StudyAnalysis fixture(bool within = false) {
  auto runs = parse_study_runs(kRuns, "runs.csv");
  AnalysisOptions o;
  o.rank_within_task = within;
  auto a = analyze_study(std::move(*runs), o);
  return std::move(*a);
}

bool is_bar_blue(QRgb c) { return std::abs(qRed(c) - 0) < 40 && std::abs(qGreen(c) - 114) < 40 && std::abs(qBlue(c) - 178) < 40; }

// leftmost and rightmost bar-coloured pixel in rows [y0, y1)
std::pair<int, int> blue_extent(const QImage& img, int y0, int y1) {
  int lo = img.width(), hi = -1;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width(); ++x)
      if (is_bar_blue(img.pixel(x, y))) lo = std::min(lo, x), hi = std::max(hi, x);
  return {lo, hi};
}

QString read(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

}  // namespace

class StudyReportTest : public QObject {
  Q_OBJECT

 private slots:
  void rowsAreOrderedByExpectedRankWithBarsOfCdBar() {
    ExpectedRankPlot p;
    p.title = "env";
    p.methods = {"worse", "better"};
    p.expected_ranks = {1.8, 1.2};
    p.cd_expected_rank = 0.4;
    p.k = 2;
    p.b = 10;
    p.statistic = 3.6;
    p.p_value = 0.0578;
    const QSize size = expected_rank_plot_size(p);
    QImage img(size, QImage::Format_ARGB32);
    img.fill(Qt::white);
    {
      QPainter painter(&img);
      paint_expected_ranks(painter, QRectF(QPointF(0, 0), QSizeF(size)), p);
    }
    // find the two rows' bars: scan for rows that hold blue
    std::vector<int> rows;  // first pixel row of each run of rows holding blue
    int last = -10;
    for (int y = 0; y < img.height(); ++y) {
      bool any = false;
      for (int x = 0; x < img.width() && !any; ++x) any = is_bar_blue(img.pixel(x, y));
      if (!any) continue;
      if (y > last + 1) rows.push_back(y);
      last = y;
    }
    QCOMPARE(static_cast<int>(rows.size()), 2);
    const auto top = blue_extent(img, rows[0], rows[0] + 12), bottom = blue_extent(img, rows[1], rows[1] + 12);
    // the better method (R̄ 1.2) is the top row and lies to the left
    QVERIFY((top.first + top.second) / 2 < (bottom.first + bottom.second) / 2);
    // both bars span CD̄: equal widths; the two bars overlap only if the gap is below CD̄ (0.6 > 0.4: they do not)
    QVERIFY(std::abs((top.second - top.first) - (bottom.second - bottom.first)) <= 2);
    QVERIFY(top.second < bottom.first);
    QCOMPARE(expected_rank_caption(p), QStringLiteral("T = 3.6, df = 1, p = 0.0578, CD\u0304 = 0.4 (b = 10, k = 2, \u03b1 = 0.05)"));
  }

  void captionWhenUndefined() {
    ExpectedRankPlot p;
    p.methods = {"A"};
    p.expected_ranks = {1};
    p.cd_expected_rank = NAN;
    p.k = 1;
    p.b = 1;
    p.statistic = NAN;
    p.p_value = NAN;
    QCOMPARE(expected_rank_caption(p), QStringLiteral("T undefined, df = 0, p = NA, CD\u0304 = NA (b = 1, k = 1, \u03b1 = 0.05)"));
    QImage img(expected_rank_plot_size(p), QImage::Format_ARGB32);
    QPainter painter(&img);
    paint_expected_ranks(painter, QRectF(img.rect()), p);  // no bars, no crash
  }

  void expectedRankPlotFromTheAnalysis() {
    const StudyAnalysis a = fixture();
    const ExpectedRankPlot p = expected_rank_plot(a.rankings[0], a.alpha);
    QCOMPARE(p.title, QStringLiteral("pseudo-reality"));
    QCOMPARE(p.methods, (std::vector<QString>{"A", "B"}));
    QCOMPARE(p.b, 6);
    QCOMPARE(p.k, 2);
    QCOMPARE(p.expected_ranks, a.rankings[0].expected_ranks);
  }

  void taskBoxesWideForPseudoRealityNarrowForSimulation() {
    const StudyAnalysis a = fixture();
    const std::vector<BoxSeries> s = task_box_series(a, "t2");
    QCOMPARE(static_cast<int>(s.size()), 4);
    QCOMPARE(s[0].label, QStringLiteral("A"));
    QCOMPARE(s[0].width, BoxWidth::Wide);
    QCOMPARE(s[1].label, QStringLiteral("A"));
    QCOMPARE(s[1].width, BoxWidth::Narrow);
    QCOMPARE(s[2].label, QStringLiteral("B"));
    QCOMPARE(s[2].width, BoxWidth::Wide);
    // B's two major failures are out of its box and counted
    QCOMPARE(s[2].failures, 2);
    QCOMPARE(s[2].stats.n, 1);
    QCOMPARE(s[2].stats.median, 3.0);
    QCOMPARE(s[3].failures, 0);
    QVERIFY(s[0].colour == s[1].colour && s[0].colour != s[2].colour);
    QCOMPARE(task_box_legend(a, "t2"), QStringLiteral("wide: pseudo-reality \u00b7 narrow: simulation"));
    // F, not cost, on the axis: A's pseudo-reality box in t1 has median 5
    QCOMPARE(task_box_series(a, "t1")[0].stats.median, 5.0);
  }

  void boxplotPanelPaintsFailureMarks() {
    const StudyAnalysis a = fixture();
    const QSize size = task_boxplot_size(a, "t2");
    QImage img(size, QImage::Format_ARGB32);
    img.fill(Qt::white);
    {
      QPainter painter(&img);
      paint_task_boxplots(painter, QRectF(img.rect()), a, "t2");
    }
    int red = 0;  // the X marks and the legend are drawn in (200, 20, 20)
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const QRgb c = img.pixel(x, y);
        red += qRed(c) > 150 && qGreen(c) < 80 && qBlue(c) < 80;
      }
    QVERIFY(red > 20);
  }

  // issue 11 B8: with three runs a notch reaches beyond the data; the report's boxes cut it at the
  // whiskers as the Test dock does, the axis does not follow it, and the plot and the table say so
  void studyBoxesCutANotchBeyondTheDataAndSaySo() {
    const StudyAnalysis a = fixture();
    const BoxSummary* b = a.box("pseudo-reality", "t1", "B");  // 3, 4.5, 2: R's notch 1.86 – 4.14
    QVERIFY(b && b->stats.notch_low < b->stats.lower_whisker);
    QImage img(task_boxplot_size(a, "t1"), QImage::Format_ARGB32);
    BoxplotLayout layout = [&] {
      QPainter painter(&img);
      return paint_task_boxplots(painter, QRectF(img.rect()), a, "t1");
    }();
    QVERIFY2(layout.frame.y().lo > b->stats.notch_low, qPrintable(QString::number(layout.frame.y().lo)));
    // B's notch is cut; A's (4, 5, 6: 4.09 – 5.91) passes its hinges but stays within the data
    QCOMPARE(layout.notes.size(), qsizetype(2));
    QVERIFY2(layout.notes[0].contains("cut at the whiskers") && layout.notes[0].contains("B"), qPrintable(layout.notes[0]));
    QVERIFY2(layout.notes[1].contains("beyond the hinges") && layout.notes[1].contains("A"), qPrintable(layout.notes[1]));
    QVERIFY(!layout.y_label.contains("lower is better"));  // the fixture's costs are −F: maximised
    const std::string html = study_report_html(a, {}, {}, "");
    QVERIFY(html.find("(drawn 2 &ndash; 4.14, cut at the whiskers)") != std::string::npos);
  }

  void reportDirectory() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const StudyAnalysis a = fixture(true);
    StudyInfo info;
    info.found = true;
    info.name = "demo <study>";
    info.seed = "2015";
    const std::string dir = QDir(tmp.path()).filePath("report").toStdString();
    auto written = write_study_report(a, info, dir, "/some/DIR");
    if (qEnvironmentVariableIsSet("STUDY_REPORT_KEEP")) write_study_report(a, info, qgetenv("STUDY_REPORT_KEEP").toStdString());
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().message.c_str());
    const QStringList expected = {"ranks.csv", "friedman.csv", "summary.csv", "runs-ranked.csv", "ranks-within-task.csv",
                                  "friedman-within-task.csv", "expected-ranks-pseudo-reality.svg",
                                  "expected-ranks-pseudo-reality.png", "expected-ranks-simulation.svg",
                                  "expected-ranks-pseudo-reality-within-task.svg", "boxplots-t1.svg", "boxplots-t1.png",
                                  "boxplots-t2.svg", "boxplots-t2.png", "report.html"};
    const QDir d(QString::fromStdString(dir));
    for (const QString& f : expected) QVERIFY2(d.exists(f), qPrintable(f));
    // nothing half-written left behind
    QCOMPARE(d.entryList({"*.tmp", "*.new", ".*~"}, QDir::Files | QDir::Hidden).size(), 0);
    QCOMPARE(read(d.filePath("ranks.csv")), QString::fromStdString(ranks_csv(a)));
    QCOMPARE(read(d.filePath("friedman-within-task.csv")), QString::fromStdString(friedman_csv(a, true)));
    QCOMPARE(read(d.filePath("runs-ranked.csv")), QString::fromStdString(ranked_runs_csv(a)));
    QVERIFY(QImage(d.filePath("boxplots-t2.png")).width() > 100);

    const QString html = read(d.filePath("report.html"));
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    QCOMPARE(html.count("<svg"), 6);  // 2 environments × (paired, within task) expected-rank plots, 2 panels, all inline
    QVERIFY(!html.contains("<?xml"));
    QVERIFY(html.contains("demo &lt;study&gt;"));
    QVERIFY(html.contains("<td>2015</td>"));
    QVERIFY(html.contains("<td>v1</td>"));
    QVERIFY(html.contains("/some/DIR"));
    // the dropped block: simulation t1/2 and t2/1, t2/2 have no simulation runs at all (not blocks there)
    QVERIFY(html.contains("None: every (task, run index) block was complete."));
    // ids of different inline SVGs cannot collide
    QVERIFY(!html.contains("id=\"clip"));
  }

  void reportNamesTheDroppedBlocksAndUnwritableDirectories() {
    auto runs = parse_study_runs("order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version\n"
                                 "1,t,simulation,A,0,1,1,-1,,a,v\n2,t,simulation,B,0,1,2,-2,,b,v\n"
                                 "3,t,simulation,A,1,2,1,-1,,a,v\n",
                                 "r");
    const StudyAnalysis a = std::move(*analyze_study(std::move(*runs)));
    const std::string html = study_report_html(a, {}, {}, "");
    QVERIFY(html.find("<tr><td>simulation</td><td>t</td><td>1</td><td>B</td></tr>") != std::string::npos);
    QVERIFY(html.find("(no study.json)") != std::string::npos);
    auto bad = write_study_report(a, {}, "/proc/no-such-dir/report");
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().message.find("/proc/no-such-dir/report") != std::string::npos);
    QCOMPARE(report_file_part("tasks/a b.json"), std::string("tasks_a_b.json"));
    QCOMPARE(report_file_part(".."), std::string("_"));
  }
};

QTEST_MAIN(StudyReportTest)
#include "study_report_test.moc"
