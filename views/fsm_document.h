#pragma once
/// The FSM being edited in the studio: a Pfsm, one canvas position per state, and the undo stack
/// every edit goes through (views/fsm_commands.h). The paper's limits are refused with a message.
#include <QObject>
#include <QPointF>
#include <QString>
#include <QVector>

#include "core/fsm/pfsm.h"
#include "views/fsm_layout.h"

class QUndoStack;

namespace automode::views {

/// How Graphviz drew a transition (its curve, arrow and label), valid while the transition's two
/// states stay where Graphviz put them (`from`, `to`): the transitions of a state the user moves
/// are drawn by the canvas's own rule, the others keep Graphviz's route.
struct EdgeRouteHint {
  EdgeRoute route;
  QPointF from, to;
  bool operator==(const EdgeRouteHint&) const = default;
};

/// What one undo step saves or restores wholesale.
struct FsmSnapshot {
  Pfsm fsm;
  QVector<QPointF> positions;  ///< one per state
  QVector<QVector<EdgeRouteHint>> routes;  ///< [state][edge] as laid out; may be shorter or stale
  bool operator==(const FsmSnapshot&) const = default;
};

class FsmCommand;

class FsmDocument : public QObject {
  Q_OBJECT

 public:
  explicit FsmDocument(QObject* parent = nullptr);
  ~FsmDocument() override;

  const Pfsm& fsm() const { return data_.fsm; }
  const FsmSnapshot& snapshot() const { return data_; }
  int stateCount() const { return static_cast<int>(data_.fsm.states.size()); }
  /// (0, 0) for an index out of range
  QPointF position(int state) const;
  const QVector<QPointF>& positions() const { return data_.positions; }
  /// Graphviz's route of the edge while it is valid (EdgeRouteHint), else nullptr
  const EdgeRoute* edgeRoute(int state, int edge) const;
  /// write_fsm (canonical numeric string); empty while the FSM has no state
  QString canonical() const;
  /// write_fsm_named (the paper's dialect, for display); empty while the FSM has no state
  QString named() const;
  QUndoStack* undoStack() const { return undo_; }
  /// unique to this document (a UUID): a paste knows whether its states come from here
  QString id() const { return id_; }

  // Each edit below is one undo step and returns true, or refuses: returns false, changes
  // nothing and emits refused(message) naming the limit or the bad argument. An edit that
  // changes nothing returns true without an undo step.

  /// appends state stateCount() with the behaviour's default parameters (views/fsm_defaults.h)
  bool addState(int behaviour, QPointF position);
  /// removes the state, its edges and the edges into it; later states and targets shift down by one
  bool removeState(int state);
  /// removeState for several states at once, one step
  bool removeStates(QVector<int> states);
  /// appends states (edge targets are indices of the result, so a state may point at another
  /// appended one) at positions, one step named `what` ("Paste 2 states"); refused past the
  /// paper's limits ("Paste: …" with what is too much) or when the result does not validate
  bool appendStates(const std::vector<PfsmState>& states, const QVector<QPointF>& positions, const QString& what);
  /// a whole drag is one call
  bool moveState(int state, QPointF position);
  /// the parameters become the new behaviour's defaults
  bool setBehaviour(int state, int behaviour);
  /// flag as in the numeric string ("rwm", "att", "rep"); consecutive calls for the same
  /// parameter merge into one undo step until endParameterMerge()
  bool setStateParameter(int state, const QString& flag, double value);
  /// flag "p" or "w"; merges like setStateParameter
  bool setEdgeParameter(int state, int edge, const QString& flag, double value);
  /// appends an edge to from's list with the condition's default parameters
  bool addEdge(int from, int to, int condition);
  bool removeEdge(int state, int edge);
  /// the parameters become the new condition's defaults
  bool setCondition(int state, int edge, int condition);
  bool setEdgeTarget(int state, int edge, int target);
  /// swaps state and state 0 (the initial state), renumbering targets and positions
  bool makeInitial(int state);
  /// replaces everything; positions of the wrong length are replaced by an automatic layout
  bool replaceFsm(const Pfsm& fsm, const QVector<QPointF>& positions = {});
  /// reads an AutoMoDe or paper-dialect string (core/fsm/fsm_reader.h) and replaces the FSM in
  /// one step; positions are kept when the state count is unchanged, else laid out anew. On a
  /// reader error returns false with *error (token named) and changes nothing; emits no refused().
  bool replaceFromString(const QString& text, QString* error = nullptr);
  /// Graphviz layout of the states and of the transitions' labels (views/fsm_layout.h), one step;
  /// false with *error if it fails
  bool autoLayout(QString* error = nullptr);
  /// replaces everything without an undo step and clears the stack (a file just opened);
  /// positions of the wrong length are laid out. An FSM validate_fsm finds errors in is refused
  /// (false, refused(), nothing changed); the empty FSM is accepted (a new design).
  bool reset(const Pfsm& fsm, const QVector<QPointF>& positions = {});
  /// the next parameter change starts a new undo step (end of a slider drag)
  void endParameterMerge() { ++merge_serial_; }
  int mergeSerial() const { return merge_serial_; }

 signals:
  void changed();
  void refused(const QString& message);

 private:
  friend class FsmCommand;
  bool refuse(const QString& message);
  bool validState(int state, const char* what);
  bool validEdge(int state, int edge, const char* what);
  bool checkParameter(const QString& owner, int module_id, bool behaviour, const QString& flag, double value);
  void push(FsmCommand* command);
  /// positions, or Graphviz's when they do not fit fsm, with the routes of Graphviz's layout
  /// when the positions are Graphviz's (a file saved without moving a state)
  FsmSnapshot laidOut(const Pfsm& fsm, const QVector<QPointF>& positions) const;

  FsmSnapshot data_;
  QUndoStack* undo_;
  QString id_;
  int merge_serial_ = 0;
};

}  // namespace automode::views
