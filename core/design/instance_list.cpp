#include "core/design/instance_list.h"

namespace automode {

// a stream of its own keeps instance seeds apart from every run's streams
InstanceList::InstanceList(uint64_t master_seed) : rng_(master_seed, StreamKind::Design, 0) {}

uint64_t InstanceList::seed(int i) {
  while (static_cast<int>(seeds_.size()) < i) {
    uint64_t s;
    do {
      s = 1 + static_cast<uint64_t>(rng_.below((1LL << 31) - 1));  // uniform in [1, 2³¹ − 1]
    } while (!used_.insert(s).second);                              // duplicates redrawn
    seeds_.push_back(s);
  }
  return seeds_[i - 1];
}

int InstanceList::take() { return ++taken_; }

}  // namespace automode
