#pragma once
/// Per-run, per-robot, per-purpose random streams (robot-model.md §12): SplitMix64-derived
/// xoshiro256** generators and the studio's own portable primitive draws.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace automode {

/// What a stream is used for; part of the hash that derives its seed.
enum class StreamKind : uint64_t {
  Placement = 1,
  Wheels = 2,
  Prox = 3,
  Light = 4,
  Ground = 5,
  RabLoss = 6,
  RabNoise = 7,
  Control = 8,
  EvoGround = 9,
  Pseudo = 10,
  Measure = 11,
  Design = 12,  ///< optimiser randomness: instance seeds, sampling, evolution
  StudyDesign = 13,  ///< a study's master seeds of its designs, one per (method, task)
  Assessment = 14,   ///< a study's assessment seeds s_r, one list per task
  Schedule = 15,     ///< a study's run order, one stream per (task, environment)
};

/// SplitMix64 step: advances `state` and returns the next output.
constexpr uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// xoshiro256** generator with the primitive draws of robot-model.md §12.
class RandomStream {
 public:
  RandomStream() : RandomStream(0, StreamKind::Placement, 0) {}
  /// Stream for (run seed, kind, robot index); robot index 0 for per-run streams.
  RandomStream(uint64_t run_seed, StreamKind kind, uint64_t robot_index);
  /// The generator's whole state, so that another process can continue the same stream.
  std::array<uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  static RandomStream from_state(const std::array<uint64_t, 4>& state) {
    RandomStream r;
    for (int k = 0; k < 4; ++k) r.s_[k] = state[k];
    return r;
  }

  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// advances the stream past `count` outputs, as if they had been drawn and dropped
  void discard(int count) {
    for (int k = 0; k < count; ++k) next();
  }
  /// u ∈ [0, 1) from the top 53 bits
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// uniform integer on {0..m−1}; 0 when m ≤ 0
  int64_t below(int64_t m) { return m <= 0 ? 0 : static_cast<int64_t>(std::floor(uniform() * static_cast<double>(m))); }
  bool bernoulli(double p) { return uniform() < p; }
  /// N(0,1) by Box–Muller, one value per pair of uniforms, no caching
  double normal() {
    double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2 * std::numbers::pi * u2);
  }
  /// Fisher–Yates from the last element down
  template <class T>
  void shuffle(T* first, int count) {
    for (int i = count - 1; i > 0; --i) {
      int j = static_cast<int>(std::floor(uniform() * (i + 1)));
      T tmp = first[i];
      first[i] = first[j];
      first[j] = tmp;
    }
  }

 private:
  static constexpr uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace automode
