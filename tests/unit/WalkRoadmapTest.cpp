#include "regrasp/WalkRoadmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "TestFiles.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

// A scene with everything a walking roadmap needs, built with a fixed seed.
struct Walker {
  explicit Walker(const std::string& sceneFile, std::uint64_t seed = 7, int nodes = 400,
                  Trace* trace = nullptr)
      : scene(loadScene(test::sourceFile(sceneFile))),
        world(scene),
        validator(world),
        steering({scene.planner.walk_turning_radius, scene.planner.walk_linear_max}) {
    WalkRoadmapSettings settings;
    settings.nodes = nodes;
    roadmap = std::make_unique<WalkRoadmap>(scene, world, validator, steering, settings);
    Rng rng(seed);
    roadmap->build(rng, trace);
  }

  Scene scene;
  CollisionWorld world;
  MotionValidator validator;
  WalkingSteering steering;
  std::unique_ptr<WalkRoadmap> roadmap;
};

// Checks a path with a world and validator of its own, not the ones that planned it.
bool independentlyValid(const Scene& scene, const PlanarPath& path, const PrismPart& box) {
  const CollisionWorld world(scene);
  const MotionValidator validator(world);
  return validator.validate(walkingAssembly(scene), path, &box);
}

void expectPose(const Pose2& got, const Pose2& want, double tolerance) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(wrapAngle(got.yaw - want.yaw), 0.0, tolerance);
}

// Whether the path's frame passes x = wallX with y inside (y0, y1): a door or a slot.
bool crosses(const PlanarPath& path, double wallX, double y0, double y1) {
  const int n = static_cast<int>(path.length() / 0.01) + 1;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = path.at(path.length() * i / n), q = path.at(path.length() * (i + 1) / n);
    if ((p.x - wallX) * (q.x - wallX) <= 0.0 && p.y > y0 && p.y < y1) return true;
  }
  return false;
}

// two_passages: the box stands in the slot of wall a (x = 3.5, slot y 1.22..1.78). Grasp 2's
// robot is west of the wall, grasp 0's east of it; the only way round is through wall a's door
// (y 3.225..3.975), the corridor behind it, wall a_2's door (y 4.825..5.575) and back down.
TEST(WalkRoadmap, WalksRoundWallAThroughItsDoor) {
  const Walker w("scenes/two_passages.json");
  const Pose2 object{3.72, 1.5, 0.0};
  const PrismPart box = objectPrismAt(w.scene, object);
  const Pose2 a = robotPoseForGrasp(w.scene, object, 2);
  const Pose2 b = robotPoseForGrasp(w.scene, object, 0);
  ASSERT_LT(a.x, 3.4);
  ASSERT_GT(b.x, 3.6);
  const Assembly body = walkingAssembly(w.scene);
  ASSERT_FALSE(w.world.collides(body, a, &box));
  ASSERT_FALSE(w.world.collides(body, b, &box));
  // No short cut: the direct walk hits the box or the wall.
  ASSERT_FALSE(w.validator.validate(body, w.steering.path(a, b), &box));

  const std::optional<PlanarPath> path = w.roadmap->query(a, b, box);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->start(), a);
  expectPose(path->at(0.0), a, 0.0);
  expectPose(path->end(), b, 1e-9);
  EXPECT_TRUE(independentlyValid(w.scene, *path, box));
  EXPECT_TRUE(crosses(*path, 3.5, 3.225, 3.975)) << "not through wall a's door";
  EXPECT_TRUE(crosses(*path, 4.5, 4.825, 5.575)) << "not through wall a_2's door";
  EXPECT_FALSE(crosses(*path, 3.5, 1.22, 1.78)) << "through the slot the box stands in";
  EXPECT_GT(path->length(), 8.0);
}

// The same walk for many box poses around the slot, each path checked on its own: a query may
// trust roadmap edges far from the box unchecked, and this would catch one it trusted wrongly.
TEST(WalkRoadmap, EveryReturnedWalkIsValidAndMostSlotQueriesSucceed) {
  const Walker w("scenes/two_passages.json");
  const Assembly body = walkingAssembly(w.scene);
  Rng rng(99);
  int feasible = 0, found = 0;
  for (int i = 0; i < 40; ++i) {
    const Pose2 object{3.72 + 0.03 * rng.normal(), 1.5 + 0.03 * rng.normal(), 0.03 * rng.normal()};
    const PrismPart box = objectPrismAt(w.scene, object);
    const Pose2 a = robotPoseForGrasp(w.scene, object, 2);
    const Pose2 b = robotPoseForGrasp(w.scene, object, 0);
    // Ends the validator refuses have no walk at all.
    if (w.world.collides(objectAssembly(w.scene), object) ||
        w.world.distance(body, a, &box) < 2.0 * w.validator.clearance() ||
        w.world.distance(body, b, &box) < 2.0 * w.validator.clearance())
      continue;
    ++feasible;
    const std::optional<PlanarPath> path = w.roadmap->query(a, b, box);
    if (!path) continue;
    ++found;
    EXPECT_EQ(path->start(), a);
    expectPose(path->end(), b, 1e-9);
    EXPECT_TRUE(independentlyValid(w.scene, *path, box)) << "query " << i;
  }
  ASSERT_GT(feasible, 20);
  EXPECT_GE(found, feasible * 9 / 10);
}

// The box beside a roadmap edge, a little off to one side, and a walk between the edge's own
// nodes: the edge passes close to the box, and trusting it unchecked would be a collision.
TEST(WalkRoadmap, EdgesNearTheBoxAreChecked) {
  const Walker w("scenes/two_passages.json", 5, 200);
  const Roadmap& r = w.roadmap->roadmap();
  const Assembly body = walkingAssembly(w.scene);
  int queries = 0, blockedEdges = 0;
  for (int e = 0; e < r.edgeCount(); e += 3) {
    const PlanarPath& edgePath = w.roadmap->edgePath(e, r.edge(e).a);
    const Pose2 mid = edgePath.at(edgePath.length() / 2.0);
    for (const double side : {0.35, 0.5, -0.45}) {
      const Pose2 object{mid.x - side * std::sin(mid.yaw), mid.y + side * std::cos(mid.yaw),
                         mid.yaw};
      const PrismPart box = objectPrismAt(w.scene, object);
      const Pose2& a = r.node(r.edge(e).a).q;
      const Pose2& b = r.node(r.edge(e).b).q;
      if (w.world.collides(objectAssembly(w.scene), object) ||
          w.world.distance(body, a, &box) < 0.01 || w.world.distance(body, b, &box) < 0.01)
        continue;
      ++queries;
      if (!w.validator.validate(body, edgePath, &box)) ++blockedEdges;
      const std::optional<PlanarPath> path = w.roadmap->query(a, b, box);
      if (path) {
        EXPECT_TRUE(independentlyValid(w.scene, *path, box)) << "edge " << e;
      }
    }
  }
  EXPECT_GT(queries, 50);
  EXPECT_GT(blockedEdges, 10);  // the box did block many of the edges
}

// unreachable: a closed cell (inside x 5.1..7.1, y 1.3..3.7); no walk gets in.
TEST(WalkRoadmap, EnclosedGoalHasNoWalk) {
  const Walker w("scenes/unreachable.json", 3, 300);
  const Assembly body = walkingAssembly(w.scene);
  const PrismPart box = objectPrismAt(w.scene, {1.0, 0.8, 0.0});
  const Pose2 a{2.0, 2.5, 0.0}, inside{6.1, 2.5, 0.0}, outside{3.8, 4.3, 1.0};
  ASSERT_FALSE(w.world.collides(body, a, &box));
  ASSERT_FALSE(w.world.collides(body, inside, &box));
  EXPECT_FALSE(w.roadmap->query(a, inside, box).has_value());
  EXPECT_FALSE(w.roadmap->query(inside, a, box).has_value());
  // The roadmap does answer where there is a walk.
  const std::optional<PlanarPath> path = w.roadmap->query(a, outside, box);
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(independentlyValid(w.scene, *path, box));
}

// An open stretch of two_passages' west room with the box standing right on the direct line.
TEST(WalkRoadmap, WalksRoundTheBox) {
  const Walker w("scenes/two_passages.json");
  const Assembly body = walkingAssembly(w.scene);
  const Pose2 a{1.0, 5.0, 0.0}, b{2.6, 5.0, 0.0};
  const PrismPart box = objectPrismAt(w.scene, {1.8, 5.0, 0.3});
  const PlanarPath direct = w.steering.path(a, b);
  ASSERT_TRUE(w.validator.validate(body, direct));
  ASSERT_FALSE(w.validator.validate(body, direct, &box));

  const std::optional<PlanarPath> path = w.roadmap->query(a, b, box);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->start(), a);
  expectPose(path->end(), b, 1e-9);
  EXPECT_TRUE(independentlyValid(w.scene, *path, box));
  EXPECT_GT(path->length(), direct.length());
  // Round it: somewhere the robot's centre is off the line by more than it could be while
  // overlapping the box's span (half the box plus half the robot's depth).
  double offset = 0.0;
  for (int i = 0; i <= 200; ++i)
    offset = std::max(offset, std::abs(path->at(path->length() * i / 200).y - 5.0));
  EXPECT_GT(offset, 0.25 + 0.18);

  // Without the box in the way the direct walk is the answer.
  const PrismPart far = objectPrismAt(w.scene, {1.8, 1.0, 0.0});
  const std::optional<PlanarPath> straight = w.roadmap->query(a, b, far);
  ASSERT_TRUE(straight.has_value());
  EXPECT_DOUBLE_EQ(straight->length(), direct.length());
}

TEST(WalkRoadmap, SameSeedSameRoadmapAndWalk) {
  const Pose2 object{2.5, 1.5, 0.0};
  const auto walkLength = [&](const Walker& w) {
    const std::optional<PlanarPath> path =
        w.roadmap->query(robotPoseForGrasp(w.scene, object, 2),
                         robotPoseForGrasp(w.scene, object, 0), objectPrismAt(w.scene, object));
    return path ? path->length() : -1.0;
  };
  const Walker one("scenes/two_passages.json", 11, 300);
  const Walker two("scenes/two_passages.json", 11, 300);
  const Walker other("scenes/two_passages.json", 12, 300);
  const Roadmap& r1 = one.roadmap->roadmap();
  const Roadmap& r2 = two.roadmap->roadmap();
  ASSERT_EQ(r1.nodeCount(), 300);
  ASSERT_EQ(r1.nodeCount(), r2.nodeCount());
  ASSERT_EQ(r1.edgeCount(), r2.edgeCount());
  for (int i = 0; i < r1.nodeCount(); ++i) EXPECT_EQ(r1.node(i).q, r2.node(i).q);
  for (int e = 0; e < r1.edgeCount(); ++e) {
    EXPECT_EQ(r1.edge(e).a, r2.edge(e).a);
    EXPECT_EQ(r1.edge(e).b, r2.edge(e).b);
    EXPECT_EQ(r1.edge(e).word, r2.edge(e).word);
  }
  const double length = walkLength(one);
  EXPECT_GT(length, 0.0);
  EXPECT_EQ(length, walkLength(two));
  // Another seed is another roadmap (past the door nodes, which every seed shares): the
  // comparison above can fail.
  EXPECT_NE(other.roadmap->roadmap().node(299).q, r1.node(299).q);
}

TEST(WalkRoadmap, EveryDoorGetsANodeFacingThrough) {
  // two_passages' doors, between the walls' ends: x = 3.5, 4.5, 9 and 10 at y = 3.6, 5.2, 4.4
  // and 6.0; each 0.75 m wide for a robot 0.62 m across.
  // The robot is not symmetric front to back, so each door has a node facing each way.
  const Walker w("scenes/two_passages.json", 3, 40);
  const Roadmap& r = w.roadmap->roadmap();
  for (const auto& [x, y] : {std::pair{3.5, 3.6}, {4.5, 5.2}, {9.0, 4.4}, {10.0, 6.0}}) {
    bool east = false, west = false;
    for (int i = 0; i < r.nodeCount(); ++i) {
      const Pose2& q = r.node(i).q;
      if (std::hypot(q.x - x, q.y - y) > 0.01 || std::abs(std::sin(q.yaw)) > 1e-6) continue;
      (std::cos(q.yaw) > 0.0 ? east : west) = true;
    }
    EXPECT_TRUE(east) << "no node facing east through the door at " << x << ", " << y;
    EXPECT_TRUE(west) << "no node facing west through the door at " << x << ", " << y;
  }
}

// two_passages_room, seed 50: the box stands in slot b (x = 9, y 2.22..2.78), pushed from the
// west as far as the robot can follow it. The walk to its east side goes through door b
// (9, 4.4), the 0.8 m corridor behind it and door b2 (10, 6). With a single node per door the
// corridor got no pose behind door b, and no regrasp at slot b could be planned.
TEST(WalkRoadmap, WalksRoundSlotBThroughTheCorridorInTheRoomMesh) {
  const Walker w("scenes/two_passages_room.json", 50, 600);
  const Pose2 box{9.28, 2.5, 0.0};
  const PrismPart part = objectPrismAt(w.scene, box);
  const std::optional<PlanarPath> walk =
      w.roadmap->query({box.x - 0.58, 2.5, 0.0}, {box.x + 0.58, 2.5, std::numbers::pi}, part);
  ASSERT_TRUE(walk.has_value());
  EXPECT_TRUE(independentlyValid(w.scene, *walk, part));
  EXPECT_TRUE(crosses(*walk, 9.0, 4.025, 4.775)) << "not through door b";
}

// Every edge's two paths join its nodes exactly where they are, and are free of the obstacles.
TEST(WalkRoadmap, EdgePathsJoinTheirNodesBothWays) {
  const Walker w("scenes/two_passages.json", 5, 200);
  const Roadmap& r = w.roadmap->roadmap();
  ASSERT_GT(r.edgeCount(), r.nodeCount());
  const CollisionWorld world(w.scene);
  const MotionValidator validator(world);
  const Assembly body = walkingAssembly(w.scene);
  for (int e = 0; e < r.edgeCount(); ++e) {
    const RoadmapEdge& edge = r.edge(e);
    const PlanarPath& there = w.roadmap->edgePath(e, edge.a);
    const PlanarPath& back = w.roadmap->edgePath(e, edge.b);
    EXPECT_EQ(there.start(), r.node(edge.a).q);
    EXPECT_EQ(back.start(), r.node(edge.b).q);
    expectPose(there.end(), r.node(edge.b).q, 1e-9);
    expectPose(back.end(), r.node(edge.a).q, 1e-9);
    EXPECT_EQ(edge.word, there.word());
    EXPECT_DOUBLE_EQ(edge.length, there.length());
    if (e % 5 == 0) {
      EXPECT_TRUE(validator.validate(body, there)) << "edge " << e;
      EXPECT_TRUE(validator.validate(body, back)) << "edge " << e;
    }
  }
}

TEST(WalkRoadmap, TraceRecordsEveryNodeAndEdge) {
  Trace trace;
  const Walker w("scenes/one_passage.json", 2, 150, &trace);
  const Roadmap& r = w.roadmap->roadmap();
  int nodes = 0, edges = 0;
  for (const TraceEvent& e : trace.events()) {
    EXPECT_EQ(e.roadmap.kind, RoadmapRef::Kind::Walk);
    if (e.type == TraceEvent::Type::Node) {
      ASSERT_EQ(e.id, nodes);
      EXPECT_EQ(e.q, r.node(e.id).q);
      EXPECT_EQ(e.kind, NodeKind::Walk);
      ++nodes;
    } else if (e.type == TraceEvent::Type::Edge) {
      ASSERT_EQ(e.id, edges);
      EXPECT_EQ(e.a, r.edge(e.id).a);
      EXPECT_EQ(e.b, r.edge(e.id).b);
      EXPECT_EQ(e.word, r.edge(e.id).word);
      EXPECT_EQ(e.length, r.edge(e.id).length);
      // An edge comes after both of its nodes.
      EXPECT_LT(std::max(e.a, e.b), nodes);
      ++edges;
    }
  }
  EXPECT_EQ(nodes, r.nodeCount());
  EXPECT_EQ(edges, r.edgeCount());
}

}  // namespace
}  // namespace pivot
