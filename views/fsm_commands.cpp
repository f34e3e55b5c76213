#include "views/fsm_commands.h"

#include <algorithm>
#include <utility>

#include "core/modules/module_registry.h"
#include "views/fsm_defaults.h"

namespace automode::views {

namespace {

QString state_name(int i) { return QString("S%1").arg(i); }
QString edge_name(int i, int j) { return QString("S%1 edge %2").arg(i).arg(j); }

}  // namespace

FsmCommand::FsmCommand(FsmDocument* document, const QString& text) : document_(document) { setText(text); }

void remove_state(FsmSnapshot& snapshot, int state) {
  auto& states = snapshot.fsm.states;
  states.erase(states.begin() + state);
  if (state < snapshot.positions.size()) snapshot.positions.remove(state);
  auto& routes = snapshot.routes;
  if (state < routes.size()) routes.remove(state);
  for (int i = 0; i < static_cast<int>(states.size()); ++i) {
    auto& edges = states[i].edges;
    // the routes follow their edges
    for (int j = static_cast<int>(edges.size()) - 1; j >= 0; --j)
      if (edges[j].target == state) {
        edges.erase(edges.begin() + j);
        if (i < routes.size() && j < routes[i].size()) routes[i].remove(j);
      }
    for (PfsmEdge& e : edges)
      if (e.target > state) --e.target;
  }
}

void swap_states(FsmSnapshot& snapshot, int a, int b) {
  if (a == b) return;
  auto& states = snapshot.fsm.states;
  std::swap(states[a], states[b]);
  if (a < snapshot.positions.size() && b < snapshot.positions.size())
    std::swap(snapshot.positions[a], snapshot.positions[b]);
  auto& routes = snapshot.routes;
  if (std::max(a, b) >= routes.size()) routes.resize(std::max(a, b) + 1);
  std::swap(routes[a], routes[b]);
  for (PfsmState& s : states)
    for (PfsmEdge& e : s.edges) {
      if (e.target == a) e.target = b;
      else if (e.target == b) e.target = a;
    }
}

// ---- states

AddStateCommand::AddStateCommand(FsmDocument* document, int behaviour, QPointF position)
    : FsmCommand(document, QObject::tr("Add state")), behaviour_(behaviour), position_(position) {}

void AddStateCommand::redo() {
  data().fsm.states.push_back(PfsmState{behaviour_, default_behaviour_parameters(behaviour_), {}});
  data().positions.push_back(position_);
  notify();
}

void AddStateCommand::undo() {
  data().fsm.states.pop_back();
  data().positions.pop_back();
  notify();
}

RemoveStateCommand::RemoveStateCommand(FsmDocument* document, int state)
    : FsmCommand(document, QObject::tr("Remove %1").arg(state_name(state))), state_(state), before_(data()) {}

void RemoveStateCommand::redo() {
  remove_state(data(), state_);
  notify();
}

void RemoveStateCommand::undo() {
  data() = before_;
  notify();
}

MoveStateCommand::MoveStateCommand(FsmDocument* document, int state, QPointF to)
    : FsmCommand(document, QObject::tr("Move %1").arg(state_name(state))), state_(state),
      from_(data().positions[state]), to_(to) {}

void MoveStateCommand::redo() {
  data().positions[state_] = to_;
  notify();
}

void MoveStateCommand::undo() {
  data().positions[state_] = from_;
  notify();
}

SetBehaviourCommand::SetBehaviourCommand(FsmDocument* document, int state, int behaviour)
    : FsmCommand(document, QObject::tr("Set behaviour of %1").arg(state_name(state))), state_(state),
      old_(data().fsm.states[state]), behaviour_(behaviour) {}

void SetBehaviourCommand::redo() {
  PfsmState& s = data().fsm.states[state_];
  s.behaviour = behaviour_;
  s.params = default_behaviour_parameters(behaviour_);
  notify();
}

void SetBehaviourCommand::undo() {
  PfsmState& s = data().fsm.states[state_];
  s.behaviour = old_.behaviour;
  s.params = old_.params;
  notify();
}

// ---- parameters

SetParameterCommand::SetParameterCommand(FsmDocument* document, int state, int edge, const QString& flag,
                                         double value)
    : FsmCommand(document, QObject::tr("Set %1 of %2").arg(flag, edge < 0 ? state_name(state) : edge_name(state, edge))),
      state_(state), edge_(edge), flag_(flag.toStdString()), value_(value), serial_(document->mergeSerial()) {
  old_ = params().get(flag_);
}

ModuleParams& SetParameterCommand::params() {
  PfsmState& s = data().fsm.states[state_];
  return edge_ < 0 ? s.params : s.edges[edge_].params;
}

void SetParameterCommand::apply(std::optional<double> value) {
  ModuleParams& p = params();
  if (value) {
    p.set(flag_, *value);
  } else {
    std::erase_if(p.values, [this](const auto& kv) { return kv.first == flag_; });
  }
  notify();
}

void SetParameterCommand::redo() { apply(value_); }
void SetParameterCommand::undo() { apply(old_); }

bool SetParameterCommand::mergeWith(const QUndoCommand* other) {
  if (other->id() != id()) return false;
  const auto* next = static_cast<const SetParameterCommand*>(other);
  if (next->state_ != state_ || next->edge_ != edge_ || next->flag_ != flag_ || next->serial_ != serial_) return false;
  value_ = next->value_;
  // dragged back to where it started: the step disappears
  setObsolete(old_ && *old_ == value_);
  return true;
}

// ---- edges

AddEdgeCommand::AddEdgeCommand(FsmDocument* document, int from, int to, int condition)
    : FsmCommand(document, QObject::tr("Add transition %1 → %2").arg(state_name(from), state_name(to))), from_(from),
      edge_{to, condition, default_condition_parameters(condition)} {}

void AddEdgeCommand::redo() {
  data().fsm.states[from_].edges.push_back(edge_);
  notify();
}

void AddEdgeCommand::undo() {
  data().fsm.states[from_].edges.pop_back();
  notify();
}

RemoveEdgeCommand::RemoveEdgeCommand(FsmDocument* document, int state, int edge)
    : FsmCommand(document, QObject::tr("Remove %1").arg(edge_name(state, edge))), state_(state), edge_(edge),
      removed_(data().fsm.states[state].edges[edge]) {}

void RemoveEdgeCommand::redo() {
  auto& edges = data().fsm.states[state_].edges;
  edges.erase(edges.begin() + edge_);
  routes_before_ = data().routes;
  if (state_ < data().routes.size() && edge_ < data().routes[state_].size()) data().routes[state_].remove(edge_);
  notify();
}

void RemoveEdgeCommand::undo() {
  auto& edges = data().fsm.states[state_].edges;
  edges.insert(edges.begin() + edge_, removed_);
  data().routes = routes_before_;
  notify();
}

SetConditionCommand::SetConditionCommand(FsmDocument* document, int state, int edge, int condition)
    : FsmCommand(document, QObject::tr("Set condition of %1").arg(edge_name(state, edge))), state_(state), edge_(edge),
      old_(data().fsm.states[state].edges[edge]), new_(old_) {
  new_.condition = condition;
  new_.params = default_condition_parameters(condition);
}

void SetConditionCommand::redo() {
  data().fsm.states[state_].edges[edge_] = new_;
  notify();
}

void SetConditionCommand::undo() {
  data().fsm.states[state_].edges[edge_] = old_;
  notify();
}

SetEdgeTargetCommand::SetEdgeTargetCommand(FsmDocument* document, int state, int edge, int target)
    : FsmCommand(document, QObject::tr("Set target of %1").arg(edge_name(state, edge))), state_(state), edge_(edge),
      old_(data().fsm.states[state].edges[edge].target), new_(target) {}

void SetEdgeTargetCommand::redo() {
  data().fsm.states[state_].edges[edge_].target = new_;
  notify();
}

void SetEdgeTargetCommand::undo() {
  data().fsm.states[state_].edges[edge_].target = old_;
  notify();
}

MakeInitialCommand::MakeInitialCommand(FsmDocument* document, int state)
    : FsmCommand(document, QObject::tr("Make %1 initial").arg(state_name(state))), state_(state) {}

void MakeInitialCommand::redo() {
  swap_states(data(), 0, state_);
  notify();
}

void MakeInitialCommand::undo() { redo(); }

// ---- whole FSM

ReplaceFsmCommand::ReplaceFsmCommand(FsmDocument* document, FsmSnapshot after, const QString& text)
    : FsmCommand(document, text), before_(data()), after_(std::move(after)) {}

void ReplaceFsmCommand::redo() {
  data() = after_;
  notify();
}

void ReplaceFsmCommand::undo() {
  data() = before_;
  notify();
}

AutoLayoutCommand::AutoLayoutCommand(FsmDocument* document, QVector<QPointF> positions,
                                     QVector<QVector<EdgeRouteHint>> routes)
    : FsmCommand(document, QObject::tr("Auto layout")), before_(data().positions), after_(std::move(positions)),
      routes_before_(data().routes), routes_after_(std::move(routes)) {}

void AutoLayoutCommand::redo() {
  data().positions = after_;
  data().routes = routes_after_;
  notify();
}

void AutoLayoutCommand::undo() {
  data().positions = before_;
  data().routes = routes_before_;
  notify();
}

}  // namespace automode::views
