#pragma once
/// RM1 inputs and outputs as the simulated (or real) e-puck delivers them each control step.
#include <array>
#include <cstdint>
#include <numbers>
#include <span>

namespace automode {

/// Angles of the 8 proximity/light sensors in the robot frame, rad (robot-model.md §5.1).
inline constexpr std::array<double, 8> kSensorAngles = {
    std::numbers::pi / 10.5884, std::numbers::pi / 3.5999, std::numbers::pi / 2,      std::numbers::pi / 1.2,
    std::numbers::pi / 0.8571,  std::numbers::pi / 0.6667, std::numbers::pi / 0.5806, std::numbers::pi / 0.5247};

/// Unit vectors u(θ_i) of the 8 sensor directions.
struct SensorDirections {
  std::array<double, 8> c{}, s{};
  SensorDirections();
};
const SensorDirections& sensor_directions();

/// One range-and-bearing packet as received (robot-model.md §8).
struct RabPacket {
  uint8_t sender = 0;     ///< sender id 1..N
  double range_cm = 0;    ///< body-to-body gap in cm: 100·d − 7
  double bearing = 0;     ///< signed angle of the sender in the receiver frame, (−π, π]
};

/// Raw noisy readings of one control step.
struct RawReadings {
  std::array<double, 8> proximity{};
  std::array<double, 8> light{};
  std::array<double, 3> ground{};     ///< left, centre, right
  std::span<const RabPacket> packets;  ///< this tick's packets, sorted by sender id
};

/// Wheel command in m/s.
struct WheelCommand {
  double left = 0;
  double right = 0;
  bool operator==(const WheelCommand&) const = default;
};

/// RM1's wheel range, m/s.
inline constexpr double kMaxWheelSpeed = 0.16;

}  // namespace automode
