#pragma once
/// Dimensions of the simulated e-puck and its sensors (robot-model.md §4–§8).
namespace automode::epuck {

inline constexpr double kRadius = 0.035;          ///< body radius, m
inline constexpr double kHeight = 0.076;          ///< body height, m (ray occlusion only)
inline constexpr double kMass = 0.4;              ///< kg
inline constexpr double kWheelDistance = 0.053;   ///< m
inline constexpr double kFriction = 0.7;
inline constexpr double kProxRingRadius = 0.036;  ///< ray origins, m from the centre
inline constexpr double kProxRayHeight = 0.032;   ///< m
inline constexpr double kProxRayLength = 0.05;    ///< m
inline constexpr double kRabHeight = 0.052;       ///< m
inline constexpr double kGroundSensorX = 0.03;    ///< m ahead of the centre
inline constexpr double kGroundSensorY = 0.009;   ///< m to the left (+) and right (−)
inline constexpr double kSensorNoise = 0.05;      ///< U(−ν, ν) on proximity, light and ground
inline constexpr double kWheelNoiseSd = 0.05;     ///< multiplicative N(0, σ²) per wheel and tick
/// farthest reach of a proximity ray from the centre
inline constexpr double kProxReach = kProxRingRadius + kProxRayLength;

}  // namespace automode::epuck
