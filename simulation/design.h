#pragma once
/// A design to evaluate: a PFSM (AutoMoDe), an EvoStick network, a controller function, or a
/// U-Human controller library run in its own process. Read-only during runs.
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/fsm/compiled_pfsm.h"
#include "core/fsm/pfsm.h"
#include "core/neural/evostick_network.h"
#include "core/util/expected.h"
#include "simulation/controller_process.h"

namespace automode {

/// A controller given as code: wheel command of `robot` (0-based) from its RM1.2 layer and its
/// CONTROL stream. Must be safe to call from several runs at once.
using ControllerFunction = std::function<WheelCommand(int robot, const ReferenceModel12& rm, RandomStream& control)>;

struct Design {
  enum class Kind { Fsm, Network, Function, External };
  Kind kind = Kind::Fsm;
  Pfsm fsm;
  CompiledPfsm compiled;
  EvoWeights weights{};
  std::shared_ptr<const ControllerFunction> function;
  std::shared_ptr<const ExternalController> external;

  static Design from_fsm(const Pfsm& fsm);
  static Design from_weights(const EvoWeights& weights);
  static Design from_function(ControllerFunction function);
  static Design from_external(ExternalController controller);
};

/// Text form of a U-Human design: this prefix and the library's path.
inline constexpr std::string_view kControllerPrefix = "controller:";

/// A design from its text form: a canonical FSM string, "weights:" + 50 numbers in [−5, 5], or
/// "controller:" + the path of a U-Human controller library (checked when a run starts).
Expected<Design> parse_design(const std::string& text);

}  // namespace automode
