#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "DrawList.h"
#include "geometry/PlanarPath.h"
#include "roadmap/Roadmap.h"
#include "scene/Scene.h"
#include "trace/Trace.h"

namespace pivot::render {

/// Points along a planar path, close enough that arcs look round: straight pieces in one step,
/// arcs every `maxTurn` radians of heading; at most limits::kCurvePoints points in all.
std::vector<Pose2> sampleCurve(const PlanarPath& path, double maxTurn = 0.3);

/// The drawing of one roadmap, grown event by event: every node a marker and every edge the
/// curve it stands for, computed once when the edge first appears. Roadmaps only grow, so the
/// state at an earlier trace step is a prefix of what is already built (see counts()).
///
/// Where things are drawn: object roadmap nodes at the box's centre and edges along its
/// Reeds-Shepp curve; a grasp's nodes at its supporting edge frame and edges along that frame's
/// Reeds-Shepp curve (the curve the planner steered and checked); regrasp nodes at the robot and
/// links along their walks; walking roadmap edges along the walking steering's path.
class RoadmapGeometry {
 public:
  RoadmapGeometry(const Scene& scene, RoadmapRef ref, double turningRadius);

  const RoadmapRef& ref() const { return ref_; }

  /// Brings the drawing up to `roadmap` (walks: the regrasp roadmap's link walks, one per edge).
  /// Starts over when `roadmap` is not an extension of what was drawn (another trace).
  void sync(const Roadmap& roadmap, std::span<const PlanarPath> walks = {});

  /// Vertex counts to draw for the roadmap's first `nodes` nodes and `edges` edges: lines of
  /// the edges, markers of the nodes (diffusion nodes apart, see diffusionMarkers).
  struct Counts {
    std::size_t lines = 0, markers = 0, diffusionMarkers = 0;
  };
  Counts counts(int nodes, int edges) const;

  /// Edge lines and markers of nodes that are not diffusion nodes.
  const DrawList& drawing() const { return drawing_; }
  /// Markers of diffusion nodes (a layer of their own).
  const DrawList& diffusion() const { return diffusion_; }
  /// False when the last sync started over (another roadmap): the GPU copy must be replaced,
  /// not just extended.
  bool appendedOnly() const { return appendedOnly_; }

  /// Where a node is drawn: its marker's floor point.
  Pose2 nodePoint(const Pose2& q) const;
  /// The curve drawn for edge `e` of `roadmap` (walks as in sync).
  PlanarPath edgeCurve(const Roadmap& roadmap, int e, std::span<const PlanarPath> walks) const;

 private:
  void reset();

  const Scene* scene_;
  RoadmapRef ref_;
  double turningRadius_;
  DrawList drawing_, diffusion_;
  std::vector<RoadmapNode> nodes_;  ///< what was drawn, to tell an extension from another map
  std::vector<RoadmapEdge> edges_;
  std::vector<std::size_t> lineEnd_;       ///< [e] lines vertices after edge e
  std::vector<std::size_t> markerEnd_;     ///< [n] node markers after node n
  std::vector<std::size_t> diffusionEnd_;  ///< [n] diffusion markers after node n
  bool appendedOnly_ = true;
};

}  // namespace pivot::render
