// .fsm files: JSON with the canonical string and the layout, or a plain FSM string; every bad input named.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/fsm/fsm_writer.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_file.h"

#include <nlohmann/json.hpp>

using namespace automode;
using namespace automode::views;

class FsmFileTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  QString write(const QString& name, const QByteArray& bytes) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(path));
    f.write(bytes);
    return path;
  }

  // loads path, expecting a failure; returns the message
  static QString loadError(const QString& path) {
    FsmFileContent content;
    QString error;
    if (load_fsm_file(path, &content, &error)) return "(loaded)";
    return error;
  }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void roundTripKeepsTheFsmAndTheLayout() {
    const QString path = dir_.filePath("fig2.fsm");
    const QVector<QPointF> layout{QPointF(12.5, -3), QPointF(240, 80.25)};
    QString error;
    QVERIFY2(save_fsm_file(path, test::fig2(), layout, &error), qPrintable(error));
    FsmFileContent content;
    QVERIFY2(load_fsm_file(path, &content, &error), qPrintable(error));
    QCOMPARE(content.fsm, test::fig2());
    QCOMPARE(content.positions, layout);
    QVERIFY(content.positions_from_file);

    // the file is the documented JSON: format, canonical string, one [x, y] per state
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto json = nlohmann::json::parse(f.readAll().toStdString());
    QCOMPARE(json.at("format").get<std::string>(), std::string("automode-studio-fsm/1"));
    QCOMPARE(json.at("fsm").get<std::string>(), test::kFig2Canonical);
    QCOMPARE(json.at("layout").size(), size_t(2));
    QCOMPARE(json.at("layout")[1][0].get<double>(), 240.0);
  }

  void saveReplacesAtomicallyAndLeavesNoTemporaryFile() {
    QTemporaryDir own;
    const QString path = own.filePath("a.fsm");
    QString error;
    QVERIFY(save_fsm_file(path, test::fig2(), {QPointF(0, 0), QPointF(1, 1)}, &error));
    Pfsm one{{PfsmState{1, {}, {}}}};
    QVERIFY(save_fsm_file(path, one, {QPointF(5, 5)}, &error));
    QCOMPARE(QDir(own.path()).entryList(QDir::Files), QStringList{"a.fsm"});
    FsmFileContent content;
    QVERIFY(load_fsm_file(path, &content, &error));
    QCOMPARE(content.fsm, one);
  }

  void saveRefusesAnEmptyFsm() {
    QString error;
    QVERIFY(!save_fsm_file(dir_.filePath("empty.fsm"), Pfsm{}, {}, &error));
    QVERIFY(error.contains("no state"));
    QVERIFY(!QFile::exists(dir_.filePath("empty.fsm")));
  }

  void plainStringsAreLaidOutAutomatically() {
    for (const std::string& text : {test::kFig2Canonical, test::kFig2Named}) {
      const QString path = write("plain.txt", QByteArray::fromStdString("\n  " + text + "\n"));
      FsmFileContent content;
      QString error;
      QVERIFY2(load_fsm_file(path, &content, &error), qPrintable(error));
      QCOMPARE(content.fsm, test::fig2());
      QVERIFY(!content.positions_from_file);
      QCOMPARE(content.positions.size(), 2);
      QVERIFY(content.positions[0] != content.positions[1]);
    }
  }

  void jsonWithoutLayoutIsLaidOut() {
    const QString path = write("nolayout.fsm", QByteArray::fromStdString("{\"fsm\": \"" + test::kFig2Canonical + "\"}"));
    FsmFileContent content;
    QString error;
    QVERIFY2(load_fsm_file(path, &content, &error), qPrintable(error));
    QCOMPARE(content.positions.size(), 2);
    QVERIFY(!content.positions_from_file);
  }

  void malformedJsonNamesTheFileLineAndColumn() {
    // the stray '}' is the 9th character
    const QString path = write("broken.fsm", "{\"fsm\": }");
    const QString error = loadError(path);
    QVERIFY2(error.startsWith(path + ": line 1, column 9: malformed JSON"), qPrintable(error));
  }

  void deepNestingIsRefusedNotAStackOverflow() {
    // issue 14 F1: the layout's positions were dumped into the message recursively
    const QByteArray deep = QByteArray(100000, '[') + QByteArray(100000, ']');
    const QString path = write("deep.fsm", "{\"fsm\": \"--nstates 1 --s0 0\", \"layout\": " + deep + "}");
    const QString error = loadError(path);
    QVERIFY2(error.contains("nested deeper than 256 levels"), qPrintable(error));
  }

  void missingFsmIsNamed() {
    const QString path = write("nofsm.fsm", "{\"format\": \"automode-studio-fsm/1\", \"layout\": []}");
    const QString error = loadError(path);
    QVERIFY2(error.startsWith(path) && error.contains("missing \"fsm\""), qPrintable(error));
  }

  void fsmOfTheWrongTypeIsNamed() {
    const QString error = loadError(write("num.fsm", "{\"fsm\": 42}"));
    QVERIFY2(error.contains("\"fsm\" must be a string, got 42"), qPrintable(error));
  }

  void layoutOfTheWrongLengthIsNamed() {
    const QString path = write("short.fsm", QByteArray::fromStdString("{\"fsm\": \"" + test::kFig2Canonical +
                                                                         "\", \"layout\": [[0, 0]]}"));
    const QString error = loadError(path);
    QVERIFY2(error.startsWith(path) && error.contains("\"layout\" has 1 entries, expected 2"), qPrintable(error));
  }

  void badLayoutEntryIsNamed() {
    const QString path = write("entry.fsm", QByteArray::fromStdString("{\"fsm\": \"" + test::kFig2Canonical +
                                                                         "\", \"layout\": [[0, 0], [1, \"y\"]]}"));
    const QString error = loadError(path);
    QVERIFY2(error.contains("\"layout\" entry 1 must be [x, y]"), qPrintable(error));
  }

  void badStringNamesTheToken() {
    const QString json = write("badfsm.fsm", "{\"fsm\": \"--nstates 2 --s0 4 --att0 9 --s1 1\"}");
    QString error = loadError(json);
    QVERIFY2(error.startsWith(json + ": \"fsm\": token 5 '--att0'"), qPrintable(error));
    const QString plain = write("bad.txt", "--nstates 1 --s0 0 --rwm0 20 --brd0 3");
    error = loadError(plain);
    QVERIFY2(error.startsWith(plain + ": token 7 '--brd0'"), qPrintable(error));
  }

  void unsupportedFormatIsNamed() {
    const QString error = loadError(write("v2.fsm", "{\"format\": \"automode-studio-fsm/2\", \"fsm\": \"--nstates 1 --s0 1\"}"));
    QVERIFY2(error.contains("expected \"automode-studio-fsm/1\""), qPrintable(error));
  }

  void missingAndEmptyFiles() {
    const QString missing = dir_.filePath("nope.fsm");
    QVERIFY(loadError(missing).startsWith(missing + ": cannot open"));
    const QString empty = write("empty.txt", "  \n");
    QVERIFY2(loadError(empty).startsWith(empty + ": empty file"), qPrintable(loadError(empty)));
  }
};

QTEST_MAIN(FsmFileTest)
#include "fsm_file_test.moc"
