#include "simulation/design.h"

#include <sstream>

#include "core/design/run_request.h"
#include "core/fsm/fsm_reader.h"
#include "core/util/number_format.h"

namespace automode {

Design Design::from_fsm(const Pfsm& fsm) {
  Design d;
  d.kind = Kind::Fsm;
  d.fsm = fsm;
  d.compiled = CompiledPfsm::compile(fsm);
  return d;
}

Design Design::from_weights(const EvoWeights& weights) {
  Design d;
  d.kind = Kind::Network;
  d.weights = weights;
  return d;
}

Design Design::from_function(ControllerFunction function) {
  Design d;
  d.kind = Kind::Function;
  d.function = std::make_shared<const ControllerFunction>(std::move(function));
  return d;
}

Expected<Design> parse_design(const std::string& text) {
  if (text.rfind(kWeightsPrefix, 0) == 0) {
    std::istringstream in(text.substr(kWeightsPrefix.size()));
    EvoWeights w{};
    std::string token;
    int count = 0;
    while (in >> token) {
      auto v = parse_real(token);
      if (!v || *v < -kEvoWeightLimit || *v > kEvoWeightLimit)
        return Error{"weight " + std::to_string(count + 1) + " '" + token + "': expected a number in [-5, 5]"};
      if (count >= kEvoWeights) return Error{"expected 50 weights, got more"};
      w[count++] = *v;
    }
    if (count != kEvoWeights) return Error{"expected 50 weights, got " + std::to_string(count)};
    return Design::from_weights(w);
  }
  auto fsm = read_fsm(text);
  if (!fsm) return fsm.error();
  return Design::from_fsm(fsm->fsm);
}

}  // namespace automode
