#include "simulation/design.h"

#include <cctype>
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

Design Design::from_external(ExternalController controller) {
  Design d;
  d.kind = Kind::External;
  d.external = std::make_shared<const ExternalController>(std::move(controller));
  return d;
}

Expected<Design> parse_design(const std::string& text) {
  if (text.rfind(kControllerPrefix, 0) == 0) {
    ExternalController c;
    c.library = text.substr(kControllerPrefix.size());
    while (!c.library.empty() && std::isspace(static_cast<unsigned char>(c.library.back()))) c.library.pop_back();
    if (c.library.empty()) return Error{"controller: expected the path of a controller library after 'controller:'"};
    return Design::from_external(std::move(c));
  }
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
