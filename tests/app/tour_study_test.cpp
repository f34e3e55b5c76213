// The screenshot tour's study (issue 11 C5): written from the repository alone, so a fresh clone
// makes the Protocol picture itself; it passes the study checks as `study run` loads it, and is
// the reduced Study B at small budgets (a minute or so of runs, not half an hour).
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include "app/tour_study.h"
#include "experiments/study/run_schedule.h"
#include "experiments/study/study_loader.h"

using namespace automode;
using namespace automode::studio;

class TourStudyTest : public QObject {
  Q_OBJECT
 private slots:
  void theTourWritesARunnableReducedStudyB() {
    QTemporaryDir tmp;
    QString error;
    const QString path = write_tour_study(tmp.path(), AUTOMODE_SOURCE_DIR "/resources", &error);
    QVERIFY2(!path.isEmpty(), qPrintable(error));
    StudyLoad load = load_study(path.toStdString());
    QVERIFY2(load.ok(), load.first_error().c_str());
    const Study& s = load.study->study;
    QCOMPARE(s.tasks.size(), size_t(5));  // Study B's five tasks
    QCOMPARE(s.assessment.runs, 5);
    long automatic = 0;
    for (const StudyMethod& m : s.methods) {
      if (m.automatic()) {
        QVERIFY(m.budget.at("sca") == 900 || m.budget.at("sca") == 300);
        for (const StudyTask& t : s.tasks) automatic += m.budget.at(t.key);
      } else {
        // the recorded sessions of the repository, found from wherever the tour runs
        for (const auto& [task, file] : m.designs) QVERIFY2(QFileInfo::exists(QString::fromStdString(file)), file.c_str());
      }
    }
    QCOMPARE(automatic, 5L * (900 + 300));
    QCOMPARE(build_schedule(s).size(), size_t(3 * 5 * 5 * 2));
    // a missing resources directory is refused with the file named
    QVERIFY(write_tour_study(tmp.path(), tmp.path() + "/nowhere", &error).isEmpty());
    QVERIFY(error.contains("study-b-reduced.json"));
  }
};

QTEST_MAIN(TourStudyTest)
#include "tour_study_test.moc"
