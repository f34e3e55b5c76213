// The C-Human session record (design-methods.md §10): every line type, read back after every
// write (a crash loses nothing), resume, over budget, refusals and errors naming the line.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/session_record.h"
#include "core/version.h"

using namespace automode;
using namespace automode::studio;

namespace {
const std::string kFsmA = "--nstates 1 --s0 0 --rwm0 50";
const std::string kFsmB = "--nstates 1 --s0 1";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}
int line_count(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}
}  // namespace

class SessionRecordTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  double now_ = 1000;  // the injected clock
  SessionRecord::Clock clock() {
    return [this] { return now_; };
  }
  std::string path(const char* name) { return (tmp_.path() + "/" + name).toStdString(); }

 private slots:
  void everyLineIsOnDiskAsSoonAsItIsRecorded() {
    const std::string p = path("sub/dir/a.jsonl");  // parent directories are created
    now_ = 1000;
    auto rec = SessionRecord::create(p, "smoke", "Ada", kSessionBudgetSeconds, clock());
    QVERIFY2(rec.ok(), rec.ok() ? "" : rec.error().message.c_str());
    auto s = SessionRecord::read(p);
    QVERIFY(s.ok());
    QCOMPARE(s->task_id, std::string("smoke"));
    QCOMPARE(s->designer, std::string("Ada"));
    QCOMPARE(s->budget_s, 14400.0);
    QCOMPARE(s->version, std::string(kAutomodeVersion));
    QVERIFY(s->task_text.find("\"smoke\"") != std::string::npos);  // the built-in task's JSON
    QCOMPARE(s->started.size(), size_t(20));                         // 2024-05-01T12:00:00Z
    QCOMPARE(s->started.back(), 'Z');
    QCOMPARE(s->edits, 0);
    QVERIFY(!s->submitted);

    now_ = 1012.5;
    QCOMPARE(*rec->record_edit(kFsmA), true);
    s = SessionRecord::read(p);
    QCOMPARE(s->edits, 1);
    QCOMPARE(s->last_fsm, kFsmA);
    QCOMPARE(s->elapsed_s, 12.5);

    now_ = 1013;
    QCOMPARE(*rec->record_edit(kFsmA), false);  // a repeat is not a new FSM
    QCOMPARE(line_count(p), 2);

    now_ = 1030;
    SessionTest t;
    t.design = kFsmA;
    t.seeds = {1, 2, 3};
    t.scores = {0.2, std::nan(""), 0.6};
    t.mean = 0.4;
    t.median = 0.4;
    QVERIFY(rec->record_test(t).ok());
    s = SessionRecord::read(p);
    QCOMPARE(s->tests.size(), size_t(1));
    QCOMPARE(s->tests[0].t, 30.0);
    QCOMPARE(s->tests[0].design, kFsmA);
    QCOMPARE(s->tests[0].seeds, (std::vector<uint64_t>{1, 2, 3}));
    QCOMPARE(s->tests[0].scores[0], 0.2);
    QVERIFY(std::isnan(s->tests[0].scores[1]));  // a failed run stays a failed run
    QCOMPARE(s->tests[0].mean, 0.4);
    QCOMPARE(s->tests[0].median, 0.4);

    now_ = 1040;
    QVERIFY(*rec->record_edit(kFsmB));
    QCOMPARE(SessionRecord::read(p)->edits, 2);

    now_ = 1100;
    QCOMPARE(rec->remaining_s(), 14400.0 - 100);
    QVERIFY(rec->submit(kFsmB).ok());
    s = SessionRecord::read(p);
    QVERIFY(s->submitted);
    QCOMPARE(s->submitted_fsm, kFsmB);
    QCOMPARE(s->submitted_t, 100.0);
    QVERIFY(!s->over_budget);
    QCOMPARE(s->elapsed_s, 100.0);
    // a submitted session is closed
    QVERIFY(!rec->record_edit(kFsmA).ok());
    QVERIFY(!rec->submit(kFsmA).ok());
    QVERIFY(!SessionRecord::resume(p, clock()).ok());
  }

  void aCrashedSessionResumesWhereItsLastLineLeftOff() {
    const std::string p = path("crash.jsonl");
    now_ = 0;
    {
      auto rec = SessionRecord::create(p, "smoke", "Bo", 600, clock());
      QVERIFY(rec.ok());
      now_ = 50;
      QVERIFY(*rec->record_edit(kFsmA));
    }  // the studio dies here without a submit
    now_ = 99999;  // a new process: its clock has nothing to do with the old one
    auto rec = SessionRecord::resume(p, clock());
    QVERIFY2(rec.ok(), rec.ok() ? "" : rec.error().message.c_str());
    QCOMPARE(rec->elapsed_s(), 50.0);
    QCOMPARE(rec->budget_s(), 600.0);
    QCOMPARE(rec->designer(), std::string("Bo"));
    QCOMPARE(*rec->record_edit(kFsmA), false);  // the last FSM is remembered across the crash
    now_ = 99999 + 10;
    QVERIFY(*rec->record_edit(kFsmB));
    auto s = SessionRecord::read(p);
    QCOMPARE(s->resumes, 1);
    QCOMPARE(s->edits, 2);
    QCOMPARE(s->elapsed_s, 60.0);
  }

  void aTornLastLineIsIgnoredAndCutOnResume() {
    const std::string p = path("torn.jsonl");
    now_ = 0;
    {
      auto rec = SessionRecord::create(p, "smoke", "Cy", 600, clock());
      now_ = 5;
      QVERIFY(*rec->record_edit(kFsmA));
    }
    spit(p, slurp(p) + "{\"type\":\"edit\",\"t\":7,\"fs");  // killed in the middle of a write
    auto s = SessionRecord::read(p);
    QVERIFY(s.ok());
    QVERIFY(s->torn_last_line);
    QCOMPARE(s->edits, 1);
    auto rec = SessionRecord::resume(p, clock());
    QVERIFY(rec.ok());
    QVERIFY(rec->submit(kFsmA).ok());
    s = SessionRecord::read(p);
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().message.c_str());
    QVERIFY(!s->torn_last_line);
    QVERIFY(s->submitted);
  }

  void anExistingFileIsRefused() {
    const std::string p = path("exists.jsonl");
    spit(p, "precious\n");
    auto rec = SessionRecord::create(p, "smoke", "Di", 600, clock());
    QVERIFY(!rec.ok());
    QVERIFY(rec.error().message.find(p) != std::string::npos);
    QVERIFY(rec.error().message.find("exists") != std::string::npos);
    QCOMPARE(slurp(p), std::string("precious\n"));
    QVERIFY(!SessionRecord::create(path("unknown-task.jsonl"), "no-such-task", "Di", 600, clock()).ok());
  }

  void aSubmitAfterTheBudgetIsAcceptedAndMarked() {
    const std::string p = path("late.jsonl");
    now_ = 0;
    auto rec = SessionRecord::create(p, "smoke", "Ed", 60, clock());
    now_ = 59;
    QVERIFY(!rec->over_budget());
    QCOMPARE(rec->remaining_s(), 1.0);
    now_ = 75;
    QVERIFY(rec->over_budget());
    QCOMPARE(rec->remaining_s(), -15.0);
    QVERIFY(rec->submit(kFsmA).ok());
    auto s = SessionRecord::read(p);
    QVERIFY(s->submitted);
    QVERIFY(s->over_budget);
    QCOMPARE(s->submitted_t, 75.0);
  }

  void readErrorsNameTheFileAndTheLine() {
    const std::string p = path("bad.jsonl");
    now_ = 0;
    {
      auto rec = SessionRecord::create(p, "smoke", "Fi", 600, clock());
      QVERIFY(*rec->record_edit(kFsmA));
    }
    const std::string good = slurp(p);
    const std::vector<std::string> bad_third_lines = {
        "not json\n{\"type\":\"edit\",\"t\":9,\"fsm\":\"x\"}\n",
        "{\"type\":\"dance\",\"t\":3}\n",
        "{\"type\":\"edit\",\"fsm\":\"x\"}\n",
        "{\"type\":\"test\",\"t\":3,\"design\":\"x\",\"seeds\":[1,2],\"scores\":[0.5]}\n",
        "{\"type\":\"edit\",\"t\":-1,\"fsm\":\"x\"}\n",
        "{\"type\":\"start\",\"t\":3}\n",
    };
    for (const auto& third : bad_third_lines) {
      spit(p, good + third);
      auto s = SessionRecord::read(p);
      QVERIFY2(!s.ok(), third.c_str());
      QVERIFY2(s.error().message.rfind(p + ":3: ", 0) == 0, s.error().message.c_str());
    }
    spit(p, good + "{\"type\":\"submit\",\"t\":3,\"fsm\":\"x\",\"over_budget\":false}\n{\"type\":\"edit\",\"t\":4,\"fsm\":\"y\"}\n");
    auto after = SessionRecord::read(p);
    QVERIFY(!after.ok());
    QVERIFY(after.error().message.rfind(p + ":4: ", 0) == 0);
    spit(p, "{\"type\":\"edit\",\"t\":1,\"fsm\":\"x\"}\n");
    auto first = SessionRecord::read(p);
    QVERIFY(!first.ok());
    QVERIFY(first.error().message.rfind(p + ":1: ", 0) == 0);
    spit(p, "");
    QVERIFY(!SessionRecord::read(p).ok());
    QVERIFY(!SessionRecord::read(path("missing.jsonl")).ok());
  }
};

QTEST_MAIN(SessionRecordTest)
#include "session_record_test.moc"
