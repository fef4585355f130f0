#pragma once

#include <cmath>
#include <numbers>

namespace pivot {

/// Wraps an angle into (-pi, pi].
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

/// A planar pose: position on the floor (meters) and heading (radians).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// a * b: the pose b, given in a's frame, expressed in the world frame.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

/// The inverse transform: compose(inverse(a), a) is the identity.
inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrapAngle(-a.yaw)};
}

/// The pose of b in a's frame.
inline Pose2 relative(const Pose2& a, const Pose2& b) {
  return compose(inverse(a), b);
}

inline double planarDistance(const Pose2& a, const Pose2& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

inline double angleDistance(const Pose2& a, const Pose2& b) {
  return std::abs(wrapAngle(b.yaw - a.yaw));
}

/// Linear interpolation in (x, y, yaw), turning the short way round.
inline Pose2 interpolateLinear(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
          wrapAngle(a.yaw + t * wrapAngle(b.yaw - a.yaw))};
}

}  // namespace pivot
