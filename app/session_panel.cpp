#include "app/session_panel.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QTimer>
#include <QVBoxLayout>

#include "app/duration_format.h"
#include "simulation/design.h"

namespace automode::studio {

namespace {
// a file-name-safe form of a task id or a designer's name
QString file_safe(QString s) {
  s = s.trimmed();
  s.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "_");
  return s.isEmpty() ? QStringLiteral("unnamed") : s;
}
}  // namespace

QString SessionPanel::defaultRecordPath(const QString& task_id, const QString& designer, const QDateTime& when) {
  return QStringLiteral("runs/sessions/%1-%2-%3.jsonl")
      .arg(file_safe(task_id), file_safe(designer), when.toString("yyyyMMdd-HHmmss"));
}

SessionPanel::SessionPanel(QWidget* parent) : QWidget(parent), timer_(new QTimer(this)) {
  designer_ = new QLineEdit;
  designer_->setObjectName("designer");
  designer_->setPlaceholderText(tr("designer's name"));
  path_ = new QLineEdit;
  path_->setObjectName("recordPath");
  choose_ = new QPushButton(tr("…"));
  choose_->setToolTip(tr("Choose the session file"));
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(path_, 1);
  path_row->addWidget(choose_);
  auto* form = new QFormLayout;
  form->addRow(tr("Designer"), designer_);
  form->addRow(tr("Record"), path_row);

  start_ = new QPushButton(tr("Start session"));
  start_->setObjectName("start");
  resume_ = new QPushButton(tr("Resume…"));
  resume_->setObjectName("resume");
  submit_ = new QPushButton(tr("Submit design"));
  submit_->setObjectName("submit");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(resume_);
  buttons->addWidget(submit_);

  countdown_ = new QLabel;
  countdown_->setObjectName("countdown");
  QFont big = countdown_->font();
  big.setPointSizeF(big.pointSizeF() * 2);
  big.setStyleHint(QFont::Monospace);
  countdown_->setFont(big);
  countdown_->setAlignment(Qt::AlignCenter);
  state_label_ = new QLabel;
  state_label_->setObjectName("state");
  state_label_->setAlignment(Qt::AlignCenter);
  counts_ = new QLabel;
  counts_->setObjectName("counts");
  counts_->setAlignment(Qt::AlignCenter);
  status_ = new QLabel;
  status_->setObjectName("status");
  status_->setWordWrap(true);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(countdown_);
  layout->addWidget(state_label_);
  layout->addWidget(counts_);
  layout->addWidget(status_);
  layout->addStretch(1);

  timer_->setInterval(1000);
  connect(timer_, &QTimer::timeout, this, &SessionPanel::refreshCountdown);
  connect(start_, &QPushButton::clicked, this, [this] { startSession(); });
  connect(resume_, &QPushButton::clicked, this, &SessionPanel::chooseResume);
  connect(submit_, &QPushButton::clicked, this, &SessionPanel::confirmAndSubmit);
  connect(choose_, &QPushButton::clicked, this, &SessionPanel::chooseFile);
  connect(path_, &QLineEdit::textEdited, this, [this] { path_edited_ = true; });
  connect(designer_, &QLineEdit::textChanged, this, &SessionPanel::refreshDefaultPath);
  refreshDefaultPath();
  setState(State::NotStarted);
}

SessionPanel::~SessionPanel() = default;

void SessionPanel::setTaskId(const QString& task_id) {
  task_id_ = task_id;
  refreshDefaultPath();
  setState(state_);
}

void SessionPanel::setTaskText(const QString& task_json) { task_text_ = task_json; }

void SessionPanel::setCurrentDesign(const QString& canonical) {
  design_ = canonical;
  setState(state_);
}

void SessionPanel::setDesigner(const QString& name) { designer_->setText(name); }

void SessionPanel::setRecordPath(const QString& path) {
  path_->setText(path);
  path_edited_ = true;
}

QString SessionPanel::recordPath() const { return record_ ? QString::fromStdString(record_->path()) : path_->text(); }

void SessionPanel::refreshDefaultPath() {
  if (!path_edited_) path_->setText(defaultRecordPath(task_id_, designer_->text(), QDateTime::currentDateTime()));
}

bool SessionPanel::startSession() {
  if (state_ == State::Running) {
    showError(tr("a session is already running"));
    return false;
  }
  if (task_id_.isEmpty()) {
    showError(tr("choose a task first"));
    return false;
  }
  if (designer_->text().trimmed().isEmpty()) {
    showError(tr("enter the designer's name"));
    return false;
  }
  refreshDefaultPath();  // a fresh timestamp for a default file
  auto rec = SessionRecord::create(path_->text().trimmed().toStdString(), task_id_.toStdString(),
                                   designer_->text().trimmed().toStdString(), budget_s_, clock_, task_text_.toStdString());
  if (!rec) {
    showError(QString::fromStdString(rec.error().message));
    return false;
  }
  record_.emplace(std::move(*rec));
  edits_ = tests_ = 0;
  status_->clear();
  setState(State::Running);
  timer_->start();
  emit sessionStarted(QString::fromStdString(record_->path()));
  if (!design_.isEmpty()) recordEdit(design_);  // the FSM the designer starts from
  return true;
}

bool SessionPanel::resumeSession(const QString& path) {
  if (state_ == State::Running) {
    showError(tr("a session is already running"));
    return false;
  }
  auto summary = SessionRecord::read(path.toStdString());
  if (!summary) {
    showError(QString::fromStdString(summary.error().message));
    return false;
  }
  auto rec = SessionRecord::resume(path.toStdString(), clock_);
  if (!rec) {
    showError(QString::fromStdString(rec.error().message));
    return false;
  }
  record_.emplace(std::move(*rec));
  edits_ = summary->edits;
  tests_ = static_cast<int>(summary->tests.size());
  task_id_ = QString::fromStdString(summary->task_id);
  designer_->setText(QString::fromStdString(summary->designer));
  path_->setText(path);
  path_edited_ = true;
  status_->setText(tr("Resumed at %1 of the session").arg(format_hms(record_->elapsed_s())));
  setState(State::Running);
  timer_->start();
  emit sessionStarted(path);
  return true;
}

bool SessionPanel::submit() {
  if (state_ != State::Running || !record_) {
    showError(tr("no running session to submit"));
    return false;
  }
  auto design = parse_design(design_.trimmed().toStdString());
  if (!design || design->kind != Design::Kind::Fsm) {
    showError(design ? tr("the design to submit must be an FSM")
                     : tr("the design does not parse: %1").arg(QString::fromStdString(design.error().message)));
    return false;
  }
  const QString fsm = design_.trimmed();
  recordEdit(fsm);  // the submitted FSM is also the last one tried
  final_remaining_s_ = record_->remaining_s();
  auto w = record_->submit(fsm.toStdString());
  if (!w) {
    showError(QString::fromStdString(w.error().message));
    return false;
  }
  timer_->stop();
  status_->setText(tr("Submitted to %1").arg(QString::fromStdString(record_->path())));
  setState(State::Submitted);
  emit submitted(fsm);
  return true;
}

void SessionPanel::confirmAndSubmit() {
  const auto answer = QMessageBox::question(this, tr("Submit the design"),
                                            tr("Submit the current FSM as the design of this session? "
                                               "The session ends and the record is closed."));
  if (answer == QMessageBox::Yes) submit();
}

void SessionPanel::recordEdit(const QString& canonical) {
  if (state_ != State::Running || !record_ || canonical.trimmed().isEmpty()) return;
  auto w = record_->record_edit(canonical.trimmed().toStdString());
  if (!w) return showError(QString::fromStdString(w.error().message));
  if (*w) ++edits_;
  setState(state_);
}

void SessionPanel::recordTest(const SeedTestResult& result) {
  if (state_ != State::Running || !record_) return;
  SessionTest t;
  t.design = result.design.toStdString();
  t.seeds.assign(result.seeds.begin(), result.seeds.end());
  t.scores = result.scores;
  t.mean = result.mean;
  t.median = result.median;
  auto w = record_->record_test(t);
  if (!w) return showError(QString::fromStdString(w.error().message));
  ++tests_;
  setState(state_);
}

QString SessionPanel::countdownText() const {
  switch (state_) {
    case State::NotStarted: return format_hms(budget_s_);
    case State::Running: return format_hms(record_->remaining_s());
    case State::Submitted: return format_hms(final_remaining_s_);
  }
  return {};
}

void SessionPanel::refreshCountdown() {
  countdown_->setText(countdownText());
  const bool over = state_ == State::Running && record_->over_budget();
  countdown_->setStyleSheet(over ? "color: #c0392b;" : "");
  if (state_ == State::Running) state_label_->setText(over ? tr("Running — over the budget: submit now") : tr("Running"));
}

void SessionPanel::setState(State s) {
  const bool changed = s != state_;
  state_ = s;
  const bool running = s == State::Running;
  start_->setEnabled(!running && !task_id_.isEmpty());
  resume_->setEnabled(!running);
  submit_->setEnabled(running && !design_.trimmed().isEmpty());
  designer_->setEnabled(!running);
  path_->setEnabled(!running);
  choose_->setEnabled(!running);
  switch (s) {
    case State::NotStarted: state_label_->setText(tr("Not started")); break;
    case State::Running: state_label_->setText(tr("Running")); break;
    case State::Submitted: state_label_->setText(tr("Submitted")); break;
  }
  counts_->setText(s == State::NotStarted ? QString() : tr("%1 FSMs tried, %2 tests").arg(edits_).arg(tests_));
  refreshCountdown();
  if (changed) emit stateChanged(s);
}

void SessionPanel::showError(const QString& message) {
  status_->setText(message);
  emit errorOccurred(message);
}

void SessionPanel::chooseFile() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Session record"), path_->text(),
                                                    tr("Session records (*.jsonl)"), nullptr,
                                                    QFileDialog::DontConfirmOverwrite);
  if (!path.isEmpty()) setRecordPath(path);
}

void SessionPanel::chooseResume() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Resume a session"), QStringLiteral("runs/sessions"),
                                                    tr("Session records (*.jsonl)"));
  if (!path.isEmpty()) resumeSession(path);
}

}  // namespace automode::studio
