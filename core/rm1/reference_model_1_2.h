#pragma once
/// RM1.2, the processing layer the AutoMoDe modules read (robot-model.md §9), reproduced exactly:
/// binary light, clipped proximity sum, 5-step ground window, RAB buffer of 11 steps.
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/rm1/rm1_io.h"

namespace automode {

/// A vector given as length and signed angle.
struct PolarVector {
  double value = 0;
  double angle = 0;
  Vec2 vector() const { return unit(angle) * value; }
};

class ReferenceModel12 {
 public:
  static constexpr double kVmax = 0.12;  ///< m/s (12 cm/s since 2018)

  /// Start of a run: empty buffer, counter 0, empty ground window.
  void reset(uint8_t own_id);
  /// Phase 5 of the tick, before the FSM step.
  void update(const RawReadings& readings);

  PolarVector prox() const;
  PolarVector light() const;
  /// 0 black, 0.5 gray, 1 white from the window's up to 15 readings
  double ground() const { return ground_; }
  /// distinct senders heard this tick (after loss; own id and zero-bearing first packets excluded)
  int neighbours() const { return neighbours_; }
  /// Σ (α / (1 + range_cm))·u(bearing) over the buffered packets
  PolarVector rab(double alpha) const;
  double vmax() const { return kVmax; }
  /// the same three queries as plain vectors (length and direction as above), without trigonometry
  Vec2 prox_vector() const;
  Vec2 light_vector() const;
  Vec2 rab_vector(double alpha) const;

  const std::array<double, 8>& raw_proximity() const { return proximity_; }
  const std::array<double, 8>& raw_light() const { return light_; }
  /// the distinct senders of this tick (for RM1.1 and U-Human)
  std::span<const RabPacket> current_packets() const { return current_; }

 private:
  static constexpr int kBufferSteps = 11;  ///< this step and the previous 10
  uint8_t own_id_ = 0;
  uint32_t counter_ = 0;
  int neighbours_ = 0;
  /// per buffered step: Σ u(bearing) / (1 + range_cm) of its packets, so rab(α) = α·Σ of the slots
  std::array<Vec2, kBufferSteps> step_sums_{};
  std::vector<RabPacket> current_;
  /// per step of the 5-step window: how many of its 3 readings are black (< 0.03) and white (> 0.85);
  /// the slots of steps not yet taken count nothing
  struct GroundCounts {
    int black = 0, white = 0;
  };
  std::array<GroundCounts, 5> ground_window_{};
  int black_total_ = 0, white_total_ = 0;  ///< over the window
  int ground_head_ = 0;                     ///< next slot to write
  double ground_ = 0.5;   ///< the window's decision, computed at update
  std::array<double, 8> proximity_{};
  std::array<double, 8> light_{};
};

}  // namespace automode
