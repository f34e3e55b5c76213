#pragma once
/// Reads the AutoMoDe FSM string (modules-and-fsm.md §5) in the canonical numeric dialect or the
/// paper's named dialect (§5.4) into a Pfsm, with AutoMoDe's slicing and the studio's checks (§5.3).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fsm/pfsm.h"
#include "core/modules/module_registry.h"
#include "core/util/expected.h"

namespace automode {

/// Which FSM string language to read; Auto picks Named when some `--sN` value is a behaviour name.
enum class FsmDialect { Auto, Numeric, Named };

/// Reader settings; the defaults read the paper's design space strictly.
struct FsmReadOptions {
  int max_states = kMaxStates;
  int max_edges = kMaxEdges;
  bool lenient = false;                  ///< unknown tokens and out-of-space values become warnings
  bool legacy_absolute_targets = false;  ///< numeric targets are absolute state indices (pre-2017)
  FsmDialect dialect = FsmDialect::Auto;
};

/// A successfully read FSM, the warnings raised while reading, and the dialect actually used.
struct FsmReadResult {
  Pfsm fsm;
  std::vector<std::string> warnings;
  FsmDialect dialect = FsmDialect::Numeric;
};

/// Reads an FSM string made of whitespace-separated tokens; the error names the token and its position.
Expected<FsmReadResult> read_fsm(std::string_view text, const FsmReadOptions& options = {});

/// Reads an FSM given as tokens (e.g. the command-line arguments after `--fsm-config`).
Expected<FsmReadResult> read_fsm_tokens(std::span<const std::string> tokens, const FsmReadOptions& options = {});

}  // namespace automode
