#pragma once
/// The instances of a design: distinct seeds uniform in [1, 2³¹ − 1] drawn lazily from the
/// design's master seed (design-methods.md §1.3). Never reused within a design.
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/random/random_stream.h"

namespace automode {

class InstanceList {
 public:
  explicit InstanceList(uint64_t master_seed);
  /// seed of instance i (1-based), generating as needed
  uint64_t seed(int i);
  /// the next instance index not yet handed out by take()
  int take();
  int taken() const { return taken_; }

 private:
  RandomStream rng_;
  std::vector<uint64_t> seeds_;
  std::unordered_set<uint64_t> used_;
  int taken_ = 0;
};

}  // namespace automode
