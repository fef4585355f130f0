#pragma once

#include "scene/Scene.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"
#include "trace/Trace.h"

namespace pivot::render::fixtures {

/// A small hand-made trace on empty_room.json with every kind of node and roadmap: object
/// guards, connectors, critical nodes, start and goal; two grasps' roadmaps, one with
/// diffusion nodes; a regrasp link with its walk; a walking roadmap. Edge lengths are the
/// steering's, as the planner records them.
inline Trace everyRoadmapKind(const Scene& scene) {
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  const WalkingSteering walking(
      WalkingSettings{scene.planner.walk_turning_radius, scene.planner.walk_linear_max, 0.3});
  Trace t;
  const RoadmapRef object{RoadmapRef::Kind::Object, 0}, regrasp{RoadmapRef::Kind::Regrasp, 0},
      walk{RoadmapRef::Kind::Walk, 0}, g0{RoadmapRef::Kind::Grasp, 0},
      g1{RoadmapRef::Kind::Grasp, 1};

  t.phase(Phase::Walk);
  const Pose2 w[3] = {{0.6, 0.6, 0.0}, {2.6, 0.5, 0.0}, {5.4, 0.7, 1.57}};
  for (int i = 0; i < 3; ++i) t.node(walk, i, w[i], NodeKind::Walk);
  t.edge(walk, 0, 0, 1, walking.path(w[0], w[1]).word(), walking.distance(w[0], w[1]));
  t.edge(walk, 1, 1, 2, walking.path(w[1], w[2]).word(), walking.distance(w[1], w[2]));

  t.phase(Phase::Visibility);
  const Pose2 o[6] = {scene.start,      scene.goal,      {3.0, 3.0, 0.3},
                      {3.0, 1.0, -0.3}, {2.2, 2.7, 0.8}, {3.7, 2.4, 0.0}};
  const NodeKind kinds[6] = {NodeKind::Start, NodeKind::Goal,      NodeKind::Guard,
                             NodeKind::Guard, NodeKind::Connector, NodeKind::Critical};
  for (int i = 0; i < 6; ++i) t.node(object, i, o[i], kinds[i]);
  const int objectEdges[5][2] = {{0, 2}, {2, 5}, {5, 1}, {0, 3}, {4, 2}};
  for (int e = 0; e < 5; ++e) {
    const Pose2 &a = o[objectEdges[e][0]], &b = o[objectEdges[e][1]];
    t.edge(object, e, objectEdges[e][0], objectEdges[e][1], rs.word(a, b).text(),
           rs.distance(a, b));
  }

  t.phase(Phase::Seeding);
  t.node(g0, 0, o[0], NodeKind::Start);
  t.node(g0, 1, o[2], NodeKind::Seed);
  t.node(g0, 2, o[5], NodeKind::Critical);
  auto graspEdge = [&](const RoadmapRef& g, int id, const Pose2& a, int ia, const Pose2& b,
                       int ib) {
    const Pose2 ea = edgePoseForGrasp(scene, a, g.grasp), eb = edgePoseForGrasp(scene, b, g.grasp);
    t.edge(g, id, ia, ib, rs.word(ea, eb).text(), rs.distance(ea, eb));
  };
  graspEdge(g0, 0, o[0], 0, o[2], 1);
  graspEdge(g0, 1, o[2], 1, o[5], 2);
  t.node(g1, 0, o[5], NodeKind::Critical);
  const Pose2 r0 = robotPoseForGrasp(scene, o[5], 0), r1 = robotPoseForGrasp(scene, o[5], 1);
  t.node(regrasp, 0, r0, NodeKind::Critical);
  t.node(regrasp, 1, r1, NodeKind::Critical);
  t.regrasp(0, 0, 1, o[5], 0, 1, walking.path(r0, r1));

  t.phase(Phase::Diffusion);
  const Pose2 d[2] = {{4.1, 3.2, 1.0}, {4.9, 3.0, 0.2}};
  t.node(g1, 1, d[0], NodeKind::Diffusion);
  t.node(g1, 2, d[1], NodeKind::Diffusion);
  t.node(g1, 3, o[1], NodeKind::Goal);
  graspEdge(g1, 0, o[5], 0, d[0], 1);
  graspEdge(g1, 1, d[0], 1, d[1], 2);
  graspEdge(g1, 2, d[1], 2, o[1], 3);
  t.solution(10.0, 1);
  t.phase(Phase::Done);
  return t;
}

}  // namespace pivot::render::fixtures
