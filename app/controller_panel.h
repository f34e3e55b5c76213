#pragma once
/// The U-Human loop in the studio (design-methods.md §10): a controller project made by
/// `automode controller new`, rebuilt with CMake in the background, reloaded and played in the
/// arena with the objective value. Every build and every watched run is listed with its time and
/// appended to the project's log.jsonl (the file its run.sh writes).
#include <QElapsedTimer>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>
#include <QWidget>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace automode::studio {

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControllerPanel(QWidget* parent = nullptr);
  ~ControllerPanel() override;

  /// a project directory (with CMakeLists.txt) or a built library (.so); a project's build/libX.so
  /// selects the project
  void setProject(const QString& path);
  QString project() const;
  /// the library the project builds (build/lib*.so), or the .so itself; empty if none yet
  QString library() const;
  bool building() const { return process_.state() != QProcess::NotRunning; }
  /// the panel's log lines, oldest first
  QStringList log() const { return log_; }

 public slots:
  /// configures if needed, then builds; on success plays the new library
  bool build();
  /// plays the current library (the arena reloads it: every run starts a fresh controller process)
  bool play();
  /// called with the arena's results: appended to the log
  void recordRun(quint64 seed, double score);
  void recordFailure(const QString& message);

 signals:
  /// "controller:" + the library path, for the arena and the tests
  void designRequested(const QString& design);
  void buildFinished(bool ok);

 private:
  void startStep(const QStringList& arguments);
  void onStepFinished(int exit_code, QProcess::ExitStatus status);
  void append(const QString& line);
  void logEvent(QJsonObject event);

  QLineEdit* path_;
  QPushButton* build_;
  QPushButton* play_;
  QLabel* status_;
  QPlainTextEdit* output_;
  QProcess process_;
  QElapsedTimer clock_;
  QStringList pending_;  ///< arguments of the build step still to run after configuring
  QStringList log_;
};

}  // namespace automode::studio
