#include "views/fsm_text_pane.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QTextBlock>
#include <QTimer>
#include <QVBoxLayout>

#include "views/fsm_document.h"

namespace automode::views {

TextRange token_range(const QString& text, int index, const QString& with_value) {
  // the starts and ends of the whitespace-separated tokens, as the reader splits them
  QVector<TextRange> tokens;
  int i = 0;
  const int n = static_cast<int>(text.size());
  while (i < n) {
    while (i < n && text[i].isSpace()) ++i;
    if (i >= n) break;
    const int start = i;
    while (i < n && !text[i].isSpace()) ++i;
    tokens.push_back({start, i - start});
  }
  if (index < 1 || index > tokens.size()) return {};
  TextRange range = tokens[index - 1];
  if (!with_value.isEmpty() && index < tokens.size() &&
      text.mid(tokens[index].start, tokens[index].length) == with_value)
    range.length = tokens[index].start + tokens[index].length - range.start;
  return range;
}

TextRange error_range(const QString& text, const QString& message) {
  static const QRegularExpression token_re("token (\\d+) '");
  static const QRegularExpression got_re("got '([^']*)'");
  const auto token = token_re.match(message);
  if (!token.hasMatch()) return {};
  const auto got = got_re.match(message);
  return token_range(text, token.captured(1).toInt(), got.hasMatch() ? got.captured(1) : QString());
}

FsmTextPane::FsmTextPane(FsmDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  edit_ = new QPlainTextEdit(this);
  edit_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  edit_->setPlaceholderText(tr("Type or paste an FSM string, e.g. --nstates 1 --s0 0 --rwm0 50"));
  QFont mono("monospace");
  mono.setStyleHint(QFont::TypeWriter);
  edit_->setFont(mono);
  named_ = new QCheckBox(tr("Paper dialect (named)"), this);
  named_->setToolTip(tr("Show the FSM in the named dialect of the paper's Fig. 2; both dialects are read"));
  error_label_ = new QLabel(this);
  error_label_->setWordWrap(true);
  error_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_label_->setStyleSheet("color: #b00020;");
  error_label_->hide();
  timer_ = new QTimer(this);
  timer_->setSingleShot(true);
  timer_->setInterval(kDebounceMs);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("FSM string"), this));
  top->addStretch(1);
  top->addWidget(named_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addWidget(edit_, 1);
  layout->addWidget(error_label_);

  connect(document_, &FsmDocument::changed, this, &FsmTextPane::documentChanged);
  connect(edit_, &QPlainTextEdit::textChanged, this, &FsmTextPane::textEdited);
  connect(timer_, &QTimer::timeout, this, &FsmTextPane::applyNow);
  connect(named_, &QCheckBox::toggled, this, [this] {
    timer_->stop();
    clearError();
    writeText();
  });
  writeText();
}

bool FsmTextPane::namedDialect() const { return named_->isChecked(); }
void FsmTextPane::setNamedDialect(bool named) { named_->setChecked(named); }

QString FsmTextPane::highlightedText() const {
  if (highlight_start_ < 0 || highlight_length_ <= 0) return {};
  return edit_->toPlainText().mid(highlight_start_, highlight_length_);
}

void FsmTextPane::writeText() {
  writing_ = true;
  edit_->setPlainText(namedDialect() ? document_->named() : document_->canonical());
  writing_ = false;
}

void FsmTextPane::documentChanged() {
  // the pane's own edit keeps the text as typed (the user may be mid-word)
  if (applying_) return;
  timer_->stop();
  clearError();
  writeText();
}

void FsmTextPane::textEdited() {
  if (writing_) return;
  timer_->start();
}

bool FsmTextPane::applyNow() {
  timer_->stop();
  const QString text = edit_->toPlainText();
  if (text.trimmed().isEmpty()) {
    showError(tr("empty FSM string: the document keeps its FSM"));
    return false;
  }
  QString error;
  // a string that reads but that the document refuses has its message in refused()
  const auto catch_refusal =
      connect(document_, &FsmDocument::refused, this, [&error](const QString& message) { error = message; });
  applying_ = true;
  const bool ok = document_->replaceFromString(text, &error);
  applying_ = false;
  disconnect(catch_refusal);
  if (!ok) {
    showError(error);
    return false;
  }
  clearError();
  emit applied();
  return true;
}

void FsmTextPane::showError(const QString& message) {
  error_ = message;
  error_label_->setText(message);
  error_label_->show();
  const TextRange range = error_range(edit_->toPlainText(), message);
  highlight_start_ = range.start;
  highlight_length_ = range.length;
  QList<QTextEdit::ExtraSelection> marks;
  if (range.length > 0) {
    QTextEdit::ExtraSelection mark;
    mark.cursor = QTextCursor(edit_->document());
    mark.cursor.setPosition(range.start);
    mark.cursor.setPosition(range.start + range.length, QTextCursor::KeepAnchor);
    mark.format.setBackground(QColor(255, 205, 210));
    mark.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    mark.format.setUnderlineColor(QColor(176, 0, 32));
    marks << mark;
  }
  edit_->setExtraSelections(marks);
  emit errorChanged(error_);  // also for the same first error: the text, and its other problems, changed
}

void FsmTextPane::clearError() {
  const bool changed = !error_.isEmpty();
  error_.clear();
  error_label_->clear();
  error_label_->hide();
  highlight_start_ = -1;
  highlight_length_ = 0;
  edit_->setExtraSelections({});
  if (changed) emit errorChanged(QString());
}

}  // namespace automode::views
