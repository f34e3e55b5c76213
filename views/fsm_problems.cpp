#include "views/fsm_problems.h"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>
#include <string>

#include "core/fsm/fsm_reader.h"
#include "views/fsm_document.h"
#include "views/fsm_text_pane.h"

namespace automode::views {

namespace {

constexpr int kStateRole = Qt::UserRole, kEdgeRole = Qt::UserRole + 1;
// enough for any string a person types; the paper's limits are then checked by fsm_problems
constexpr int kLenientLimit = 64;

}  // namespace

std::vector<FsmIssue> text_problems(const QString& text) {
  FsmReadOptions options;
  options.lenient = true;
  options.max_states = options.max_edges = kLenientLimit;
  auto read = read_fsm(text.toStdString(), options);
  if (!read) return {{true, read.error().message, -1, -1}};
  std::vector<FsmIssue> problems = fsm_problems(read->fsm);
  // what only lenient reading let through is an error of the string (the strict reader refuses
  // it); the reader's other warnings repeat what fsm_problems says
  const std::string lenient = " (lenient)";
  for (const std::string& w : read->warnings)
    if (w.size() > lenient.size() && w.ends_with(lenient)) problems.push_back({true, w, -1, -1});
  return problems;
}

FsmProblems::FsmProblems(FsmDocument* document, FsmTextPane* text, QWidget* parent)
    : QWidget(parent), document_(document), text_(text) {
  title_ = new QLabel(this);
  title_->setWordWrap(true);  // a long title must not widen the editor's minimum
  list_ = new QListWidget(this);
  list_->setWordWrap(true);
  list_->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
  list_->setToolTip(tr("Every way the design leaves the paper's design space; click one to select its state or "
                       "transition"));
  // appearing and going with the problems, it must not change the editor's minimum width (a main
  // window restoring its splitter before the first design is loaded would get another size)
  setMinimumWidth(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(title_);
  layout->addWidget(list_, 1);
  connect(document_, &FsmDocument::changed, this, &FsmProblems::refresh);
  if (text_) connect(text_, &FsmTextPane::errorChanged, this, &FsmProblems::refresh);
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const QVariant state = item->data(kStateRole);
    if (state.isValid()) emit problemActivated(state.toInt(), item->data(kEdgeRole).toInt(), of_text_);
  });
  refresh();
}

void FsmProblems::refresh() {
  if (text_ && !text_->errorMessage().isEmpty()) {
    display(text_problems(text_->editor()->toPlainText()), true);
  } else {
    display(fsm_problems(document_->fsm()), false);
  }
}

void FsmProblems::display(std::vector<FsmIssue> problems, bool of_text) {
  std::stable_sort(problems.begin(), problems.end(),
                   [](const FsmIssue& a, const FsmIssue& b) { return a.error && !b.error; });
  problems_ = std::move(problems);
  of_text_ = of_text;
  list_->clear();
  int errors = 0, warnings = 0;
  const QIcon error_icon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
  const QIcon warning_icon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
  for (const FsmIssue& p : problems_) {
    (p.error ? errors : warnings) += 1;
    auto* item = new QListWidgetItem(p.error ? error_icon : warning_icon, QString::fromStdString(p.message), list_);
    item->setToolTip(QString::fromStdString(p.message));
    if (p.state >= 0) {
      item->setData(kStateRole, p.state);
      item->setData(kEdgeRole, p.edge);
    }
  }
  // nothing to show: the FSM string gets the room (the list comes back with the first problem)
  setVisible(!problems_.empty());
  const QString where = of_text ? tr(" in the FSM string being typed") : QString();
  if (problems_.empty()) title_->setText(tr("Problems: none, the design is in the paper's design space"));
  else title_->setText(tr("Problems%1: %2 error(s), %3 warning(s)").arg(where).arg(errors).arg(warnings));
  emit countsChanged(errors, warnings);
}

}  // namespace automode::views
