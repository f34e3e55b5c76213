// The autosaver: the design reaches disk off the GUI thread, the newest write wins, a clean end
// leaves nothing, and only the folders of studios that are gone are offered back.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QLockFile>
#include <QtTest>

#include "app/autosave.h"

using automode::studio::Autosaver;

namespace {
QByteArray read(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
}  // namespace

class AutosaveTest : public QObject {
  Q_OBJECT

 private slots:
  void aSaveReachesDiskWithItsOrigin() {
    QTemporaryDir dir;
    Autosaver saver(dir.path());
    saver.save("{\"fsm\": 1}", "/home/me/a.fsm");
    saver.flush();
    QCOMPARE(read(saver.folder() + "/design.fsm"), QByteArray("{\"fsm\": 1}"));
    QVERIFY(read(saver.folder() + "/origin.json").contains("/home/me/a.fsm"));
    QVERIFY(saver.lastError().isEmpty());
    saver.clear();
    saver.flush();
    QVERIFY(!QFile::exists(saver.folder() + "/design.fsm"));
  }

  void theNewestWriteWins() {
    QTemporaryDir dir;
    Autosaver saver(dir.path());
    for (int i = 0; i < 500; ++i) saver.save(QByteArray::number(i), {});
    saver.flush();
    QCOMPARE(read(saver.folder() + "/design.fsm"), QByteArray("499"));
    QVERIFY(saver.writes() >= 1);
    qInfo("500 saves: %d writes, the caller held at most %lld us", saver.writes(),
          static_cast<long long>(saver.maxCallerMicros()));
  }

  void aRunningStudioIsNotAnOrphan() {
    QTemporaryDir dir;
    Autosaver running(dir.path());
    running.save("x", {});
    running.flush();
    QVERIFY(Autosaver::orphans(dir.path()).isEmpty());
  }

  void aCleanEndLeavesNothing() {
    QTemporaryDir dir;
    QString folder;
    {
      Autosaver saver(dir.path());
      saver.save("x", {});
      folder = saver.folder();
    }
    QVERIFY(!QDir(folder).exists());
    QVERIFY(Autosaver::orphans(dir.path()).isEmpty());
  }

  void aKeptFolderIsOfferedWithItsSession() {
    QTemporaryDir dir;
    {
      Autosaver saver(dir.path());
      saver.setSessionRecord("/tmp/session.jsonl");
      saver.keepFolder();
    }
    const auto orphans = Autosaver::orphans(dir.path());
    QCOMPARE(orphans.size(), 1);
    QCOMPARE(orphans[0].session_record, QString("/tmp/session.jsonl"));
    QVERIFY(orphans[0].fsm_json.isEmpty());
    Autosaver::discard(orphans[0]);
    QVERIFY(Autosaver::orphans(dir.path()).isEmpty());
  }

  void anEmptyLeftoverFolderIsRemoved() {
    QTemporaryDir dir;
    QVERIFY(QDir().mkpath(dir.filePath("stale-studio")));
    QLockFile being_born(dir.filePath("new-studio.lock"));  // a studio locks, then makes its folder
    QVERIFY(being_born.tryLock(0));
    QVERIFY(QDir().mkpath(dir.filePath("new-studio")));
    QVERIFY(Autosaver::orphans(dir.path()).isEmpty());
    QVERIFY(!QDir(dir.filePath("stale-studio")).exists());
    QVERIFY(QDir(dir.filePath("new-studio")).exists());
  }

  void anUnwritableFolderIsReported() {
    QTemporaryDir dir;
    Autosaver saver(dir.path());
    QVERIFY(QDir(saver.folder()).removeRecursively());
    QFile blocker(saver.folder());  // a file where the folder was: no write can succeed
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    saver.save("x", {});
    saver.flush();
    QVERIFY2(saver.lastError().contains("cannot write"), qPrintable(saver.lastError()));
  }
};

QTEST_MAIN(AutosaveTest)
#include "autosave_test.moc"
