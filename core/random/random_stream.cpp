#include "core/random/random_stream.h"

namespace automode {

RandomStream::RandomStream(uint64_t run_seed, StreamKind kind, uint64_t robot_index) {
  // hash the triple through SplitMix64 so neighbouring seeds give unrelated streams
  uint64_t h = run_seed;
  uint64_t key = splitmix64(h);
  h = key ^ (static_cast<uint64_t>(kind) * 0xd6e8feb86659fd93ULL);
  key = splitmix64(h);
  h = key ^ (robot_index * 0xa0761d6478bd642fULL);
  uint64_t state = splitmix64(h);
  for (auto& word : s_) word = splitmix64(state);
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;  // xoshiro must not start all-zero
}

}  // namespace automode
