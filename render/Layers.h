#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "trace/Trace.h"

namespace pivot::render {

/// What a picture may show; each can be turned on and off (`--layers`, the GUI's toggles).
enum class Layer : std::uint32_t {
  Grid = 1u << 0,       ///< the floor's 1 m grid
  Obstacles = 1u << 1,  ///< boxes and meshes
  Boxes = 1u << 2,      ///< the box at start (or at the playback time) and at goal
  Object = 1u << 3,     ///< the object roadmap: guards, connectors, critical configurations
  Grasps = 1u << 4,     ///< each grasp's manipulation roadmap
  Regrasp = 1u << 5,    ///< the regrasp roadmap: robot poses and their walks
  Walk = 1u << 6,       ///< the robot's walking roadmap
  Diffusion = 1u << 7,  ///< nodes the diffusion phase grew
  Plan = 1u << 8,       ///< trails, footprints and regrasp points
  Robot = 1u << 9,      ///< the robot model (or its footprint at the playback time)
  Legend = 1u << 10,    ///< what each colour and marker means
  Contacts = 1u << 11,  ///< a motion's links that touch an obstacle, the box or each other, in red
  Footprints = 1u << 12,  ///< each obstacle's footprint: the outlines planning sees
};

/// A set of layers, plus which grasps' roadmaps to show (bit g for grasp g; grasps past 63
/// follow bit 63).
struct LayerSet {
  std::uint32_t bits = 0;
  std::uint64_t grasps = ~std::uint64_t{0};

  /// Everything but the walking roadmap, which is the same at every step and hides the rest,
  /// and the obstacles' footprints, which outline what the obstacles already show.
  static LayerSet defaults();
  static LayerSet all();

  bool has(Layer l) const { return (bits & static_cast<std::uint32_t>(l)) != 0; }
  void set(Layer l, bool on);
  bool showsGrasp(int g) const { return (grasps >> (g < 63 ? g : 63)) & 1u; }
  /// Whether the roadmap's layer (and, for a grasp roadmap, its grasp) is shown.
  bool showsRoadmap(const RoadmapRef& ref) const;
};

/// The layer's name in `--layers`: grid, obstacles, boxes, object, grasps, regrasp, walk,
/// diffusion, plan, robot, legend, contacts, footprints.
const char* layerName(Layer l);

/// Parses "object,grasps,plan" (names as layerName gives them, or "all" / "none", comma
/// separated; "grasp:0" shows only grasp 0's roadmap, repeatable). On a bad name returns
/// nullopt and says why in `error`.
std::optional<LayerSet> parseLayers(const std::string& text, std::string& error);

}  // namespace pivot::render
