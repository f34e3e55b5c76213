// The protocol view: a study file's phases and roles, a run directory's progress read from disk,
// the analysis and its plots, and a C-Human session requested for a role.
#include <QDir>
#include <QFileInfo>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "app/protocol_panel.h"
#include "simulation/study_runner.h"
#include "tests/simulation/study_test_support.h"

using namespace automode;
using namespace automode::studio;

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
    StudyLoad load = load_study(path, StudyCheckPurpose::Run);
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
