#include "views/fsm_document.h"

#include <QUndoStack>
#include <QUuid>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_validator.h"
#include "core/fsm/fsm_writer.h"
#include "core/modules/module_registry.h"
#include "views/fsm_commands.h"
#include "views/fsm_layout.h"

namespace automode::views {

namespace {

QString state_name(int i) { return QString("S%1").arg(i); }

}  // namespace

FsmDocument::FsmDocument(QObject* parent)
    : QObject(parent), undo_(new QUndoStack(this)), id_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {}

FsmDocument::~FsmDocument() = default;

QPointF FsmDocument::position(int state) const {
  return state >= 0 && state < data_.positions.size() ? data_.positions[state] : QPointF();
}

const EdgeRoute* FsmDocument::edgeRoute(int state, int edge) const {
  if (state < 0 || state >= data_.routes.size() || edge < 0 || edge >= data_.routes[state].size()) return nullptr;
  if (edge >= static_cast<int>(data_.fsm.states[state].edges.size())) return nullptr;
  const EdgeRouteHint& hint = data_.routes[state][edge];
  const int target = data_.fsm.states[state].edges[edge].target;
  if (hint.route.curve.isEmpty() || target < 0 || target >= stateCount()) return nullptr;
  if (hint.from != data_.positions[state] || hint.to != data_.positions[target]) return nullptr;
  return &hint.route;
}

namespace {

QVector<QVector<EdgeRouteHint>> hints_of(const FsmLayout& layout, const Pfsm& fsm) {
  QVector<QVector<EdgeRouteHint>> hints;
  for (int i = 0; i < layout.routes.size() && i < static_cast<int>(fsm.states.size()); ++i) {
    hints.push_back({});
    for (int j = 0; j < layout.routes[i].size(); ++j) {
      const int t = fsm.states[i].edges[j].target;
      const QPointF to = t >= 0 && t < layout.positions.size() ? layout.positions[t] : QPointF();
      hints.back().push_back({layout.routes[i][j], layout.positions[i], to});
    }
  }
  return hints;
}

}  // namespace

FsmSnapshot FsmDocument::laidOut(const Pfsm& fsm, const QVector<QPointF>& positions) const {
  FsmSnapshot result{fsm, positions, {}};
  const bool fits = positions.size() == static_cast<int>(fsm.states.size());
  if (fsm.states.empty()) return result;
  const FsmLayout layout = layout_fsm(fsm);
  if (!layout.ok()) {
    if (!fits) result.positions = row_layout(static_cast<int>(fsm.states.size()));
    return result;
  }
  if (!fits) result.positions = layout.positions;
  if (result.positions == layout.positions) result.routes = hints_of(layout, fsm);
  return result;
}

QString FsmDocument::canonical() const {
  return data_.fsm.states.empty() ? QString() : QString::fromStdString(write_fsm(data_.fsm));
}

QString FsmDocument::named() const {
  return data_.fsm.states.empty() ? QString() : QString::fromStdString(write_fsm_named(data_.fsm));
}

bool FsmDocument::refuse(const QString& message) {
  emit refused(message);
  return false;
}

bool FsmDocument::validState(int state, const char* what) {
  if (state >= 0 && state < stateCount()) return true;
  return refuse(tr("%1: there is no state %2 (the FSM has %3)").arg(what).arg(state).arg(stateCount()));
}

bool FsmDocument::validEdge(int state, int edge, const char* what) {
  if (!validState(state, what)) return false;
  const int n = static_cast<int>(data_.fsm.states[state].edges.size());
  if (edge >= 0 && edge < n) return true;
  return refuse(tr("%1: %2 has no transition %3 (it has %4)").arg(what, state_name(state)).arg(edge).arg(n));
}

// the parameter must belong to the module and lie in its design-space domain (§5.3)
bool FsmDocument::checkParameter(const QString& owner, int module_id, bool behaviour, const QString& flag,
                                 double value) {
  const ModuleSpec* module = behaviour ? find_behaviour(module_id) : find_condition(module_id);
  const ParameterSpec* spec = module ? module->param(flag.toStdString()) : nullptr;
  if (!spec)
    return refuse(tr("%1: %2 has no parameter '%3'")
                      .arg(owner, module ? QString::fromUtf8(module->label.data(), module->label.size())
                                         : QString("module %1").arg(module_id),
                           flag));
  if (!std::isfinite(value) || !in_design_space(*spec, value))
    return refuse(tr("%1: %2 must be %3, got %4")
                      .arg(owner, QString::fromUtf8(spec->symbol.data(), spec->symbol.size()),
                           QString::fromStdString(describe_domain(*spec)))
                      .arg(value));
  return true;
}

void FsmDocument::push(FsmCommand* command) { undo_->push(command); }

bool FsmDocument::addState(int behaviour, QPointF position) {
  if (!find_behaviour(behaviour)) return refuse(tr("Add state: unknown behaviour id %1").arg(behaviour));
  if (stateCount() >= kMaxStates)
    return refuse(tr("Add state: the paper's design space allows at most %1 states, and this FSM has %2 already")
                      .arg(kMaxStates)
                      .arg(stateCount()));
  push(new AddStateCommand(this, behaviour, position));
  return true;
}

bool FsmDocument::removeState(int state) {
  if (!validState(state, "Remove state")) return false;
  push(new RemoveStateCommand(this, state));
  return true;
}

bool FsmDocument::removeStates(QVector<int> states) {
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  if (states.isEmpty()) return true;
  for (int s : states)
    if (!validState(s, "Remove states")) return false;
  if (states.size() == 1) return removeState(states.front());
  FsmSnapshot after = data_;
  for (auto it = states.rbegin(); it != states.rend(); ++it) remove_state(after, *it);  // highest first
  push(new ReplaceFsmCommand(this, std::move(after), tr("Remove %1 states").arg(states.size())));
  return true;
}

bool FsmDocument::appendStates(const std::vector<PfsmState>& states, const QVector<QPointF>& positions,
                               const QString& what) {
  if (states.empty()) return true;
  if (positions.size() != static_cast<int>(states.size()))
    return refuse(tr("%1: %2 positions for %3 states").arg(what).arg(positions.size()).arg(states.size()));
  const int total = stateCount() + static_cast<int>(states.size());
  if (total > kMaxStates)
    return refuse(tr("%1: the paper's design space allows at most %2 states; this FSM has %3 and %4 more would make %5")
                      .arg(what)
                      .arg(kMaxStates)
                      .arg(stateCount())
                      .arg(states.size())
                      .arg(total));
  FsmSnapshot after = data_;
  for (size_t k = 0; k < states.size(); ++k) {
    after.fsm.states.push_back(states[k]);
    after.positions.push_back(positions[static_cast<int>(k)]);
  }
  for (const FsmIssue& issue : validate_fsm(after.fsm))
    if (issue.error) return refuse(tr("%1: %2").arg(what, QString::fromStdString(issue.message)));
  push(new ReplaceFsmCommand(this, std::move(after), what));
  return true;
}

bool FsmDocument::moveState(int state, QPointF position) {
  if (!validState(state, "Move state")) return false;
  if (data_.positions[state] == position) return true;
  push(new MoveStateCommand(this, state, position));
  return true;
}

bool FsmDocument::setBehaviour(int state, int behaviour) {
  if (!validState(state, "Set behaviour")) return false;
  if (!find_behaviour(behaviour)) return refuse(tr("Set behaviour: unknown behaviour id %1").arg(behaviour));
  if (data_.fsm.states[state].behaviour == behaviour) return true;
  push(new SetBehaviourCommand(this, state, behaviour));
  return true;
}

bool FsmDocument::setStateParameter(int state, const QString& flag, double value) {
  if (!validState(state, "Set parameter")) return false;
  if (!checkParameter(state_name(state), data_.fsm.states[state].behaviour, true, flag, value)) return false;
  if (data_.fsm.states[state].params.get(flag.toStdString()) == value) return true;
  push(new SetParameterCommand(this, state, -1, flag, value));
  return true;
}

bool FsmDocument::setEdgeParameter(int state, int edge, const QString& flag, double value) {
  if (!validEdge(state, edge, "Set parameter")) return false;
  const PfsmEdge& e = data_.fsm.states[state].edges[edge];
  if (!checkParameter(QString("%1 transition %2").arg(state_name(state)).arg(edge), e.condition, false, flag, value))
    return false;
  if (e.params.get(flag.toStdString()) == value) return true;
  push(new SetParameterCommand(this, state, edge, flag, value));
  return true;
}

bool FsmDocument::addEdge(int from, int to, int condition) {
  if (!validState(from, "Add transition") || !validState(to, "Add transition")) return false;
  if (!find_condition(condition)) return refuse(tr("Add transition: unknown condition id %1").arg(condition));
  if (from == to)
    return refuse(tr("Add transition: a self-loop on %1 is not allowed (the FSM string cannot express it: targets "
                     "skip the state itself)")
                      .arg(state_name(from)));
  if (static_cast<int>(data_.fsm.states[from].edges.size()) >= kMaxEdges)
    return refuse(tr("Add transition: the paper's design space allows at most %1 outgoing transitions per state, and "
                     "%2 has %1 already")
                      .arg(kMaxEdges)
                      .arg(state_name(from)));
  push(new AddEdgeCommand(this, from, to, condition));
  return true;
}

bool FsmDocument::removeEdge(int state, int edge) {
  if (!validEdge(state, edge, "Remove transition")) return false;
  push(new RemoveEdgeCommand(this, state, edge));
  return true;
}

bool FsmDocument::setCondition(int state, int edge, int condition) {
  if (!validEdge(state, edge, "Set condition")) return false;
  if (!find_condition(condition)) return refuse(tr("Set condition: unknown condition id %1").arg(condition));
  if (data_.fsm.states[state].edges[edge].condition == condition) return true;
  push(new SetConditionCommand(this, state, edge, condition));
  return true;
}

bool FsmDocument::setEdgeTarget(int state, int edge, int target) {
  if (!validEdge(state, edge, "Set target") || !validState(target, "Set target")) return false;
  if (target == state)
    return refuse(tr("Set target: a self-loop on %1 is not allowed (the FSM string cannot express it: targets skip "
                     "the state itself)")
                      .arg(state_name(state)));
  if (data_.fsm.states[state].edges[edge].target == target) return true;
  push(new SetEdgeTargetCommand(this, state, edge, target));
  return true;
}

bool FsmDocument::makeInitial(int state) {
  if (!validState(state, "Make initial")) return false;
  if (state == 0) return true;
  push(new MakeInitialCommand(this, state));
  return true;
}

bool FsmDocument::replaceFsm(const Pfsm& fsm, const QVector<QPointF>& positions) {
  for (const FsmIssue& issue : validate_fsm(fsm))
    if (issue.error) return refuse(tr("Replace FSM: %1").arg(QString::fromStdString(issue.message)));
  FsmSnapshot after = laidOut(fsm, positions);
  if (after.routes.isEmpty() && after.positions == data_.positions) after.routes = data_.routes;  // valid where they still fit
  if (after == data_) return true;
  push(new ReplaceFsmCommand(this, std::move(after), tr("Replace FSM")));
  return true;
}

bool FsmDocument::replaceFromString(const QString& text, QString* error) {
  auto read = read_fsm(text.toStdString());
  if (!read) {
    if (error) *error = QString::fromStdString(read.error().message);
    return false;
  }
  const Pfsm& fsm = read->fsm;
  const bool same_count = static_cast<int>(fsm.states.size()) == stateCount();
  return replaceFsm(fsm, same_count ? data_.positions : QVector<QPointF>{});
}

bool FsmDocument::autoLayout(QString* error) {
  FsmLayout layout = layout_fsm(data_.fsm);
  if (!layout.ok()) {
    if (error) *error = layout.error;
    return refuse(tr("Auto layout: %1").arg(layout.error));
  }
  QVector<QVector<EdgeRouteHint>> routes = hints_of(layout, data_.fsm);
  if (layout.positions == data_.positions && routes == data_.routes) return true;
  push(new AutoLayoutCommand(this, std::move(layout.positions), std::move(routes)));
  return true;
}

bool FsmDocument::reset(const Pfsm& fsm, const QVector<QPointF>& positions) {
  if (!fsm.states.empty())
    for (const FsmIssue& issue : validate_fsm(fsm))
      if (issue.error) return refuse(tr("Load FSM: %1").arg(QString::fromStdString(issue.message)));
  undo_->clear();
  data_ = laidOut(fsm, positions);
  emit changed();
  return true;
}

}  // namespace automode::views
