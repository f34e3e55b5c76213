#pragma once
/// The undo steps of the FSM editor, one QUndoCommand per kind of edit of an FsmDocument.
/// FsmDocument checks the arguments and the paper's limits before pushing; commands only apply.
#include <optional>
#include <string>

#include <QPointF>
#include <QString>
#include <QUndoCommand>

#include "core/fsm/pfsm.h"
#include "views/fsm_document.h"

namespace automode::views {

/// Base: access to the document's data; every redo/undo ends with the document's changed().
class FsmCommand : public QUndoCommand {
 public:
  FsmCommand(FsmDocument* document, const QString& text);

 protected:
  FsmSnapshot& data() { return document_->data_; }
  void notify() { emit document_->changed(); }
  FsmDocument* document_;
};

/// Removes state and every edge into it; later states and targets shift down by one.
void remove_state(FsmSnapshot& snapshot, int state);
/// Swaps states a and b: their data, their positions, and every target naming them.
void swap_states(FsmSnapshot& snapshot, int a, int b);

class AddStateCommand : public FsmCommand {
 public:
  AddStateCommand(FsmDocument* document, int behaviour, QPointF position);
  void redo() override;
  void undo() override;

 private:
  int behaviour_;
  QPointF position_;
};

class RemoveStateCommand : public FsmCommand {
 public:
  RemoveStateCommand(FsmDocument* document, int state);
  void redo() override;
  void undo() override;

 private:
  int state_;
  FsmSnapshot before_;  // renumbering touches many edges: restore wholesale
};

class MoveStateCommand : public FsmCommand {
 public:
  MoveStateCommand(FsmDocument* document, int state, QPointF to);
  void redo() override;
  void undo() override;

 private:
  int state_;
  QPointF from_, to_;
};

class SetBehaviourCommand : public FsmCommand {
 public:
  SetBehaviourCommand(FsmDocument* document, int state, int behaviour);
  void redo() override;
  void undo() override;

 private:
  int state_;
  PfsmState old_;
  int behaviour_;
};

/// A parameter of a state (edge = -1) or of an edge; successive values of the same parameter
/// merge into one step while the document's merge serial stays the same.
class SetParameterCommand : public FsmCommand {
 public:
  static constexpr int kId = 0x46534d50;  // "FSMP"
  SetParameterCommand(FsmDocument* document, int state, int edge, const QString& flag, double value);
  void redo() override;
  void undo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ModuleParams& params();
  void apply(std::optional<double> value);
  int state_, edge_;
  std::string flag_;
  std::optional<double> old_;
  double value_;
  int serial_;
};

class AddEdgeCommand : public FsmCommand {
 public:
  AddEdgeCommand(FsmDocument* document, int from, int to, int condition);
  void redo() override;
  void undo() override;

 private:
  int from_;
  PfsmEdge edge_;
};

class RemoveEdgeCommand : public FsmCommand {
 public:
  RemoveEdgeCommand(FsmDocument* document, int state, int edge);
  void redo() override;
  void undo() override;

 private:
  int state_, edge_;
  PfsmEdge removed_;
  QVector<QVector<EdgeRouteHint>> routes_before_;
};

class SetConditionCommand : public FsmCommand {
 public:
  SetConditionCommand(FsmDocument* document, int state, int edge, int condition);
  void redo() override;
  void undo() override;

 private:
  int state_, edge_;
  PfsmEdge old_, new_;
};

class SetEdgeTargetCommand : public FsmCommand {
 public:
  SetEdgeTargetCommand(FsmDocument* document, int state, int edge, int target);
  void redo() override;
  void undo() override;

 private:
  int state_, edge_;
  int old_, new_;
};

class MakeInitialCommand : public FsmCommand {
 public:
  MakeInitialCommand(FsmDocument* document, int state);
  void redo() override;
  void undo() override;  // a swap is its own inverse

 private:
  int state_;
};

/// Replaces the whole FSM and its positions (a string typed or imported).
class ReplaceFsmCommand : public FsmCommand {
 public:
  ReplaceFsmCommand(FsmDocument* document, FsmSnapshot after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  FsmSnapshot before_, after_;
};

/// New positions for every state and Graphviz's routes of the transitions (automatic layout).
class AutoLayoutCommand : public FsmCommand {
 public:
  AutoLayoutCommand(FsmDocument* document, QVector<QPointF> positions, QVector<QVector<EdgeRouteHint>> routes);
  void redo() override;
  void undo() override;

 private:
  QVector<QPointF> before_, after_;
  QVector<QVector<EdgeRouteHint>> routes_before_, routes_after_;
};

}  // namespace automode::views
