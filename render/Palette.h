#pragma once

#include <array>
#include <cstdint>

namespace pivot::render {

/// A colour with straight (not premultiplied) alpha, each channel in [0, 1].
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;

  /// The 8-bit value of each channel, as it lands in the picture when drawn opaque.
  std::array<std::uint8_t, 4> bytes() const {
    auto q = [](float v) { return static_cast<std::uint8_t>(v * 255.0f + 0.5f); };
    return {q(r), q(g), q(b), q(a)};
  }
};

/// Every colour of the top view, in one place so that tests can probe pictures for them.
/// Light neutral ground, a dark slate for what is solid, warm orange for the box, cool blues
/// and purples for the plan, red for the regrasps.
namespace palette {
inline constexpr Rgba kBackground{0.78f, 0.80f, 0.83f, 1.0f};  // outside the bounds
inline constexpr Rgba kFloor{0.97f, 0.96f, 0.93f, 1.0f};       // inside the bounds
inline constexpr Rgba kGrid{0.86f, 0.85f, 0.81f, 1.0f};        // 1 m grid
inline constexpr Rgba kBoundsOutline{0.25f, 0.27f, 0.30f, 1.0f};
inline constexpr Rgba kObstacle{0.33f, 0.37f, 0.44f, 1.0f};  // boxes and meshes alike
inline constexpr Rgba kStartBox{0.91f, 0.47f, 0.10f, 1.0f};
inline constexpr Rgba kGoalBox{0.91f, 0.47f, 0.10f, 0.30f};  // a ghost of the start colour
inline constexpr Rgba kGoalOutline{0.80f, 0.38f, 0.05f, 1.0f};
inline constexpr Rgba kTransferTrail{0.09f, 0.40f, 0.85f, 1.0f};  // the box's centre, held
inline constexpr Rgba kTransitTrail{0.62f, 0.22f, 0.72f, 1.0f};   // the robot walking alone
inline constexpr Rgba kFootprint{0.20f, 0.55f, 0.55f, 0.85f};     // robot footprint outlines
inline constexpr Rgba kRegrasp{0.86f, 0.11f, 0.17f, 1.0f};        // where a transit begins
inline constexpr Rgba kRegraspRing{1.0f, 1.0f, 1.0f, 1.0f};       // sets it off from the trails
}  // namespace palette

}  // namespace pivot::render
