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
inline constexpr Rgba kTransferTrail{0.09f, 0.40f, 0.85f, 1.0f};     // the box's centre, held
inline constexpr Rgba kTransitTrail{0.62f, 0.22f, 0.72f, 1.0f};      // the robot walking alone
inline constexpr Rgba kFootprint{0.20f, 0.55f, 0.55f, 0.85f};        // robot footprint outlines
inline constexpr Rgba kRegrasp{0.86f, 0.11f, 0.17f, 1.0f};           // where a transit begins
inline constexpr Rgba kRegraspRing{1.0f, 1.0f, 1.0f, 1.0f};          // sets it off from the trails
inline constexpr Rgba kSupportEdge{0.55f, 0.10f, 0.05f, 1.0f};       // the box's supporting edge
inline constexpr Rgba kRobot{0.80f, 0.82f, 0.86f, 1.0f};             // links without a material
inline constexpr Rgba kContact{0.90f, 0.10f, 0.10f, 1.0f};           // links touching something
inline constexpr Rgba kFootprintOutline{0.10f, 0.80f, 0.25f, 1.0f};  // what planning sees
inline constexpr Rgba kSimulated{0.95f, 0.30f, 0.05f, 0.45f};  // the physics replay, see-through

// Roadmaps: the object roadmap in greys and black, each grasp in a hue of its own, the regrasp
// roadmap in red like the regrasp points, diffusion in magenta.
inline constexpr Rgba kObjectEdge{0.35f, 0.35f, 0.38f, 0.55f};
inline constexpr Rgba kGuard{0.15f, 0.15f, 0.18f, 1.0f};
inline constexpr Rgba kConnector{0.55f, 0.55f, 0.60f, 1.0f};
inline constexpr Rgba kCritical{0.98f, 0.80f, 0.10f, 1.0f};
inline constexpr Rgba kStartGoalNode{0.91f, 0.47f, 0.10f, 1.0f};
inline constexpr Rgba kRegraspNode{0.86f, 0.11f, 0.17f, 1.0f};
inline constexpr Rgba kRegraspLink{0.86f, 0.11f, 0.17f, 0.40f};
inline constexpr Rgba kWalkEdge{0.45f, 0.62f, 0.45f, 0.35f};
inline constexpr Rgba kWalkNode{0.35f, 0.55f, 0.35f, 0.8f};
inline constexpr Rgba kDiffusion{0.85f, 0.20f, 0.75f, 1.0f};
inline constexpr Rgba kLegendPanel{1.0f, 1.0f, 1.0f, 0.85f};
inline constexpr Rgba kLegendText{0.10f, 0.10f, 0.12f, 1.0f};

/// The colour of grasp g's manipulation roadmap: eight hues, then again.
inline Rgba graspColour(int g) {
  static constexpr Rgba kHues[8] = {{0.12f, 0.47f, 0.71f, 1.0f}, {0.17f, 0.63f, 0.17f, 1.0f},
                                    {0.58f, 0.40f, 0.74f, 1.0f}, {0.09f, 0.75f, 0.81f, 1.0f},
                                    {0.55f, 0.34f, 0.29f, 1.0f}, {0.74f, 0.74f, 0.13f, 1.0f},
                                    {0.50f, 0.50f, 0.50f, 1.0f}, {0.00f, 0.30f, 0.30f, 1.0f}};
  return kHues[((g % 8) + 8) % 8];
}
}  // namespace palette

}  // namespace pivot::render
