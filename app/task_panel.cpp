#include "app/task_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "tasks/task_catalog.h"
#include "views/arena_view.h"

namespace automode::studio {

TaskPanel::TaskPanel(QWidget* parent) : QWidget(parent) {
  choice_ = new QComboBox;
  for (const std::string& id : builtin_task_ids()) choice_->addItem(QString::fromStdString(id));
  open_ = new QPushButton(tr("Open task file…"));
  error_ = new QLabel;
  error_->setStyleSheet("color: #b00020");
  error_->setWordWrap(true);
  error_->hide();
  description_ = new QPlainTextEdit;
  description_->setReadOnly(true);
  description_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  preview_ = new views::ArenaView;
  preview_->setMinimumSize(220, 220);

  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Task")));
  row->addWidget(choice_, 1);
  row->addWidget(open_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(error_);
  layout->addWidget(preview_, 1);
  layout->addWidget(description_, 1);

  connect(choice_, &QComboBox::activated, this, [this](int index) { userSelect(choice_->itemText(index)); });
  connect(open_, &QPushButton::clicked, this, &TaskPanel::openFile);
}

QString TaskPanel::taskId() const { return world_ ? QString::fromStdString(world_->task.id) : QString(); }

void TaskPanel::showError(const QString& message) {
  error_->setText(message);
  error_->show();
}

void TaskPanel::setLocked(const QString& reason) {
  lock_reason_ = reason;
  choice_->setEnabled(reason.isEmpty());
  open_->setEnabled(reason.isEmpty());
  const QString tip = reason.isEmpty() ? QString() : tr("The task is fixed: %1").arg(reason);
  choice_->setToolTip(tip);
  open_->setToolTip(tip);
}

void TaskPanel::userSelect(const QString& name_or_file) {
  const QString current = taskId();
  if (name_or_file.compare(current, Qt::CaseInsensitive) != 0 && guard_ && !guard_(name_or_file)) {
    const int index = choice_->findText(current, Qt::MatchFixedString);
    if (index >= 0) choice_->setCurrentIndex(index);  // the combo shows what is still loaded
    return;
  }
  selectTask(name_or_file);
}

bool TaskPanel::selectTask(const QString& name_or_file, QString* error) {
  if (!lock_reason_.isEmpty() && name_or_file.compare(taskId(), Qt::CaseInsensitive) != 0) {
    const QString message = tr("Cannot change the task to %1: %2").arg(name_or_file, lock_reason_);
    showError(message);
    if (error) *error = message;
    return false;
  }
  const std::string name = name_or_file.toStdString();
  auto task = find_task(name);
  auto text = task ? find_task_text(name) : Expected<std::string>(Error{task.error().message});
  if (!task || !text) {
    const QString message = QString::fromStdString(!task ? task.error().message : text.error().message);
    showError(message);
    if (error) *error = message;
    return false;
  }
  error_->hide();
  world_ = std::make_shared<const World>(*task);
  task_text_ = QString::fromStdString(*text);
  const int index = choice_->findText(name_or_file, Qt::MatchFixedString);  // ids are case-insensitive
  if (index >= 0) {
    choice_->setCurrentIndex(index);
  } else {  // a file: list it so the combo shows what is loaded
    choice_->addItem(name_or_file);
    choice_->setCurrentIndex(choice_->count() - 1);
  }
  description_->setPlainText(QString::fromStdString(describe_task(world_->task)));
  preview_->setWorld(world_);
  emit taskChanged(world_);
  return true;
}

void TaskPanel::openFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a task file"), QString(), tr("Task files (*.json)"));
  if (!path.isEmpty()) userSelect(path);
}

}  // namespace automode::studio
