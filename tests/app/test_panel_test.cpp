// The test panel: Run fills one row per seed with the runner's scores, mean and median; a
// double-click on a row asks for that seed's replay.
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

    // a new task clears the old task's results
    panel.setWorld(std::make_shared<const World>(*task));
    QCOMPARE(table->rowCount(), 0);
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
