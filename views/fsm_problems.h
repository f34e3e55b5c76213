#pragma once
/// The FSM editor's problems list: every violation of the paper's limits at once (more than 4
/// states, more than 4 transitions out of a state, self-loops, values outside their ranges,
/// missing parameters, no initial state) and warnings (states no path from S0 reaches), from
/// core's fsm_problems. It lists the document's problems, or, while the FSM string being typed
/// does not read (the text pane shows its first error), every problem of that string, read
/// leniently so that one error does not hide the next. Clicking a problem asks to select its
/// state or transition. It hides itself while there is no problem.
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

#include "core/fsm/fsm_validator.h"

class QLabel;
class QListWidget;

namespace automode::views {

class FsmDocument;
class FsmTextPane;

/// Every problem of an FSM string, read leniently (unknown tokens, values outside the design
/// space and counts past the paper's limits are read, then reported); a string that does not read
/// even so gives the reader's one error.
std::vector<FsmIssue> text_problems(const QString& text);

class FsmProblems : public QWidget {
  Q_OBJECT

 public:
  FsmProblems(FsmDocument* document, FsmTextPane* text, QWidget* parent = nullptr);

  /// what is listed, in order (errors first)
  const std::vector<FsmIssue>& problems() const { return problems_; }
  /// true while the problems are those of the text being typed rather than of the document
  bool showsText() const { return of_text_; }
  QListWidget* list() const { return list_; }

 signals:
  /// a problem was clicked; state / edge as in FsmIssue (edge -1: the state; state -1: the FSM).
  /// from_text: the indices are those of the string being typed, not of the document
  void problemActivated(int state, int edge, bool from_text);
  /// after every update, with the number of errors and of warnings
  void countsChanged(int errors, int warnings);

 private:
  void refresh();
  void display(std::vector<FsmIssue> problems, bool of_text);

  FsmDocument* document_;
  FsmTextPane* text_;
  QLabel* title_;
  QListWidget* list_;
  std::vector<FsmIssue> problems_;
  bool of_text_ = false;
};

}  // namespace automode::views
