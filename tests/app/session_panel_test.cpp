// The session panel with an injected clock: start, edits (repeats skipped), tests, countdown,
// over budget, submit; the record on disk says the same.
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/session_panel.h"

using namespace automode;
using namespace automode::studio;

namespace {
const QString kFsmA = "--nstates 1 --s0 0 --rwm0 50";
const QString kFsmB = "--nstates 1 --s0 1";
}  // namespace

class SessionPanelTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  double now_ = 0;

 private slots:
  void aSessionFromStartToSubmit() {
    SessionPanel panel;
    panel.setClock([this] { return now_; });
    QCOMPARE(panel.state(), SessionPanel::State::NotStarted);
    QCOMPARE(panel.countdownText(), QString("04:00:00"));
    QVERIFY(!panel.startSession());  // no task yet
    panel.setTaskId("smoke");
    QVERIFY(panel.recordPath().startsWith("runs/sessions/smoke-"));
    panel.setDesigner("Ada");
    QVERIFY(panel.recordPath().contains("-Ada-"));
    const QString path = tmp_.path() + "/ada.jsonl";
    panel.setRecordPath(path);
    panel.setCurrentDesign(kFsmA);

    QSignalSpy states(&panel, &SessionPanel::stateChanged);
    now_ = 100;
    QVERIFY(panel.startSession());
    QCOMPARE(panel.state(), SessionPanel::State::Running);
    QCOMPARE(states.count(), 1);
    QVERIFY(!panel.startSession());  // one session at a time

    now_ = 100 + 3661;
    panel.recordEdit(kFsmA);  // the start already recorded it: a repeat
    panel.recordEdit(kFsmB);
    SeedTestResult t;
    t.design = kFsmB;
    t.seeds = {1, 2};
    t.scores = {0.25, 0.75};
    t.mean = t.median = 0.5;
    panel.recordTest(t);
    panel.refreshCountdown();
    QCOMPARE(panel.countdownText(), QString("02:58:59"));
    QCOMPARE(panel.findChild<QLabel*>("countdown")->text(), QString("02:58:59"));

    now_ = 100 + 14400 + 5;  // over the budget: the submit is accepted and marked
    QCOMPARE(panel.countdownText(), QString("−00:00:05"));
    QSignalSpy submitted(&panel, &SessionPanel::submitted);
    panel.setCurrentDesign(kFsmB);
    QVERIFY(panel.submit());
    QCOMPARE(panel.state(), SessionPanel::State::Submitted);
    QCOMPARE(submitted.count(), 1);
    QCOMPARE(submitted.at(0).at(0).toString(), kFsmB);
    panel.recordEdit(kFsmA);  // ignored after the submit

    auto s = SessionRecord::read(path.toStdString());
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    QCOMPARE(s->designer, std::string("Ada"));
    QCOMPARE(s->task_id, std::string("smoke"));
    QCOMPARE(s->edits, 2);
    QCOMPARE(s->tests.size(), size_t(1));
    QCOMPARE(s->tests[0].scores, (std::vector<double>{0.25, 0.75}));
    QVERIFY(s->submitted);
    QCOMPARE(s->submitted_fsm, kFsmB.toStdString());
    QVERIFY(s->over_budget);
    QCOMPARE(s->submitted_t, 14405.0);
  }

  void aCrashedSessionResumesInANewPanel() {
    const QString path = tmp_.path() + "/bo.jsonl";
    now_ = 0;
    {
      SessionPanel panel;
      panel.setClock([this] { return now_; });
      panel.setTaskId("smoke");
      panel.setDesigner("Bo");
      panel.setRecordPath(path);
      QVERIFY(panel.startSession());
      now_ = 600;
      panel.recordEdit(kFsmA);
    }
    now_ = 5;  // another process, another clock origin
    SessionPanel panel;
    panel.setClock([this] { return now_; });
    QVERIFY(panel.resumeSession(path));
    QCOMPARE(panel.state(), SessionPanel::State::Running);
    QCOMPARE(panel.countdownText(), QString("03:50:00"));
    QVERIFY(!panel.submit());  // no current design
    panel.setCurrentDesign("--nstates oops");
    QVERIFY(!panel.submit());  // does not parse
    panel.setCurrentDesign(kFsmA);
    QVERIFY(panel.submit());
    auto s = SessionRecord::read(path.toStdString());
    QVERIFY(s->submitted);
    QVERIFY(!s->over_budget);
    QCOMPARE(s->edits, 1);
    QVERIFY(!SessionPanel().resumeSession(path));  // a submitted record stays closed
  }
};

QTEST_MAIN(SessionPanelTest)
#include "session_panel_test.moc"
