#pragma once
/// The probabilistic finite state machine as data: states with a behaviour, edges with a
/// condition and an absolute target. Read-only during a run; executed by PfsmExecutor.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace automode {

/// Parameters attached to a module, in the order they were written (key = numeric flag stem).
struct ModuleParams {
  std::vector<std::pair<std::string, double>> values;

  std::optional<double> get(const std::string& key) const {
    for (const auto& [k, v] : values)
      if (k == key) return v;
    return std::nullopt;
  }
  void set(const std::string& key, double value) {
    for (auto& [k, v] : values)
      if (k == key) { v = value; return; }
    values.emplace_back(key, value);
  }
  bool operator==(const ModuleParams&) const = default;
};

/// A transition: condition id, its parameters, the absolute index of the state it leads to.
struct PfsmEdge {
  int target = 0;
  int condition = 0;
  ModuleParams params;
  bool operator==(const PfsmEdge&) const = default;
};

/// A state: behaviour id, its parameters, its outgoing edges in index order.
struct PfsmState {
  int behaviour = 0;
  ModuleParams params;
  std::vector<PfsmEdge> edges;
  bool operator==(const PfsmState&) const = default;
};

/// A PFSM; state 0 is the initial state.
struct Pfsm {
  std::vector<PfsmState> states;
  bool operator==(const Pfsm&) const = default;
};

}  // namespace automode
