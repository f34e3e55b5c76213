#pragma once
/// The FSM string under the graph, kept in sync both ways: every change of the document rewrites
/// the text (canonical, or the paper's named dialect with the toggle); typing a string parses it
/// after a pause and, if it reads, replaces the FSM in one undo step. An error is shown below the
/// text and the token it names is highlighted; the document is left unchanged.
#include <QString>
#include <QWidget>

class QCheckBox;
class QLabel;
class QPlainTextEdit;
class QTimer;

namespace automode::views {

class FsmDocument;

class FsmTextPane : public QWidget {
  Q_OBJECT

 public:
  explicit FsmTextPane(FsmDocument* document, QWidget* parent = nullptr);

  /// pause after the last keystroke before the text is applied
  static constexpr int kDebounceMs = 500;

  QPlainTextEdit* editor() const { return edit_; }
  QCheckBox* namedToggle() const { return named_; }
  QTimer* debounceTimer() const { return timer_; }

  bool namedDialect() const;
  /// shows the paper's named dialect (true) or the canonical string (false)
  void setNamedDialect(bool named);

  /// parses the text now (what the debounce timer does when it fires); true when the text reads
  /// (the document then holds it), false with errorMessage() set otherwise
  bool applyNow();

  /// the reader's message for the current text, empty when it reads
  QString errorMessage() const { return error_; }
  /// the text highlighted as the error's place (the named token, with its value), empty if none
  QString highlightedText() const;

 signals:
  /// the text replaced the document's FSM
  void applied();
  /// the text was checked and does not read (message), or its error went (empty message)
  void errorChanged(const QString& message);

 private:
  void documentChanged();
  void textEdited();
  void showError(const QString& message);
  void clearError();
  void writeText();

  FsmDocument* document_;
  QPlainTextEdit* edit_;
  QCheckBox* named_;
  QLabel* error_label_;
  QTimer* timer_;
  QString error_;
  int highlight_start_ = -1;
  int highlight_length_ = 0;
  bool writing_ = false;   // the pane itself is setting the text
  bool applying_ = false;  // the pane itself is changing the document
};

/// Character range [start, start + length) of the 1-based token `index` of text (whitespace
/// separated), extended over the next token when `with_value` names it; length 0 if absent.
struct TextRange {
  int start = -1;
  int length = 0;
};
TextRange token_range(const QString& text, int index, const QString& with_value = {});

/// The range an FSM reader message points at: "token N 'flag': ..., got 'value'" names token N
/// (and its value, when the message quotes the token that follows); length 0 when it names none.
TextRange error_range(const QString& text, const QString& message);

}  // namespace automode::views
