#pragma once
/// Plane vectors in metres, with the angle helpers the robot model uses.
#include <cmath>
#include <numbers>

namespace automode {

/// A 2-D vector (arena or robot frame).
struct Vec2 {
  double x = 0;
  double y = 0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::sqrt(dot(a, a)); }
constexpr double length_squared(Vec2 a) { return dot(a, a); }
inline double angle_of(Vec2 a) { return std::atan2(a.y, a.x); }
/// u(φ) = (cos φ, sin φ).
inline Vec2 unit(double phi) { return {std::cos(phi), std::sin(phi)}; }
/// Rotates a by phi counter-clockwise.
inline Vec2 rotate(Vec2 a, double c, double s) { return {c * a.x - s * a.y, s * a.x + c * a.y}; }

/// Wraps an angle into (−π, π].
inline double wrap_signed(double a) {
  constexpr double two_pi = 2 * std::numbers::pi;
  // fast path for the common case of one turn off
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  if (a > std::numbers::pi && a <= 3 * std::numbers::pi) return a - two_pi;
  if (a > -3 * std::numbers::pi && a <= -std::numbers::pi) return a + two_pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

/// Wraps an angle into [0, 2π).
inline double wrap_unsigned(double a) {
  constexpr double two_pi = 2 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a < 0) a += two_pi;
  if (a >= two_pi) a -= two_pi;
  return a;
}

}  // namespace automode
