#pragma once
/// Keeps the open design on disk as the user edits it, so a crash or a `kill -9` loses no work.
/// Each studio has its own folder, <root>/<id>/, holding design.fsm (the .fsm JSON, written
/// atomically), origin.json (the file it was opened from, the time) and session.json (the record of
/// a running C-Human session), and a lock file beside it, <root>/<id>.lock, held while it runs. A folder whose lock is stale belongs to a studio that did not end cleanly: its
/// design is offered back. The writes run on a worker thread; the GUI thread only hands over bytes.
#include <QByteArray>
#include <QDateTime>
#include <QList>
#include <QString>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

class QLockFile;

namespace automode::studio {

class Autosaver {
 public:
  /// a design left behind by a studio that ended without closing
  struct Orphan {
    QString folder;
    QByteArray fsm_json;    ///< the .fsm file's bytes
    QString original_file;  ///< the file the design was opened from or saved to; empty if none
    QDateTime saved;        ///< when it was autosaved
    QString session_record; ///< a C-Human session left running; empty if none
  };

  /// <root> defaults to the application's data folder + "/autosave"
  explicit Autosaver(const QString& root = defaultRoot());
  /// a clean end: waits for the last write, then removes this studio's folder (unless kept)
  ~Autosaver();
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  static QString defaultRoot();
  QString folder() const { return folder_; }

  /// queues the design for writing; a newer call replaces a write not yet started
  void save(QByteArray fsm_json, const QString& original_file);
  /// nothing to recover (saved, discarded or empty): removes the autosaved design
  void clear();
  /// the record of the running C-Human session, to offer its resumption; empty once it ended
  void setSessionRecord(const QString& path);
  /// the folder outlives this studio and is offered on the next start (a C-Human session left running)
  void keepFolder() { keep_ = true; }
  /// blocks until every queued write is on disk (tests, and before a clean end)
  void flush();
  /// the last write's error, empty when it succeeded
  QString lastError() const;
  /// the longest time save() and clear() held the calling (GUI) thread, in microseconds
  qint64 maxCallerMicros() const { return max_caller_us_; }
  /// writes done so far
  int writes() const;

  /// Designs of studios that ended without closing (their lock is stale), newest first.
  static QList<Orphan> orphans(const QString& root = defaultRoot());
  /// removes an orphan's folder once its design was recovered or declined
  static void discard(const Orphan& orphan);

 private:
  struct Job {
    bool clear = false;
    QByteArray fsm_json;
    QString original_file;
  };
  void run();
  void write(const Job& job);
  void writeSession(const QString& path);
  void noteCaller(qint64 us);

  QString folder_;
  std::unique_ptr<QLockFile> lock_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Job> pending_;
  std::optional<QString> pending_session_;
  bool busy_ = false;
  bool quit_ = false;
  bool keep_ = false;
  int writes_ = 0;
  QString error_;
  qint64 max_caller_us_ = 0;
  std::thread worker_;
};

}  // namespace automode::studio
