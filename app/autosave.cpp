#include "app/autosave.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUuid>
#include <algorithm>

namespace automode::studio {

namespace {
constexpr char kDesignFile[] = "design.fsm";
constexpr char kOriginFile[] = "origin.json";
constexpr char kSessionFile[] = "session.json";
// beside the folder, not in it: a studio locks before it creates its folder, so a folder is never
// seen unlocked while its studio is being born
QString lock_path(const QString& folder) { return folder + QStringLiteral(".lock"); }

bool write_atomically(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile file(path);  // a temporary file renamed over path on commit
  if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit()) return true;
  *error = QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString());
  return false;
}

QByteArray read_all(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}
}  // namespace

QString Autosaver::defaultRoot() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

Autosaver::Autosaver(const QString& root) {
  folder_ = root + '/' + QUuid::createUuid().toString(QUuid::WithoutBraces);
  QDir().mkpath(root);
  lock_ = std::make_unique<QLockFile>(lock_path(folder_));
  lock_->setStaleLockTime(0);  // stale only when its studio is gone, however long it ran
  if (!lock_->tryLock(0)) error_ = QStringLiteral("%1: cannot lock the autosave folder").arg(folder_);
  QDir().mkpath(folder_);
  worker_ = std::thread([this] { run(); });
}

Autosaver::~Autosaver() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  worker_.join();
  lock_->unlock();
  if (!keep_) QDir(folder_).removeRecursively();
}

void Autosaver::noteCaller(qint64 us) {
  std::lock_guard lock(mutex_);
  max_caller_us_ = std::max(max_caller_us_, us);
}

void Autosaver::save(QByteArray fsm_json, const QString& original_file) {
  QElapsedTimer timer;
  timer.start();
  {
    std::lock_guard lock(mutex_);
    pending_ = Job{false, std::move(fsm_json), original_file};
  }
  wake_.notify_all();
  noteCaller(timer.nsecsElapsed() / 1000);
}

void Autosaver::clear() {
  QElapsedTimer timer;
  timer.start();
  {
    std::lock_guard lock(mutex_);
    pending_ = Job{true, {}, {}};
  }
  wake_.notify_all();
  noteCaller(timer.nsecsElapsed() / 1000);
}

void Autosaver::setSessionRecord(const QString& path) {
  QElapsedTimer timer;
  timer.start();
  {
    std::lock_guard lock(mutex_);
    pending_session_ = path;
  }
  wake_.notify_all();
  noteCaller(timer.nsecsElapsed() / 1000);
}

void Autosaver::flush() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && !pending_session_ && !busy_; });
}

QString Autosaver::lastError() const {
  std::lock_guard lock(mutex_);
  return error_;
}

int Autosaver::writes() const {
  std::lock_guard lock(mutex_);
  return writes_;
}

void Autosaver::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || pending_ || pending_session_; });
    if (!pending_ && !pending_session_) return;  // quit with nothing left to write
    std::optional<Job> job = std::move(pending_);
    std::optional<QString> session = std::move(pending_session_);
    pending_.reset();
    pending_session_.reset();
    busy_ = true;
    lock.unlock();
    if (session) writeSession(*session);
    if (job) write(*job);
    lock.lock();
    busy_ = false;
    ++writes_;
    idle_.notify_all();
  }
}

void Autosaver::write(const Job& job) {
  QString error;
  const QString design = folder_ + '/' + kDesignFile;
  if (job.clear) {
    QFile::remove(design);
  } else {
    QJsonObject origin{{"file", job.original_file},
                       {"saved", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    // the design last, so a design.fsm is always paired with its origin
    if (write_atomically(folder_ + '/' + kOriginFile, QJsonDocument(origin).toJson(), &error))
      write_atomically(design, job.fsm_json, &error);
  }
  std::lock_guard lock(mutex_);
  error_ = error;
}

void Autosaver::writeSession(const QString& path) {
  QString error;
  const QString file = folder_ + '/' + kSessionFile;
  if (path.isEmpty()) QFile::remove(file);
  else write_atomically(file, QJsonDocument(QJsonObject{{"record", path}}).toJson(), &error);
  std::lock_guard lock(mutex_);
  error_ = error;
}

QList<Autosaver::Orphan> Autosaver::orphans(const QString& root) {
  QList<Orphan> found;
  for (const QFileInfo& entry : QDir(root).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot)) {
    const QString folder = entry.absoluteFilePath();
    QLockFile lock(lock_path(folder));
    lock.setStaleLockTime(0);
    if (!lock.tryLock(0)) continue;  // its studio is still running
    lock.unlock();
    Orphan orphan;
    orphan.folder = folder;
    orphan.fsm_json = read_all(folder + '/' + kDesignFile);
    orphan.session_record =
        QJsonDocument::fromJson(read_all(folder + '/' + kSessionFile)).object().value("record").toString();
    if (orphan.fsm_json.isEmpty() && orphan.session_record.isEmpty()) {  // nothing was left unsaved
      QDir(folder).removeRecursively();
      continue;
    }
    const QJsonObject origin = QJsonDocument::fromJson(read_all(folder + '/' + kOriginFile)).object();
    orphan.original_file = origin.value("file").toString();
    orphan.saved = QDateTime::fromString(origin.value("saved").toString(), Qt::ISODate);
    if (!orphan.saved.isValid()) orphan.saved = QFileInfo(folder + '/' + kDesignFile).lastModified();
    found.push_back(std::move(orphan));
  }
  std::sort(found.begin(), found.end(), [](const Orphan& a, const Orphan& b) { return a.saved > b.saved; });
  return found;
}

void Autosaver::discard(const Orphan& orphan) {
  QDir(orphan.folder).removeRecursively();
  QFile::remove(lock_path(orphan.folder));  // a stale lock a killed studio left
}

}  // namespace automode::studio
