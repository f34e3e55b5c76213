#include "core/modules/conditions.h"

#include <cmath>

namespace automode {

double neighbour_logistic(int xi, double eta, int n) { return 1.0 / (1.0 + std::exp(eta * static_cast<double>(xi - n))); }

bool condition_fires(int condition, const ConditionParams& p, const ReferenceModel12& rm, RandomStream& control) {
  switch (condition) {
    case kBlackFloor: return rm.ground() <= 0.1 && control.bernoulli(p.beta);
    case kGrayFloor: {
      const double g = rm.ground();
      return g > 0.1 && g < 0.95 && control.bernoulli(p.beta);
    }
    case kWhiteFloor: return rm.ground() >= 0.95 && control.bernoulli(p.beta);
    case kNeighborsCount: return control.bernoulli(neighbour_logistic(p.xi, p.eta, rm.neighbours()));
    case kInvertedNeighborsCount: return control.bernoulli(1.0 - neighbour_logistic(p.xi, p.eta, rm.neighbours()));
    case kFixedProbability: return control.bernoulli(p.beta);
    default: return false;
  }
}

}  // namespace automode
