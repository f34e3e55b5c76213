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
#include "tasks/task_catalog.h"

using namespace automode;
using namespace automode::studio;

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

  void aBudgetBelowTheMinimumIsRefusedWithTheReason() {
    DesignPanel panel;
    panel.setTask("smoke", QString::fromStdString(*find_task_text("smoke")));
    panel.setBudget(100);
    panel.setOutputDirectory(tmp_.path() + "/low");
    QVERIFY(!panel.start());
    QVERIFY(panel.findChild<QLabel*>("status")->text().contains("minimum"));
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
    auto* bar = panel.findChild<QProgressBar*>("progress");
    QCOMPARE(bar->maximum(), 900);
    QCOMPARE(bar->value(), 900);
    QVERIFY(panel.findChild<QLabel*>("runs")->text().endsWith("/ 900"));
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
};

QTEST_MAIN(DesignPanelTest)
#include "design_panel_test.moc"
