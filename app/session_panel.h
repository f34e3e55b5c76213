#pragma once
/// The C-Human design session (design-methods.md §10): the designer starts a session on the task,
/// a countdown shows what is left of the 4 hours, every edit and test goes into the session record
/// (session_record.h), and Submit records the current FSM as the design.
#include <QDateTime>
#include <QWidget>
#include <optional>

#include "app/seed_test_result.h"
#include "experiments/records/session_record.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTimer;

namespace automode::studio {

class SessionPanel : public QWidget {
  Q_OBJECT
 public:
  enum class State { NotStarted, Running, Submitted };
  Q_ENUM(State)

  explicit SessionPanel(QWidget* parent = nullptr);
  ~SessionPanel() override;

  /// the task a new session is on (a built-in id or a task file)
  void setTaskId(const QString& task_id);
  /// the task's JSON as the session should store it; empty: looked up from the task id
  void setTaskText(const QString& task_json);
  /// the design Submit records (canonical FSM string)
  void setCurrentDesign(const QString& canonical);
  void setDesigner(const QString& name);
  void setRecordPath(const QString& path);
  QString recordPath() const;
  /// budget of new sessions in seconds (default 4 h)
  void setBudgetSeconds(double seconds) { budget_s_ = seconds; }
  /// clock of new and resumed sessions (tests inject one); default steady_clock
  void setClock(SessionRecord::Clock clock) { clock_ = std::move(clock); }

  State state() const { return state_; }
  /// the countdown as shown: hh:mm:ss remaining, "−hh:mm:ss" once over the budget
  QString countdownText() const;
  /// the open record (running sessions only)
  const SessionRecord* record() const { return record_ ? &*record_ : nullptr; }

  /// runs/sessions/<task>-<designer>-<yyyyMMdd-HHmmss>.jsonl
  static QString defaultRecordPath(const QString& task_id, const QString& designer, const QDateTime& when);

 public slots:
  /// starts a session with the designer and file fields; false, with the reason shown, if refused
  bool startSession();
  /// reopens an unsubmitted record (after a crash or a pause)
  bool resumeSession(const QString& path);
  /// records the current design as the submitted one, without asking
  bool submit();
  void recordEdit(const QString& canonical);
  void recordTest(const automode::studio::SeedTestResult& result);
  /// redraws the countdown (the 1-s timer calls it)
  void refreshCountdown();

 signals:
  void stateChanged(automode::studio::SessionPanel::State state);
  void sessionStarted(const QString& path);
  void submitted(const QString& fsm);
  /// an action was refused or a write to the record failed (also shown in the panel)
  void errorOccurred(const QString& message);

 private:
  void setState(State s);
  void showError(const QString& message);
  void refreshDefaultPath();
  void chooseFile();
  void chooseResume();
  void confirmAndSubmit();

  std::optional<SessionRecord> record_;
  SessionRecord::Clock clock_;
  State state_ = State::NotStarted;
  double budget_s_ = kSessionBudgetSeconds;
  double final_remaining_s_ = 0;  ///< frozen at the submit
  QString task_id_, task_text_, design_;
  bool path_edited_ = false;

  QLineEdit* designer_;
  QLineEdit* path_;
  QPushButton* choose_;
  QPushButton* start_;
  QPushButton* resume_;
  QPushButton* submit_;
  QLabel* countdown_;
  QLabel* state_label_;
  QLabel* counts_;
  QLabel* status_;
  QTimer* timer_;
  int edits_ = 0, tests_ = 0;
};

}  // namespace automode::studio
