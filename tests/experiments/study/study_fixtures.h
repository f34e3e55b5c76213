#pragma once
// Study files for the protocol tests: the paper's Table 2 roles and small variations of them.
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/study/study.h"

namespace automode::testing {

/// Study B of the paper, roles of Table 2, with C-Human designed by the experts.
inline nlohmann::json table2_study() {
  return nlohmann::json::parse(R"({
    "format": "automode-studio-study/1",
    "name": "study-b-test",
    "seed": 2015,
    "tasks": ["sca", "lcn", "cfa", "spc", "aac"],
    "experts": ["E1", "E2", "E3", "E4", "E5"],
    "roles": {
      "sca": {"defined_by": "E1", "u_human": "E5", "c_human": "E4"},
      "lcn": {"defined_by": "E2", "u_human": "E1", "c_human": "E5"},
      "cfa": {"defined_by": "E3", "u_human": "E2", "c_human": "E1"},
      "spc": {"defined_by": "E4", "u_human": "E3", "c_human": "E2"},
      "aac": {"defined_by": "E5", "u_human": "E4", "c_human": "E3"}
    },
    "methods": [
      {"name": "Chocolate", "kind": "chocolate", "budget": 5000},
      {"name": "Vanilla", "kind": "vanilla", "budget": 5000},
      {"name": "C-Human", "kind": "c-human",
       "designs": {"sca": "designs/sca.fsm", "lcn": "designs/lcn.fsm", "cfa": "designs/cfa.fsm",
                   "spc": "designs/spc.fsm", "aac": "designs/aac.fsm"}}
    ],
    "assessment": {"runs": 10, "environments": ["simulation", "pseudo-reality"], "order": "rounds"}
  })");
}

inline Study parse_or_die(const nlohmann::json& j, const std::string& source = "study.json") {
  auto s = parse_study(j.dump(), source);
  if (!s) throw std::runtime_error(s.error().message);
  return *s;
}

}  // namespace automode::testing
