// The Test dock's history: at most six tests ticked for the comparison, a new test ticked in place
// of the oldest, labels short and unique, and "lower is better" only when every ticked task is minimised.
#include <QtTest>

#include "app/test_history.h"

using namespace automode;
using namespace automode::studio;

namespace {
SeedTestResult result(const QString& name, bool maximise = true) {
  SeedTestResult r;
  r.design = "--nstates 1 --s0 " + QString::number(name.size() % 6);
  r.design_name = name;
  r.task_id = "t";
  r.maximise = maximise;
  r.seeds = {1, 2, 3};
  r.scores = {1, 2, 3};
  return r;
}
}  // namespace

class TestHistoryTest : public QObject {
  Q_OBJECT
 private slots:
  void atMostSixAreTickedAndANewTestTakesTheOldestsPlace() {
    TestHistory h;
    for (int k = 1; k <= 6; ++k) h.add(result(QString("d%1").arg(k)));
    QCOMPARE(h.tickedIndices().size(), size_t(6));
    h.add(result("d7"));
    QCOMPARE(h.tickedIndices(), (std::vector<size_t>{1, 2, 3, 4, 5, 6}));
    QVERIFY(!h.setTicked(0, true));  // six already
    QVERIFY(!h.entries()[0].ticked);
    QVERIFY(h.setTicked(3, false));
    QVERIFY(h.setTicked(0, true));
    QCOMPARE(h.comparisonSeries().size(), size_t(6));
    QCOMPARE(h.comparisonSeries()[0].label, QString("#1 d1"));
    QCOMPARE(h.comparisonSeries()[0].points, (std::vector<double>{1, 2, 3}));
  }

  void unnamedDesignsAreLabelledByTheirText() {
    TestHistory h;
    SeedTestResult r = result("");
    r.design = "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.5 --s1 1";
    h.add(r);
    QCOMPARE(h.label(0), QString("#1 exploration, stop"));  // its states' behaviours
    r.design = "--nstates 4 --s0 4 --att0 5 --s1 5 --rep1 5 --s2 2 --s3 3";
    QVERIFY(h.label(h.add(r)).size() <= 22);  // "#2 " and 18 characters at most
    r.design = "weights:1 2 3";
    QCOMPARE(h.label(h.add(r)), QString("#3 EvoStick network"));
  }

  void lowerIsBetterWhenEveryTickedTaskIsMinimised() {
    TestHistory h;
    h.add(result("a", false));
    QVERIFY(h.comparisonOptions().lower_is_better);
    QCOMPARE(h.comparisonOptions().title, QString("F on t"));
    h.add(result("b", true));
    QVERIFY(!h.comparisonOptions().lower_is_better);
    QVERIFY(h.setTicked(1, false));
    QVERIFY(h.comparisonOptions().lower_is_better);
  }
};

QTEST_MAIN(TestHistoryTest)
#include "test_history_test.moc"
