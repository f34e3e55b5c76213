// The protocol view: a study file's phases and roles, a run directory's progress read from disk,
// the analysis and its plots, a C-Human session requested for a role, and a study run, cancelled
// and resumed from the window with the engine's own record.
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QFileInfo>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "app/protocol_panel.h"
#include "experiments/study/study_runner.h"
#include "tests/experiments/study/study_test_support.h"

using namespace automode;
using namespace automode::studio;

namespace {
QString read(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString("(cannot read %1)").arg(path);
}
}  // namespace

class ProtocolPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheReducedStudyBAndItsRoles() {
    ProtocolPanel panel;
    QString error;
    QVERIFY2(panel.openStudy(AUTOMODE_SOURCE_DIR "/resources/studies/study-b-reduced.json", &error), qPrintable(error));
    QCOMPARE(panel.designTable()->rowCount(), 15);  // 5 tasks × Chocolate, Vanilla, C-Human
    QCOMPARE(panel.roleTable()->rowCount(), 5);
    QCOMPARE(panel.runsTotal(), 300);  // 3 methods × 5 tasks × 10 runs × 2 environments
    QSignalSpy session(&panel, &ProtocolPanel::cHumanSessionRequested);
    panel.roleTable()->selectRow(4);
    QTest::mouseClick(panel.sessionButton(), Qt::LeftButton);
    QCOMPARE(session.count(), 1);
    QCOMPARE(session.at(0).at(0).toString(), QString("aac"));
    QCOMPARE(session.at(0).at(1).toString(), QString("non-expert"));  // the study's C-Human designer
    QCOMPARE(session.at(0).at(2).toDouble(), 1800.0);
  }

  void followsARunDirectoryAndAnalysesIt() {
    QTemporaryDir tmp;
    const std::string base = tmp.path().toStdString();
    nlohmann::json j = automode::testing::tiny_study();
    j["methods"].erase(1);  // Vanilla and C-Human only: a run of a few seconds
    const std::string path = automode::testing::write_study(base, j);
    StudyLoad load = load_study(path);
    QVERIFY2(load.ok(), load.first_error().c_str());
    const std::string out = base + "/out";
    StudyRunOptions options;
    options.max_runs = 2;  // stopped midway: the view shows the part done
    QVERIFY(run_study(*load.study, out, options).ok());

    ProtocolPanel panel;
    QString error;
    QVERIFY2(panel.openDirectory(QString::fromStdString(out), &error), qPrintable(error));
    QCOMPARE(panel.runsTotal(), 4);  // 2 methods × 2 runs
    QCOMPARE(panel.runsRecorded(), 2);
    QCOMPARE(panel.designTable()->item(0, 3)->text(), QString("done"));  // Vanilla's design

    QVERIFY(resume_study(out, {}).ok());
    panel.refresh();
    QCOMPARE(panel.runsRecorded(), 4);
    QVERIFY2(panel.analyze(&error), qPrintable(error));
    QVERIFY(panel.plotList()->count() > 0);
    QVERIFY(QFileInfo::exists(QString::fromStdString(out + "/report/report.html")));
  }

  // issue 11 item 7: a study runs from the window, through the engine of `automode study run`, with
  // progress, and is analysed when complete; the record is the one the engine writes directly
  void runsAStudyFromTheWindowAndAnalysesIt() {
    QTemporaryDir tmp;
    const std::string base = tmp.path().toStdString();
    nlohmann::json j = automode::testing::tiny_study();
    j["methods"].erase(1);  // Vanilla and C-Human only: a run of a few seconds
    const std::string path = automode::testing::write_study(base, j);
    StudyLoad load = load_study(path);
    QVERIFY(load.ok());
    QVERIFY(run_study(*load.study, base + "/reference", {}).ok());

    ProtocolPanel panel;
    QString error;
    QVERIFY2(panel.openStudy(QString::fromStdString(path), &error), qPrintable(error));
    auto* run = panel.findChild<QPushButton*>("runStudy");
    QVERIFY(run && run->isEnabled());
    panel.setJobs(2);
    QSignalSpy progress(&panel.studyRunner(), &StudyJobRunner::progress);
    QSignalSpy ended(&panel, &ProtocolPanel::studyEnded);
    const QString out = tmp.path() + "/from-the-window";
    QVERIFY2(panel.runStudy(out, &error), qPrintable(error));
    QVERIFY(panel.studyRunning());
    QVERIFY(!run->isEnabled());
    QVERIFY(panel.findChild<QPushButton*>("cancelStudy")->isEnabled());
    QVERIFY(ended.wait(120000));
    QCOMPARE(ended.at(0).at(0).toBool(), true);
    QVERIFY(!panel.studyRunning());

    // progress: the design phase, then every assessment run up to the total
    bool design = false;
    StudyJobProgress last;
    for (const auto& args : progress) {
      last = args.at(0).value<StudyJobProgress>();
      design = design || last.phase == "design";
    }
    QVERIFY(design);
    QCOMPARE(last.phase, QString("assessment"));
    QCOMPARE(last.done, 4);
    QCOMPARE(last.total, 4);
    // the directory is open, complete and analysed
    QCOMPARE(panel.directory(), out);
    QCOMPARE(panel.runsRecorded(), 4);
    QVERIFY(QFileInfo::exists(out + "/report/report.html"));
    QVERIFY(panel.plotList()->count() > 0);
    QCOMPARE(panel.findChild<QProgressBar*>("studyAssessment")->value(), 4);
    // the same engine: the same record as run_study gives
    QCOMPARE(read(out + "/runs.csv"), read(QString::fromStdString(base) + "/reference/runs.csv"));
    QCOMPARE(read(out + "/designs.csv"), read(QString::fromStdString(base) + "/reference/designs.csv"));
  }

  // issue 11 item 7: Cancel stops a design midway; Resume finishes the study as if uninterrupted
  void cancelStopsMidwayAndResumeFinishesTheSameStudy() {
    QTemporaryDir tmp;
    const std::string base = tmp.path().toStdString();
    nlohmann::json j = automode::testing::tiny_study();
    j["methods"][1]["budget"] = 4000;  // a Chocolate design long enough to be caught running
    const std::string path = automode::testing::write_study(base, j);
    StudyLoad load = load_study(path);
    QVERIFY(load.ok());
    StudyRunOptions reference;
    reference.jobs = 2;
    QVERIFY(run_study(*load.study, base + "/reference", reference).ok());

    ProtocolPanel panel;
    QString error;
    QVERIFY(panel.openStudy(QString::fromStdString(path), &error));
    panel.setJobs(2);
    QSignalSpy ended(&panel, &ProtocolPanel::studyEnded);
    connect(&panel.studyRunner(), &StudyJobRunner::progress, &panel, [&](const StudyJobProgress& p) {
      if (p.has_design && p.what.startsWith("Chocolate") && p.design.runs_done >= 100) panel.cancelStudy();
    });
    const QString out = tmp.path() + "/cut";
    QVERIFY(panel.runStudy(out, &error));
    QVERIFY(ended.wait(120000));
    QCOMPARE(ended.at(0).at(0).toBool(), false);
    QVERIFY2(panel.findChild<QLabel*>("studyMessage")->text().contains("Cancelled"),
             qPrintable(panel.findChild<QLabel*>("studyMessage")->text()));
    // the Chocolate design stopped midway, resumable; no assessment run yet
    const QString chocolate = out + "/designs/" + QString::fromStdString(method_slug("Chocolate")) + "-smoke";
    QVERIFY(QFileInfo::exists(chocolate + "/evaluations.csv"));
    QVERIFY(!QFileInfo::exists(chocolate + "/design.json"));
    QCOMPARE(panel.runsRecorded(), 0);

    auto* resume = panel.findChild<QPushButton*>("resumeStudy");
    QVERIFY(resume->isEnabled());  // the cut directory is open
    disconnect(&panel.studyRunner(), &StudyJobRunner::progress, &panel, nullptr);
    QVERIFY2(panel.resumeStudy(&error), qPrintable(error));
    QVERIFY(ended.wait(120000));
    QCOMPARE(ended.at(1).at(0).toBool(), true);
    QCOMPARE(read(out + "/runs.csv"), read(QString::fromStdString(base) + "/reference/runs.csv"));
    QCOMPARE(read(out + "/designs.csv"), read(QString::fromStdString(base) + "/reference/designs.csv"));
    QCOMPARE(read(chocolate + "/design.json"), read(QString::fromStdString(base) + "/reference/designs/" +
                                                    QString::fromStdString(method_slug("Chocolate")) + "-smoke/design.json"));
  }

  // issue 11 item 7: the tables are readable in a short dock at 1280x800: no column cut short,
  // the long cells elided with their whole text as a tool tip
  void theTablesFitAShortDock() {
    ProtocolPanel panel;
    panel.resize(1270, 260);
    QString error;
    QVERIFY(panel.openStudy(AUTOMODE_SOURCE_DIR "/resources/studies/study-b-reduced.json", &error));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QTableWidget* t = panel.designTable();
    QVERIFY(t->isVisible());
    QVERIFY2(t->viewport()->height() >= 3 * t->rowHeight(0), "fewer than three rows of designs visible");
    const QFontMetrics fm(t->font());
    for (int row = 0; row < t->rowCount(); ++row)
      for (int c = 0; c < t->columnCount(); ++c) {
        const QTableWidgetItem* item = t->item(row, c);
        if (c + 1 < t->columnCount())
          QVERIFY2(fm.horizontalAdvance(item->text()) <= t->columnWidth(c),
                   qPrintable(QString("%1 cut to %2 px").arg(item->text()).arg(t->columnWidth(c))));
        QVERIFY(!item->toolTip().isEmpty());
      }
    // a design file is shown by its name, its path as the tool tip
    const QTableWidgetItem* human = t->item(2, 3);
    QCOMPARE(human->text(), QString("c-human-sca.jsonl"));
    QVERIFY(human->toolTip().endsWith("resources/studies/designs/c-human-sca.jsonl"));
    // every control of the dock is inside it
    for (QPushButton* w : panel.findChildren<QPushButton*>())
      if (w->isVisible()) QVERIFY2(panel.rect().contains(QRect(w->mapTo(&panel, QPoint(0, 0)), w->size())), qPrintable(w->text()));
  }

  void aDirectoryThatIsNoStudyIsRefused() {
    QTemporaryDir tmp;
    ProtocolPanel panel;
    QString error;
    QVERIFY(!panel.openDirectory(tmp.path(), &error));
    QVERIFY2(error.contains("study.json"), qPrintable(error));
    QVERIFY(!panel.analyze(&error));
  }
};

QTEST_MAIN(ProtocolPanelTest)
#include "protocol_panel_test.moc"
