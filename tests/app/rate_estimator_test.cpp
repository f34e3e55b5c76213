// The design panel's rate over a sliding window and its ETA; the countdown format.
#include <QtTest>

#include "app/duration_format.h"
#include "app/rate_estimator.h"

using namespace automode::studio;

class RateEstimatorTest : public QObject {
  Q_OBJECT
 private slots:
  void rateOverTheWindowAndEta() {
    RateEstimator r(10);
    QCOMPARE(r.rate(), 0.0);
    QVERIFY(!r.eta(100));
    r.add(0, 0);
    QCOMPARE(r.rate(), 0.0);
    r.add(2, 100);
    QCOMPARE(r.rate(), 50.0);
    QCOMPARE(*r.eta(500), 10.0);
    // a slower phase: after the window only the recent rate counts
    for (int t = 3; t <= 30; ++t) r.add(t, 100 + 10 * (t - 2));
    QVERIFY(std::abs(r.rate() - 10.0) < 1e-9);
    QCOMPARE(*r.eta(0), 0.0);
    r.reset();
    QCOMPARE(r.rate(), 0.0);
  }

  void hms() {
    QCOMPARE(format_hms(0), QString("00:00:00"));
    QCOMPARE(format_hms(14400), QString("04:00:00"));
    QCOMPARE(format_hms(3661.9), QString("01:01:01"));
    QCOMPARE(format_hms(-5), QString("−00:00:05"));
    QCOMPARE(format_hms(360000), QString("100:00:00"));
  }
};

QTEST_MAIN(RateEstimatorTest)
#include "rate_estimator_test.moc"
