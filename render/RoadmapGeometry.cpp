#include "RoadmapGeometry.h"

#include <algorithm>
#include <cmath>

#include "Palette.h"
#include "scene/InputLimits.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"

namespace pivot::render {
namespace {

// Heights above the floor, so roadmaps lie over the floor markings in the perspective view.
constexpr double kEdgeZ = 0.012;
constexpr double kNodeZ = 0.02;

struct NodeStyle {
  MarkerShape shape;
  double size;
  Rgba colour;
};

NodeStyle objectStyle(NodeKind kind) {
  switch (kind) {
    case NodeKind::Guard:
      return {MarkerShape::Square, 7, palette::kGuard};
    case NodeKind::Connector:
      return {MarkerShape::Diamond, 8, palette::kConnector};
    case NodeKind::Critical:
      return {MarkerShape::Triangle, 10, palette::kCritical};
    case NodeKind::Start:
    case NodeKind::Goal:
      return {MarkerShape::Disc, 10, palette::kStartGoalNode};
    default:
      return {MarkerShape::Disc, 6, palette::kGuard};
  }
}

NodeStyle style(const RoadmapRef& ref, NodeKind kind) {
  switch (ref.kind) {
    case RoadmapRef::Kind::Object:
      return objectStyle(kind);
    case RoadmapRef::Kind::Grasp:
      if (kind == NodeKind::Diffusion) return {MarkerShape::Ring, 6, palette::kDiffusion};
      if (kind == NodeKind::Critical)
        return {MarkerShape::Triangle, 8, palette::graspColour(ref.grasp)};
      if (kind == NodeKind::Start || kind == NodeKind::Goal)
        return {MarkerShape::Disc, 8, palette::graspColour(ref.grasp)};
      return {MarkerShape::Disc, 5, palette::graspColour(ref.grasp)};
    case RoadmapRef::Kind::Regrasp:
      return {MarkerShape::Disc, 5, palette::kRegraspNode};
    case RoadmapRef::Kind::Walk:
      return {MarkerShape::Disc, 3, palette::kWalkNode};
  }
  return {MarkerShape::Disc, 5, palette::kGuard};
}

Rgba edgeColour(const RoadmapRef& ref) {
  switch (ref.kind) {
    case RoadmapRef::Kind::Object:
      return palette::kObjectEdge;
    case RoadmapRef::Kind::Grasp: {
      Rgba c = palette::graspColour(ref.grasp);
      c.a = 0.7f;
      return c;
    }
    case RoadmapRef::Kind::Regrasp:
      return palette::kRegraspLink;
    case RoadmapRef::Kind::Walk:
      return palette::kWalkEdge;
  }
  return palette::kObjectEdge;
}

bool samePose(const Pose2& a, const Pose2& b) {
  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
}

}  // namespace

std::vector<Pose2> sampleCurve(const PlanarPath& path, double maxTurn) {
  // However long the curve and tight its turns (a file may say anything), a bounded drawing.
  const int budget =
      std::max(1, limits::kCurvePoints / std::max(1, static_cast<int>(path.pieces().size())));
  std::vector<Pose2> out{path.start()};
  double s0 = 0.0;
  for (std::size_t i = 0; i < path.pieces().size(); ++i) {
    const PathPiece& p = path.pieces()[i];
    const double s1 = path.pieceEnd(i);
    int steps = 1;
    if (p.kind == PathPiece::Kind::Left || p.kind == PathPiece::Kind::Right)
      steps = static_cast<int>(std::clamp(std::ceil(p.length / path.radius() / maxTurn), 1.0,
                                          static_cast<double>(budget)));
    for (int k = 1; k <= steps; ++k) out.push_back(path.at(s0 + (s1 - s0) * k / steps));
    s0 = s1;
  }
  return out;
}

RoadmapGeometry::RoadmapGeometry(const Scene& scene, RoadmapRef ref, double turningRadius)
    : scene_(&scene), ref_(ref), turningRadius_(turningRadius) {}

void RoadmapGeometry::reset() {
  drawing_.clear();
  diffusion_.clear();
  nodes_.clear();
  edges_.clear();
  lineEnd_.clear();
  markerEnd_.clear();
  diffusionEnd_.clear();
}

Pose2 RoadmapGeometry::nodePoint(const Pose2& q) const {
  return ref_.kind == RoadmapRef::Kind::Grasp ? edgePoseForGrasp(*scene_, q, ref_.grasp) : q;
}

PlanarPath RoadmapGeometry::edgeCurve(const Roadmap& roadmap, int e,
                                      std::span<const PlanarPath> walks) const {
  const RoadmapEdge& edge = roadmap.edge(e);
  const Pose2 a = roadmap.node(edge.a).q, b = roadmap.node(edge.b).q;
  switch (ref_.kind) {
    case RoadmapRef::Kind::Object:
      return ReedsSheppSteering(turningRadius_).path(a, b);
    case RoadmapRef::Kind::Grasp:
      return ReedsSheppSteering(turningRadius_).path(nodePoint(a), nodePoint(b));
    case RoadmapRef::Kind::Regrasp:
      if (static_cast<std::size_t>(e) < walks.size()) return walks[static_cast<std::size_t>(e)];
      break;  // no walk known: a straight link
    case RoadmapRef::Kind::Walk: {
      const WalkingSteering walking(WalkingSettings{scene_->planner.walk_turning_radius,
                                                    scene_->planner.walk_linear_max, 0.3});
      return edge.word == "I" ? walking.linearPath(a, b) : walking.path(a, b);
    }
  }
  return WalkingSteering().linearPath(a, b);
}

void RoadmapGeometry::sync(const Roadmap& roadmap, std::span<const PlanarPath> walks) {
  // An extension keeps every node and edge drawn so far, or has fewer of them (an earlier
  // step): compare the overlap's last node and edge, which a different roadmap would not match.
  const std::size_t sharedNodes = std::min(nodes_.size(), roadmap.nodes().size());
  const std::size_t sharedEdges = std::min(edges_.size(), roadmap.edges().size());
  bool extends = true;
  if (sharedNodes > 0) {
    const RoadmapNode& had = nodes_[sharedNodes - 1];
    const RoadmapNode& has = roadmap.node(static_cast<int>(sharedNodes) - 1);
    extends = samePose(had.q, has.q) && had.kind == has.kind;
  }
  if (extends && sharedEdges > 0) {
    const RoadmapEdge& had = edges_[sharedEdges - 1];
    const RoadmapEdge& has = roadmap.edge(static_cast<int>(sharedEdges) - 1);
    extends = had.a == has.a && had.b == has.b && had.length == has.length;
  }
  appendedOnly_ = extends;
  if (!extends) reset();

  for (int n = static_cast<int>(nodes_.size()); n < roadmap.nodeCount(); ++n) {
    const RoadmapNode& node = roadmap.node(n);
    const Pose2 p = nodePoint(node.q);
    const NodeStyle st = style(ref_, node.kind);
    DrawList& list = node.kind == NodeKind::Diffusion ? diffusion_ : drawing_;
    list.marker(p.x, p.y, kNodeZ, st.shape, st.size, st.colour);
    nodes_.push_back(node);
    markerEnd_.push_back(drawing_.markers.size());
    diffusionEnd_.push_back(diffusion_.markers.size());
  }
  const Rgba colour = edgeColour(ref_);
  for (int e = static_cast<int>(edges_.size()); e < roadmap.edgeCount(); ++e) {
    const std::vector<Pose2> points = sampleCurve(edgeCurve(roadmap, e, walks));
    for (std::size_t i = 1; i < points.size(); ++i)
      drawing_.line({points[i - 1].x, points[i - 1].y, kEdgeZ}, {points[i].x, points[i].y, kEdgeZ},
                    colour);
    edges_.push_back(roadmap.edge(e));
    lineEnd_.push_back(drawing_.lines.size());
  }
}

RoadmapGeometry::Counts RoadmapGeometry::counts(int nodes, int edges) const {
  Counts c;
  if (nodes > 0) {
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(nodes), nodes_.size());
    c.markers = markerEnd_[n - 1];
    c.diffusionMarkers = diffusionEnd_[n - 1];
  }
  if (edges > 0) {
    const std::size_t e = std::min<std::size_t>(static_cast<std::size_t>(edges), edges_.size());
    c.lines = lineEnd_[e - 1];
  }
  return c;
}

}  // namespace pivot::render
