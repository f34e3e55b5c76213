// The test panel: Run fills one row per seed with the runner's scores, mean and median; a
// double-click on a row asks for that seed's replay; results name their design, task and seeds and
// turn stale when either changes; the history compares ticked tests side by side.
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "app/test_panel.h"
#include "tasks/task_catalog.h"
#include "views/boxplot.h"

using namespace automode;
using namespace automode::studio;

namespace {
const QString kFsm = "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.5 --s1 1";
const QString kOther = "--nstates 1 --s0 1";
}

class TestPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void runFillsTheTableAndDoubleClickAsksForAReplay() {
    auto task = find_task("smoke");
    QVERIFY(task.ok());
    TestPanel panel;
    auto* run = panel.findChild<QPushButton*>("run");
    QVERIFY(run);
    QVERIFY(!run->isEnabled());  // no task, no design
    QVERIFY(!panel.run());
    panel.setWorld(std::make_shared<const World>(*task));
    panel.setDesign(kFsm);
    QVERIFY(run->isEnabled());
    panel.setSeedCount(3);
    panel.setFirstSeed(5);
    panel.setJobs(2);
    panel.show();

    QSignalSpy finished(&panel, &TestPanel::testFinished);
    run->click();
    QVERIFY(panel.running());
    QVERIFY(!run->isEnabled());
    QVERIFY(finished.wait(60000));
    QVERIFY(!panel.running());
    const auto r = finished.at(0).at(0).value<SeedTestResult>();
    QCOMPARE(r.seeds, (std::vector<quint64>{5, 6, 7}));
    QVERIFY(r.failures.empty());

    auto* table = panel.findChild<QTableWidget*>("scores");
    QCOMPARE(table->rowCount(), 3);
    for (int row = 0; row < 3; ++row) {
      QCOMPARE(table->item(row, 0)->text(), QString::number(5 + row));
      QCOMPARE(table->item(row, 1)->text(), QString::number(r.scores[row], 'g', 6));
    }
    QVERIFY(panel.findChild<QLabel*>("mean")->text().contains(QString::number(r.mean, 'g', 6)));
    QVERIFY(panel.findChild<QLabel*>("median")->text().contains(QString::number(r.median, 'g', 6)));
    auto* box = panel.findChild<views::ScoreBoxplot*>("boxplot");
    QCOMPARE(box->series().size(), size_t(1));
    QCOMPARE(box->series()[0].stats.n, 3);

    QSignalSpy replay(&panel, &TestPanel::replayRequested);
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const QRect cell = table->visualItemRect(table->item(1, 0));
    // an item view reports a double click only on the cell it saw pressed
    QTest::mousePress(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(replay.count(), 1);
    QCOMPARE(replay.at(0).at(0).toULongLong(), quint64(6));

    // a new task keeps the scores but marks them stale
    QVERIFY(!panel.shownResultStale());
    panel.setWorld(std::make_shared<const World>(*task));
    QCOMPARE(table->rowCount(), 3);
  }

  // issue 11 B9: after another design is loaded the dock showed the old design's scores, unlabelled
  void resultsNameTheirDesignTaskAndSeedsAndTurnStaleWhenTheDesignChanges() {
    auto task = find_task("smoke");
    TestPanel panel;
    panel.setWorld(std::make_shared<const World>(*task));
    panel.setDesign(kFsm);
    panel.setDesignName("first.fsm");
    panel.setSeedCount(2);
    panel.setFirstSeed(3);
    panel.setJobs(2);
    panel.show();
    QSignalSpy finished(&panel, &TestPanel::testFinished);
    QVERIFY(panel.run());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.at(0).at(0).value<SeedTestResult>().design_name, QString("first.fsm"));
    auto* title = panel.findChild<QLabel*>("resultTitle");
    auto* stale = panel.findChild<QLabel*>("stale");
    QVERIFY(title && stale);
    const QString label = title->text();
    QVERIFY2(label.contains("first.fsm") && label.contains("smoke") && label.contains("seeds 3–4"), qPrintable(label));
    QVERIFY(stale->isHidden());

    // another design in the editor: the shown scores are stale, and say so
    panel.setDesign(kOther);
    panel.setDesignName("second.fsm");
    QVERIFY(panel.shownResultStale());
    QVERIFY(!stale->isHidden());
    QVERIFY2(stale->text().contains("Stale") && stale->text().contains("design"), qPrintable(stale->text()));
    QVERIFY(title->text().contains("first.fsm"));  // still the design they belong to
    // a stale seed is not replayed with the other design
    QSignalSpy replay(&panel, &TestPanel::replayRequested);
    auto* table = panel.findChild<QTableWidget*>("scores");
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const QRect cell = table->visualItemRect(table->item(0, 0));
    QTest::mousePress(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(replay.count(), 0);

    // the first design back: current again
    panel.setDesign(kFsm);
    QVERIFY(!panel.shownResultStale());
    QVERIFY(stale->isHidden());
    // another task: stale, naming both tasks
    TaskDefinition other = *task;
    other.id = "smoke-b";
    panel.setWorld(std::make_shared<const World>(other));
    QVERIFY(!stale->isHidden());
    QVERIFY2(stale->text().contains("smoke") && stale->text().contains("smoke-b"), qPrintable(stale->text()));
  }

  // issue 11 item 6: every test is kept; the ticked ones are drawn side by side with their points
  void historyComparesTheTickedTestsSideBySide() {
    auto task = find_task("smoke");
    TaskDefinition minimised = *task;
    minimised.objective.direction = Direction::Min;
    TestPanel panel;
    panel.setWorld(std::make_shared<const World>(minimised));
    panel.setSeedCount(3);
    panel.setJobs(2);
    QSignalSpy finished(&panel, &TestPanel::testFinished);
    panel.setDesign(kFsm);
    panel.setDesignName("a.fsm");
    QVERIFY(panel.run());
    QVERIFY(finished.wait(60000));
    panel.setDesign(kOther);
    panel.setDesignName("b.fsm");
    QVERIFY(panel.run());
    QVERIFY(finished.wait(60000));

    QCOMPARE(panel.history().size(), size_t(2));
    auto* box = panel.findChild<views::ScoreBoxplot*>("boxplot");
    QCOMPARE(box->series().size(), size_t(2));
    QCOMPARE(box->series()[0].label, QString("#1 a.fsm"));
    QCOMPARE(box->series()[1].label, QString("#2 b.fsm"));
    const auto second = finished.at(1).at(0).value<SeedTestResult>();
    QCOMPARE(box->series()[1].points, second.valid_scores());
    QCOMPARE(box->series()[1].stats.n, 3);
    QVERIFY(box->options().lower_is_better);  // a minimised task says so on the axis

    // the History tab lists both, newest first, ticked; unticking one takes it out of the plot
    auto* history = panel.findChild<QTableWidget*>("history");
    QCOMPARE(history->rowCount(), 2);
    QVERIFY(history->item(0, 0)->text().contains("b.fsm"));
    QCOMPARE(history->item(1, 0)->checkState(), Qt::Checked);
    history->item(1, 0)->setCheckState(Qt::Unchecked);
    QCOMPARE(box->series().size(), size_t(1));
    QCOMPARE(box->series()[0].label, QString("#2 b.fsm"));
    // selecting the first test shows its seeds, labelled with its design and marked stale
    history->setCurrentCell(1, 1);
    QVERIFY(panel.findChild<QLabel*>("resultTitle")->text().contains("a.fsm"));
    QVERIFY(panel.shownResultStale());
  }

  void aDesignThatDoesNotParseIsRefusedWithTheReason() {
    auto task = find_task("smoke");
    TestPanel panel;
    panel.setWorld(std::make_shared<const World>(*task));
    panel.setDesign("--nstates banana");
    QVERIFY(!panel.run());
    QVERIFY(!panel.running());
    QVERIFY(!panel.findChild<QLabel*>("status")->text().isEmpty());
  }
};

QTEST_MAIN(TestPanelTest)
#include "test_panel_test.moc"
