#include "core/design/parameter_space.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/util/number_format.h"

namespace automode {

namespace {

// a module parameter of the §8 table: irace name stem, module key, the module ids using it
struct ModuleParamRow {
  std::string_view stem;
  std::string_view key;
  std::vector<int> modules;
};

// names (the reference grammar's, new_grammar.txt) and domains come from the registry: one row per
// irace name, in registry order, with the modules that use it
std::vector<ModuleParamRow> rows_of(std::span<const ModuleSpec> modules) {
  std::vector<ModuleParamRow> rows;
  for (const ModuleSpec& m : modules)
    for (const ParameterSpec& p : m.params) {
      auto row = std::find_if(rows.begin(), rows.end(), [&](const ModuleParamRow& r) { return r.stem == p.irace; });
      if (row == rows.end()) rows.push_back({p.irace, p.flag, {m.id}});
      else row->modules.push_back(m.id);
    }
  return rows;
}

const std::vector<ModuleParamRow>& behaviour_rows() {
  static const std::vector<ModuleParamRow> rows = rows_of(behaviours());
  return rows;
}

const std::vector<ModuleParamRow>& condition_rows() {
  static const std::vector<ModuleParamRow> rows = rows_of(conditions());
  return rows;
}

// sampling levels of §8's dependency chain
enum Level { kNumStates, kBehaviour, kBehaviourParam, kNumConnections, kTarget, kCondition, kConditionParam };

std::vector<std::string> module_levels(std::span<const ModuleSpec> modules) {
  std::vector<std::string> levels;
  for (size_t k = 0; k < modules.size(); ++k) {
    // level index and module id coincide, so a configuration stores module ids
    assert(modules[k].id == static_cast<int>(k));
    levels.push_back(std::to_string(modules[k].id));
  }
  return levels;
}

SpaceParameter module_parameter(const ModuleParamRow& row, const ModuleSpec* (*find)(int), std::string name,
                                std::string flag, int parent) {
  const ModuleSpec* first = find(row.modules.front());
  assert(first != nullptr);
  const ParameterSpec* spec = first->param(row.key);
  assert(spec != nullptr);
  // every module sharing the row must share its range
  for (int id : row.modules) {
    [[maybe_unused]] const ParameterSpec* other = find(id)->param(row.key);
    assert(other && other->type == spec->type && other->min == spec->min && other->max == spec->max);
  }
  SpaceParameter p;
  p.name = std::move(name);
  p.flag = std::move(flag);
  p.type = spec->type == ParamType::Integer ? SpaceParameterType::Integer : SpaceParameterType::Real;
  p.lb = spec->min;
  p.ub = spec->max;
  p.condition.parent = parent;
  p.condition.op = row.modules.size() == 1 ? ConditionOp::Equal : ConditionOp::In;
  for (int id : row.modules) p.condition.values.push_back(id);
  return p;
}

bool integral(double v) { return v == std::floor(v); }

std::string integer_text(double v) { return std::to_string(static_cast<long long>(v)); }

bool numeric_looking(const std::string& text) { return parse_real(text).has_value(); }

std::string level_text(const std::string& level) {
  return numeric_looking(level) ? level : "\"" + level + "\"";
}

}  // namespace

ParameterSpace::ParameterSpace(std::vector<SpaceParameter> parameters, std::vector<int> sampling_order, int digits)
    : parameters_(std::move(parameters)), order_(std::move(sampling_order)), digits_(digits) {
  if (order_.empty())
    for (int k = 0; k < size(); ++k) order_.push_back(k);
  assert(static_cast<int>(order_.size()) == size());
  // parents must be sampled before their children
  std::vector<int> position(parameters_.size(), -1);
  for (size_t n = 0; n < order_.size(); ++n) position[static_cast<size_t>(order_[n])] = static_cast<int>(n);
  for (int k = 0; k < size(); ++k) {
    [[maybe_unused]] const SpaceParameter& p = parameter(k);
    assert(position[static_cast<size_t>(k)] >= 0);
    assert(p.condition.op == ConditionOp::Always ||
           (p.condition.parent >= 0 && position[static_cast<size_t>(p.condition.parent)] < position[static_cast<size_t>(k)]));
    assert(!p.upper_from ||
           (p.upper_from->parent >= 0 && position[static_cast<size_t>(p.upper_from->parent)] < position[static_cast<size_t>(k)]));
  }
}

ParameterSpace ParameterSpace::pfsm(int max_states, int max_edges) {
  assert(max_states >= 1 && max_edges >= 1);
  std::vector<SpaceParameter> params;
  std::vector<PfsmRole> roles;
  std::vector<int> levels;
  auto add = [&](SpaceParameter p, PfsmRole role, int level) {
    params.push_back(std::move(p));
    roles.push_back(std::move(role));
    levels.push_back(level);
    return static_cast<int>(params.size()) - 1;
  };
  using Kind = PfsmRole::Kind;
  auto role = [](Kind kind, int state = -1, int edge = -1, std::string_view key = {}) {
    return PfsmRole{kind, state, edge, std::string(key)};
  };

  SpaceParameter num_states;
  num_states.name = "NumStates";
  num_states.flag = "--nstates";
  num_states.type = SpaceParameterType::Integer;
  num_states.lb = 1;
  num_states.ub = max_states;
  const int ns = add(num_states, role(Kind::NumStates), kNumStates);

  for (int i = 0; i < max_states; ++i) {
    const std::string si = std::to_string(i);
    SpaceParameter s;
    s.name = "S" + si;
    s.flag = "--s" + si;
    s.type = SpaceParameterType::Categorical;
    s.levels = module_levels(behaviours());
    s.condition = {ConditionOp::Greater, ns, {static_cast<double>(i)}};
    const int s_index = add(s, role(Kind::Behaviour, i), kBehaviour);

    for (const auto& row : behaviour_rows()) {
      SpaceParameter p = module_parameter(row, find_behaviour, std::string(row.stem) + si,
                                          "--" + std::string(row.key) + si, s_index);
      add(p, role(Kind::BehaviourParam, i, -1, row.key), kBehaviourParam);
    }

    SpaceParameter n;
    n.name = "NumConnections" + si;
    n.flag = "--n" + si;
    n.type = SpaceParameterType::Integer;
    n.lb = 1;
    n.ub = max_edges;
    // state 0 has edges only when there is another state
    n.condition = {ConditionOp::Greater, ns, {static_cast<double>(std::max(i, 1))}};
    const int n_index = add(n, role(Kind::NumConnections, i), kNumConnections);

    for (int j = 0; j < max_edges; ++j) {
      const std::string ij = si + "x" + std::to_string(j);
      const ActivityCondition edge_active{ConditionOp::Greater, n_index, {static_cast<double>(j)}};

      SpaceParameter t;
      t.name = "N" + ij;
      t.flag = "--n" + ij;
      t.type = SpaceParameterType::Integer;
      t.lb = 0;
      t.ub = std::max(0, max_states - 2);
      t.upper_from = DependentBound{ns, -2};
      t.condition = edge_active;
      add(t, role(Kind::Target, i, j), kTarget);

      SpaceParameter c;
      c.name = "C" + ij;
      c.flag = "--c" + ij;
      c.type = SpaceParameterType::Categorical;
      c.levels = module_levels(conditions());
      c.condition = edge_active;
      const int c_index = add(c, role(Kind::Condition, i, j), kCondition);

      for (const auto& row : condition_rows()) {
        SpaceParameter p = module_parameter(row, find_condition, std::string(row.stem) + ij,
                                            "--" + std::string(row.key) + ij, c_index);
        add(p, role(Kind::ConditionParam, i, j, row.key), kConditionParam);
      }
    }
  }

  // level by level along §8's chain, table order within a level
  std::vector<int> order(params.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return levels[static_cast<size_t>(a)] < levels[static_cast<size_t>(b)]; });

  ParameterSpace space(std::move(params), std::move(order), 2);
  space.roles_ = std::move(roles);
  space.max_states_ = max_states;
  space.max_edges_ = max_edges;
  return space;
}

std::optional<int> ParameterSpace::find(std::string_view name) const {
  for (int k = 0; k < size(); ++k)
    if (parameter(k).name == name) return k;
  return std::nullopt;
}

bool ParameterSpace::is_fixed(int index) const {
  const SpaceParameter& p = parameter(index);
  if (p.type == SpaceParameterType::Categorical) return p.levels.size() <= 1;
  // a dependent domain counts as variable even when its widest range is one value, as irace does
  return !p.upper_from && p.ub <= p.lb;
}

int ParameterSpace::d() const {
  int count = 0;
  for (int k = 0; k < size(); ++k) count += is_fixed(k) ? 0 : 1;
  return count;
}

bool ParameterSpace::is_active(int index, const Configuration& config) const {
  const ActivityCondition& c = parameter(index).condition;
  if (c.op == ConditionOp::Always) return true;
  const auto& value = config[static_cast<size_t>(c.parent)];
  // an NA parent makes the condition false, as R's NA does in irace
  if (!value) return false;
  switch (c.op) {
    case ConditionOp::Greater: return *value > c.values.at(0);
    case ConditionOp::Equal: return *value == c.values.at(0);
    case ConditionOp::In: return std::find(c.values.begin(), c.values.end(), *value) != c.values.end();
    case ConditionOp::Always: break;
  }
  return true;
}

std::pair<double, double> ParameterSpace::bounds(int index, const Configuration& config) const {
  const SpaceParameter& p = parameter(index);
  if (!p.upper_from) return {p.lb, p.ub};
  const auto& parent = config[static_cast<size_t>(p.upper_from->parent)];
  if (!parent) return {p.lb, p.ub};
  // the evaluated bound, kept inside the widest domain
  const double ub = std::clamp(*parent + p.upper_from->offset, p.lb, p.ub);
  return {p.lb, ub};
}

std::vector<std::string> ParameterSpace::validate(const Configuration& config) const {
  std::vector<std::string> problems;
  if (static_cast<int>(config.size()) != size()) {
    problems.push_back("configuration has " + std::to_string(config.size()) + " values, the space " +
                       std::to_string(size()) + " parameters");
    return problems;
  }
  for (int k : order_) {
    const SpaceParameter& p = parameter(k);
    const auto& value = config[static_cast<size_t>(k)];
    const bool active = is_active(k, config);
    if (active && !value) problems.push_back(p.name + " is active but has no value");
    if (!active && value) problems.push_back(p.name + " is inactive but has the value " + format_shortest(*value));
    if (!active || !value) continue;
    const double v = *value;
    if (p.type == SpaceParameterType::Categorical) {
      if (!integral(v) || v < 0 || v >= static_cast<double>(p.levels.size()))
        problems.push_back(p.name + " = " + format_shortest(v) + " is not one of its " +
                           std::to_string(p.levels.size()) + " levels");
      continue;
    }
    const auto [lb, ub] = bounds(k, config);
    if (p.type == SpaceParameterType::Integer && !integral(v))
      problems.push_back(p.name + " = " + format_shortest(v) + " is not an integer");
    if (v < lb || v > ub)
      problems.push_back(p.name + " = " + format_shortest(v) + " is outside [" + format_shortest(lb) + ", " +
                         format_shortest(ub) + "]");
  }
  return problems;
}

double ParameterSpace::round_real(double value) const {
  const double scale = std::pow(10.0, digits_);
  return std::round(value * scale) / scale;
}

Configuration ParameterSpace::sample_uniform(RandomStream& rng) const {
  Configuration config(parameters_.size());
  for (int k : order_)
    if (is_active(k, config)) config[static_cast<size_t>(k)] = sample_uniform_value(k, config, rng);
  return config;
}

double ParameterSpace::sample_uniform_value(int index, const Configuration& config, RandomStream& rng) const {
  const SpaceParameter& p = parameter(index);
  const auto [lb, ub] = bounds(index, config);
  switch (p.type) {
    case SpaceParameterType::Categorical: return static_cast<double>(rng.below(static_cast<int64_t>(p.levels.size())));
    case SpaceParameterType::Integer: return std::clamp(std::floor(rng.uniform(lb, ub + 1)), lb, ub);
    case SpaceParameterType::Real: return std::clamp(round_real(rng.uniform(lb, ub)), lb, ub);
  }
  return lb;
}

bool ParameterSpace::similar(const Configuration& a, const Configuration& b, double threshold) const {
  for (int k = 0; k < size(); ++k) {
    const auto& x = a[static_cast<size_t>(k)];
    const auto& y = b[static_cast<size_t>(k)];
    if (x.has_value() != y.has_value()) return false;
    if (!x) continue;
    const SpaceParameter& p = parameter(k);
    if (p.type == SpaceParameterType::Categorical) {
      if (*x != *y) return false;
      continue;
    }
    const double range = p.ub - p.lb;
    if (range <= 0) {
      if (*x != *y) return false;
    } else if (std::fabs(*x - *y) / range > threshold) {
      return false;
    }
  }
  return true;
}

std::string ParameterSpace::value_text(int index, double value) const {
  const SpaceParameter& p = parameter(index);
  switch (p.type) {
    case SpaceParameterType::Categorical: return p.levels.at(static_cast<size_t>(value));
    case SpaceParameterType::Integer: return integer_text(value);
    case SpaceParameterType::Real: return format_shortest(value);
  }
  return format_shortest(value);
}

std::string ParameterSpace::to_fsm_string(const Configuration& config) const {
  assert(static_cast<int>(config.size()) == size());
  std::string out;
  for (int k = 0; k < size(); ++k) {
    const auto& value = config[static_cast<size_t>(k)];
    if (!value) continue;
    if (!out.empty()) out += ' ';
    out += parameter(k).flag + " " + value_text(k, *value);
  }
  return out;
}

Pfsm ParameterSpace::to_pfsm(const Configuration& config) const {
  assert(is_pfsm());
  assert(contains(config));
  using Kind = PfsmRole::Kind;
  Pfsm fsm;
  for (int k = 0; k < size(); ++k) {
    const auto& value = config[static_cast<size_t>(k)];
    if (!value) continue;
    const PfsmRole& role = roles_[static_cast<size_t>(k)];
    const int v = static_cast<int>(*value);
    switch (role.kind) {
      case Kind::NumStates: fsm.states.resize(static_cast<size_t>(v)); break;
      case Kind::Behaviour: fsm.states.at(static_cast<size_t>(role.state)).behaviour = v; break;
      case Kind::BehaviourParam: fsm.states.at(static_cast<size_t>(role.state)).params.set(role.key, *value); break;
      case Kind::NumConnections: fsm.states.at(static_cast<size_t>(role.state)).edges.resize(static_cast<size_t>(v)); break;
      case Kind::Target:
        // skip-self index → absolute state index (§5.1)
        fsm.states.at(static_cast<size_t>(role.state)).edges.at(static_cast<size_t>(role.edge)).target =
            v < role.state ? v : v + 1;
        break;
      case Kind::Condition:
        fsm.states.at(static_cast<size_t>(role.state)).edges.at(static_cast<size_t>(role.edge)).condition = v;
        break;
      case Kind::ConditionParam:
        fsm.states.at(static_cast<size_t>(role.state)).edges.at(static_cast<size_t>(role.edge)).params.set(role.key, *value);
        break;
    }
  }
  return fsm;
}

Expected<Configuration> ParameterSpace::from_pfsm(const Pfsm& fsm) const {
  assert(is_pfsm());
  using Kind = PfsmRole::Kind;
  const int k_states = static_cast<int>(fsm.states.size());
  if (k_states < 1 || k_states > max_states_)
    return Error{"the machine has " + std::to_string(k_states) + " states; the space allows 1 to " +
                 std::to_string(max_states_)};
  Configuration config(parameters_.size());
  for (int k : order_) {
    if (!is_active(k, config)) continue;
    const PfsmRole& role = roles_[static_cast<size_t>(k)];
    const std::string state_name = "state " + std::to_string(role.state);
    const PfsmState* state = role.state >= 0 ? &fsm.states[static_cast<size_t>(role.state)] : nullptr;
    const PfsmEdge* edge =
        role.edge >= 0 && state && role.edge < static_cast<int>(state->edges.size()) ? &state->edges[static_cast<size_t>(role.edge)]
                                                                                      : nullptr;
    const std::string edge_name = state_name + ", edge " + std::to_string(role.edge);
    double v = 0;
    switch (role.kind) {
      case Kind::NumStates: v = k_states; break;
      case Kind::Behaviour: v = state->behaviour; break;
      case Kind::BehaviourParam: {
        auto got = state->params.get(role.key);
        if (!got) return Error{state_name + ": behaviour " + std::to_string(state->behaviour) + " needs --" + role.key};
        v = *got;
        break;
      }
      case Kind::NumConnections:
        v = static_cast<double>(state->edges.size());
        if (state->edges.empty())
          return Error{state_name + " has no outgoing edge; the space gives every state of a machine with more than "
                                    "one state 1 to " + std::to_string(max_edges_) + " edges"};
        break;
      case Kind::Target: {
        const int target = edge->target;
        if (target < 0 || target >= k_states || target == role.state)
          return Error{edge_name + ": target " + std::to_string(target) + " is not another state of the machine"};
        v = target < role.state ? target : target - 1;
        break;
      }
      case Kind::Condition: v = edge->condition; break;
      case Kind::ConditionParam: {
        auto got = edge->params.get(role.key);
        if (!got) return Error{edge_name + ": condition " + std::to_string(edge->condition) + " needs --" + role.key};
        v = *got;
        break;
      }
    }
    config[static_cast<size_t>(k)] = v;
  }
  // edges the space cannot hold (a one-state machine has none)
  for (int i = 0; i < k_states; ++i) {
    const auto& edges = fsm.states[static_cast<size_t>(i)].edges;
    if (k_states == 1 && !edges.empty())
      return Error{"state 0 of a one-state machine has edges; they have no target"};
  }
  const auto problems = validate(config);
  if (!problems.empty()) {
    std::string message = problems.front();
    for (size_t n = 1; n < problems.size(); ++n) message += "; " + problems[n];
    return Error{message};
  }
  return config;
}

std::string ParameterSpace::irace_parameters_file() const {
  struct Row {
    std::string name, flag, type, domain, condition;
  };
  std::vector<Row> rows;
  for (int k = 0; k < size(); ++k) {
    const SpaceParameter& p = parameter(k);
    Row row;
    row.name = p.name;
    row.flag = "\"" + p.flag + " \"";
    std::string domain = "(";
    switch (p.type) {
      case SpaceParameterType::Categorical:
        row.type = "c";
        for (size_t n = 0; n < p.levels.size(); ++n) domain += (n ? ", " : "") + level_text(p.levels[n]);
        break;
      case SpaceParameterType::Integer:
      case SpaceParameterType::Real: {
        const bool integer = p.type == SpaceParameterType::Integer;
        row.type = integer ? "i" : "r";
        auto number = [&](double v) { return integer ? integer_text(v) : format_shortest(v); };
        domain += number(p.lb) + ", ";
        if (p.upper_from) {
          // dependent domain as an R expression of the other parameter
          const double off = p.upper_from->offset;
          domain += parameter(p.upper_from->parent).name;
          if (off < 0) domain += " - " + number(-off);
          if (off > 0) domain += " + " + number(off);
        } else {
          domain += number(p.ub);
        }
        break;
      }
    }
    row.domain = domain + ")";
    const ActivityCondition& c = p.condition;
    if (c.op != ConditionOp::Always) {
      const SpaceParameter& parent = parameter(c.parent);
      const bool categorical = parent.type == SpaceParameterType::Categorical;
      bool numeric = true;
      auto operand = [&](double v) {
        if (!categorical) return format_shortest(v);
        return level_text(parent.levels.at(static_cast<size_t>(v)));
      };
      if (categorical)
        for (double v : c.values) numeric = numeric && numeric_looking(parent.levels.at(static_cast<size_t>(v)));
      const std::string lhs = numeric ? "as.numeric(" + parent.name + ")" : parent.name;
      switch (c.op) {
        case ConditionOp::Greater: row.condition = lhs + " > " + operand(c.values.at(0)); break;
        case ConditionOp::Equal: row.condition = lhs + " == " + operand(c.values.at(0)); break;
        case ConditionOp::In: {
          std::string list;
          for (size_t n = 0; n < c.values.size(); ++n) list += (n ? ", " : "") + operand(c.values[n]);
          row.condition = lhs + " %in% c(" + list + ")";
          break;
        }
        case ConditionOp::Always: break;
      }
    }
    rows.push_back(std::move(row));
  }
  size_t wn = 0, wf = 0, wd = 0;
  for (const auto& r : rows) {
    wn = std::max(wn, r.name.size());
    wf = std::max(wf, r.flag.size());
    wd = std::max(wd, r.domain.size());
  }
  auto pad = [](const std::string& s, size_t w) { return s + std::string(w > s.size() ? w - s.size() : 0, ' '); };
  std::string out = "# name switch type values [conditions (using R syntax)]\n";
  for (const auto& r : rows) {
    std::string line = pad(r.name, wn) + " " + pad(r.flag, wf) + " " + r.type + " ";
    line += r.condition.empty() ? r.domain : pad(r.domain, wd) + " | " + r.condition;
    out += line + "\n";
  }
  return out;
}

}  // namespace automode
