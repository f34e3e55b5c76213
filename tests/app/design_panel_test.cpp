// The design panel: defaults, a refused start says why, a small Chocolate design on smoke fills
// the progress figures and "Load result" hands over the design of design.json.
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "app/design_panel.h"
#include "app/design_runner.h"
#include "simulation/design.h"
#include "views/convergence_plot.h"
#include "tasks/task_catalog.h"

using namespace automode;
using namespace automode::studio;

namespace {
constexpr int kEarlyBudget = 55;  // Vanilla: 9 candidates; the race stops before it has spent all
}

class DesignPanelTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void defaults() {
    DesignPanel panel;
    QCOMPARE(panel.findChild<QSpinBox*>("budget")->value(), 5000);
    QVERIFY(!panel.findChild<QPushButton*>("start")->isEnabled());  // no task yet
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    QVERIFY(panel.findChild<QPushButton*>("start")->isEnabled());
    QVERIFY(panel.outputDirectory().startsWith("runs/chocolate-smoke-"));
    panel.setMethod("vanilla");
    QVERIFY(panel.outputDirectory().startsWith("runs/vanilla-smoke-"));
    QCOMPARE(DesignPanel::defaultOutputDirectory("evostick", "my/task.json", QDateTime(QDate(2024, 5, 1), QTime(12, 0, 0))),
             QString("runs/evostick-my_task_json-20240501-120000"));
  }

  // issue 11 C3: Chocolate's minimum (900) showed only after Start; the spin box now holds each
  // method's minimum, the one Start checks, as soon as the method is chosen
  void theBudgetCannotGoBelowTheMethodsMinimum() {
    DesignPanel panel;
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    auto* budget = panel.findChild<QSpinBox*>("budget");
    auto* minimum = panel.findChild<QLabel*>("budgetMinimum");
    QVERIFY(budget && minimum);
    for (const auto& [method, least] : std::vector<std::pair<QString, int>>{{"chocolate", 900}, {"vanilla", 12}, {"evostick", 2000}}) {
      panel.setMethod(method);
      QCOMPARE(budget->minimum(), least);
      QVERIFY2(minimum->text().contains(QString::number(least)), qPrintable(minimum->text()));
      panel.setBudget(100);
      QCOMPARE(budget->value(), std::max(100, least));
      // typing a smaller number is refused by the box itself
      budget->clear();
      QTest::keyClicks(budget, "5");
      budget->interpretText();
      QVERIFY(budget->value() >= least);
      // the minimum is the one Start enforces
      DesignSettings s;
      s.method = method.toStdString();
      s.budget = least;
      QVERIFY(check_design_settings(s).ok());
      s.budget = least - 1;
      QVERIFY(!check_design_settings(s).ok());
    }
    // a budget above every minimum survives a change of method
    panel.setBudget(5000);
    panel.setMethod("chocolate");
    QCOMPARE(budget->value(), 5000);
  }

  // issue 11 C3: a race that ends before its budget showed a full bar; it shows what was used, and why
  void aDesignThatEndsEarlyShowsTheSimulationsItUsed() {
    DesignPanel panel;
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    panel.setMethod("vanilla");
    panel.setBudget(kEarlyBudget);
    panel.setSeed(1);
    panel.setJobs(2);
    const QString dir = tmp_.path() + "/early";
    panel.setOutputDirectory(dir);
    QSignalSpy done(&panel.runner(), &DesignRunner::finished);
    QVERIFY(panel.start());
    QVERIFY(done.wait(120000));
    auto use = read_design_budget_use((dir + "/design.json").toStdString());
    QVERIFY(use.ok());
    QVERIFY2(use->used < kEarlyBudget, qPrintable(QString::number(use->used)));
    auto* bar = panel.findChild<QProgressBar*>("progress");
    QCOMPARE(bar->maximum(), kEarlyBudget);
    QCOMPARE(bar->value(), static_cast<int>(use->used));
    QVERIFY(bar->text().contains(QString::number(use->used)));
    const QString runs = panel.findChild<QLabel*>("runs")->text();
    QVERIFY2(runs.startsWith(QString("%1 of %2 simulations used; ").arg(use->used).arg(kEarlyBudget)), qPrintable(runs));
  }

  void aDesignRunsAndItsResultLoads() {
    DesignPanel panel;
    double now = 0;
    panel.setClock([&] { return now += 0.01; });
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    panel.setMethod("chocolate");
    panel.setBudget(900);
    panel.setSeed(3);
    panel.setJobs(2);
    const QString dir = tmp_.path() + "/choc";
    panel.setOutputDirectory(dir);
    QSignalSpy done(&panel.runner(), &DesignRunner::finished);
    QSignalSpy loaded(&panel, &DesignPanel::designLoaded);
    QVERIFY(panel.start());
    QVERIFY(panel.running());
    QVERIFY(!panel.findChild<QPushButton*>("loadResult")->isEnabled());
    QVERIFY(done.wait(120000));
    QVERIFY(!panel.running());
    // the bar shows what design.json says was used (894 of 900 here: the last race could not pay for more)
    auto use = read_design_budget_use((dir + "/design.json").toStdString());
    QVERIFY(use.ok());
    auto* bar = panel.findChild<QProgressBar*>("progress");
    QCOMPARE(bar->maximum(), 900);
    QCOMPARE(bar->value(), static_cast<int>(use->used));
    QVERIFY(panel.findChild<QLabel*>("runs")->text().startsWith(QString("%1 of 900 simulations used").arg(use->used)));
    QVERIFY(panel.findChild<QLabel*>("best")->text().startsWith("mean F"));
    QVERIFY(panel.findChild<QLabel*>("rate")->text().contains("simulations/s"));

    auto* load = panel.findChild<QPushButton*>("loadResult");
    QVERIFY(load->isEnabled());
    load->click();
    QCOMPARE(loaded.count(), 1);
    auto expected = read_design_result((dir + "/design.json").toStdString());
    QVERIFY(expected.ok());
    QCOMPARE(loaded.at(0).at(0).toString().toStdString(), expected->first);
  }

  // issue 11 item 6: the convergence is drawn as the design goes, and its best so far loads at any moment
  void theConvergenceIsDrawnLiveAndTheCurrentBestLoadsWhileTheDesignRuns() {
    DesignPanel panel;
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    panel.setMethod("chocolate");
    // slow enough to be caught running: with 2000 the design (2.5 s) sometimes ended between two
    // of the panel's reads of its directory (every 0.5 s) right after its first estimate
    panel.setBudget(8000);
    panel.setSeed(8);
    panel.setJobs(1);
    const QString dir = tmp_.path() + "/live";
    panel.setOutputDirectory(dir);
    QSignalSpy done(&panel.runner(), &DesignRunner::finished);
    QSignalSpy loaded(&panel, &DesignPanel::designLoaded);
    auto* load_best = panel.findChild<QPushButton*>("loadCurrentBest");
    auto* plot = panel.findChild<views::ConvergencePlot*>("convergence");
    QVERIFY(load_best && plot);
    QVERIFY(!load_best->isEnabled());
    QVERIFY(panel.start());
    // a best so far, plotted and loadable, before the design ends
    QTRY_VERIFY_WITH_TIMEOUT(load_best->isEnabled() || !panel.running(), 120000);
    QVERIFY2(panel.running(), "the design ended before its first estimate was shown");
    QVERIFY(!plot->data().best.empty());
    QCOMPARE(plot->data().budget, 8000.0);
    const QString live = panel.currentBest();
    load_best->click();
    QCOMPARE(loaded.count(), 1);
    QCOMPARE(loaded.at(0).at(0).toString(), live);
    QVERIFY(parse_design(live.toStdString()).ok());
    QVERIFY(panel.findChild<QLabel*>("currentBest")->text().contains("iteration"));

    QVERIFY(done.wait(120000));
    // after the end: every point, each iteration's elites, F as the task's own (smoke is maximised)
    const auto& d = plot->data();
    QVERIFY(d.best.size() >= panel.trace().best().size() && !d.elites.empty());
    QCOMPARE(d.best.back().y(), -panel.trace().best().back().cost);
    for (const QPointF& q : d.best) QVERIFY(q.x() >= 0 && q.x() <= 8000);
    QVERIFY(!d.lower_is_better);
    load_best->click();
    QCOMPARE(loaded.at(1).at(0).toString(), panel.resultDesign());  // the last race's best is the result
  }
};

QTEST_MAIN(DesignPanelTest)
#include "design_panel_test.moc"
