// Pivoting sequences: the box rotated about alternating end vertices of its supporting edge
// along straight lines (pushed and pulled), arcs, cusps and turns in place, kept free of
// obstacles, ending on the planned pose; and the same on planned reference scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "geometry/PlanarPath.h"
#include "motion/PivotingSequence.h"
#include "pipeline/PlanningRun.h"
#include "regrasp/PlanExtraction.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The -x face: the robot stands behind the box and pushes it along the edge frame's +x.
constexpr int kBackFace = 2;

Scene boxScene() {
  Scene scene;  // a 0.5 x 0.5 x 0.7 box and HRP-2's footprint
  scene.grasps = faceGrasps(scene.object_sx, scene.object_sy, scene.robot);
  return scene;
}

PlanarPath pathFrom(const Pose2& start, std::initializer_list<PathPiece> pieces) {
  PlanarPath path(start, 0.5);
  for (const PathPiece& p : pieces) path.append(p);
  return path;
}

PathPiece piece(PathPiece::Kind kind, double length, bool forward) {
  return {kind, length, forward, {}};
}

// Distance from the edge frame's origin to `path`, sampled every millimetre.
double distanceToPath(const PlanarPath& path, const Pose2& edge) {
  double best = std::numeric_limits<double>::infinity();
  for (double s = 0.0; s <= path.length() + 5e-4; s += 1e-3)
    best = std::min(best, planarDistance(path.at(s), edge));
  return best;
}

// Distance from the edge frame's origin to the polyline of a segment's sampled edge frames.
double distanceToSamples(const PlanSegment& seg, const Pose2& edge) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < seg.samples.size(); ++i) {
    const Pose2 a = *seg.samples[i].edge, b = *seg.samples[i + 1].edge;
    const double dx = b.x - a.x, dy = b.y - a.y, n = dx * dx + dy * dy;
    const double t =
        n > 0.0 ? std::clamp(((edge.x - a.x) * dx + (edge.y - a.y) * dy) / n, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(edge.x - a.x - t * dx, edge.y - a.y - t * dy));
  }
  return best;
}

// What every sequence must be: rotations of at most max_angle about the vertex named, about
// alternating vertices, chained, starting at the first sample and ending on the last within
// 1 cm and 1 deg, each end within the tolerance of the path (measured independently).
template <typename Distance>
double expectValidSequence(const Scene& scene, const PlanSegment& seg, const PivotingSequence& seq,
                           const PivotingSettings& settings, Distance distance) {
  EXPECT_TRUE(seq.ok) << seq.message;
  EXPECT_EQ(seq.phaseCount(), seq.pivotCount() + 2);
  const Pose2 first = *seg.samples.front().edge;
  const Pose2 last = seg.samples.back().object;
  EXPECT_LT(planarDistance(seq.start_edge, first), 1e-12);
  double worst = 0.0;
  for (std::size_t i = 0; i < seq.pivots.size(); ++i) {
    const Pivot& p = seq.pivots[i];
    EXPECT_LE(std::abs(p.angle), settings.max_angle + 1e-12) << i;
    EXPECT_TRUE(p.vertex == 0 || p.vertex == 1);
    if (i > 0) {
      EXPECT_NE(p.vertex, seq.pivots[i - 1].vertex) << "pivot " << i << " does not alternate";
      EXPECT_LT(planarDistance(p.edgeBefore, seq.pivots[i - 1].edgeAfter), 1e-12);
      EXPECT_LT(angleDistance(p.edgeBefore, seq.pivots[i - 1].edgeAfter), 1e-12);
    }
    // The vertex is the named end of the supporting edge, and it does not move.
    const Pose2 before =
        compose(p.edgeBefore, {seq.vertices[p.vertex].x(), seq.vertices[p.vertex].y(), 0.0});
    const Pose2 after =
        compose(p.edgeAfter, {seq.vertices[p.vertex].x(), seq.vertices[p.vertex].y(), 0.0});
    EXPECT_NEAR(before.x, p.center.x(), 1e-12);
    EXPECT_NEAR(before.y, p.center.y(), 1e-12);
    EXPECT_NEAR(after.x, p.center.x(), 1e-9);
    EXPECT_NEAR(after.y, p.center.y(), 1e-9);
    EXPECT_NEAR(wrapAngle(p.edgeAfter.yaw - p.edgeBefore.yaw), p.angle, 1e-12);
    // The box is attached to the edge as the grasp says.
    EXPECT_LT(planarDistance(p.objectAfter, objectPoseFromEdge(scene, p.edgeAfter, seg.grasp)),
              1e-9);
    const double d = distance(p.edgeAfter);
    EXPECT_LE(d, settings.tolerance + 1e-6) << "pivot " << i;
    worst = std::max(worst, d);
  }
  EXPECT_LE(worst, seq.max_deviation + 1e-6);
  const Pose2 end = seq.pivots.empty() ? seq.start_edge : seq.pivots.back().edgeAfter;
  EXPECT_LT(planarDistance(end, seq.end_edge), 1e-12);
  const Pose2 object = objectPoseFromEdge(scene, end, seg.grasp);
  EXPECT_LT(planarDistance(object, last), settings.final_tolerance_m);
  EXPECT_LT(angleDistance(object, last), settings.final_tolerance_rad);
  EXPECT_NEAR(seq.final_error_m, planarDistance(object, last), 1e-9);
  return worst;
}

const FootprintFree kNothing = [](const Pose2&) { return true; };

int pivotsAtLeast(const PivotingSequence& seq, double angle) {
  return static_cast<int>(std::count_if(seq.pivots.begin(), seq.pivots.end(), [&](const Pivot& p) {
    return std::abs(p.angle) >= angle;
  }));
}

TEST(PivotingSequence, StraightPushAlternatesFullPivots) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  const PlanarPath path = pathFrom({1.0, 1.0, 0.0}, {piece(PathPiece::Kind::Straight, 2.0, true)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  const double worst = expectValidSequence(scene, seg, seq, settings,
                                           [&](const Pose2& e) { return distanceToPath(path, e); });
  // A pivot of 0.2 rad advances a 0.5 m edge by 0.5 sin(0.1) = 5 cm: 40 pivots for 2 m.
  EXPECT_GE(seq.pivotCount(), 40);
  EXPECT_LE(seq.pivotCount(), 48);
  EXPECT_GE(pivotsAtLeast(seq, 0.18), 30);
  // Straight lines are followed within millimetres; the final correction may overshoot the
  // path's end by a few more.
  EXPECT_LT(worst, 0.01);
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i)
    EXPECT_LT(distanceToPath(path, seq.pivots[static_cast<std::size_t>(i)].edgeAfter), 0.003);
  // Pushing: the left vertex turns the box counterclockwise, the right one clockwise; the box
  // swings symmetrically, so the first pivot is a half one.
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i) {
    const Pivot& p = seq.pivots[static_cast<std::size_t>(i)];
    EXPECT_GT(p.vertex == 0 ? p.angle : -p.angle, 0.0) << i;
  }
  EXPECT_EQ(seq.pivots.front().vertex, 0);
  EXPECT_NEAR(seq.pivots.front().angle, settings.max_angle / 2.0, 0.01);
  for (const Pivot& p : seq.pivots) EXPECT_LE(std::abs(wrapAngle(p.edgeAfter.yaw)), 0.12);
}

TEST(PivotingSequence, StraightPullGoesBackwards) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  // The robot walks backwards, pulling the box after it.
  const PlanarPath path = pathFrom({3.0, 1.0, 0.0}, {piece(PathPiece::Kind::Straight, 2.0, false)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  const double worst = expectValidSequence(scene, seg, seq, settings,
                                           [&](const Pose2& e) { return distanceToPath(path, e); });
  EXPECT_GE(seq.pivotCount(), 40);
  EXPECT_LE(seq.pivotCount(), 48);
  EXPECT_LT(worst, 0.01);
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i) {
    const Pivot& p = seq.pivots[static_cast<std::size_t>(i)];
    EXPECT_LT(p.vertex == 0 ? p.angle : -p.angle, 0.0) << i;
    EXPECT_LE(p.edgeAfter.x, p.edgeBefore.x + 1e-3) << i;  // never forwards
  }
  EXPECT_NEAR(seq.end_edge.x, 1.0, 0.01);
}

TEST(PivotingSequence, ArcAlternatesUnequalPivots) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  // A left turn at the planner's radius of 0.5 m for the edge midpoint: the inner (left) vertex
  // runs on a 0.25 m circle, the outer on 0.75 m.
  const PlanarPath path = pathFrom({2.0, 1.0, 0.0}, {piece(PathPiece::Kind::Left, 1.5, true)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  const double worst = expectValidSequence(scene, seg, seq, settings,
                                           [&](const Pose2& e) { return distanceToPath(path, e); });
  EXPECT_LT(worst, 0.01);
  double left = 0.0, right = 0.0;
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i) {
    const Pivot& p = seq.pivots[static_cast<std::size_t>(i)];
    (p.vertex == 0 ? left : right) += p.angle;
  }
  // Turning left by 3 rad: the left pivots turn the box counterclockwise by far more than the
  // right ones turn it back.
  EXPECT_GT(left, 2.0 * -right);
  EXPECT_LT(right, 0.0);
  EXPECT_NEAR(left + right, 3.0, 0.2);
}

TEST(PivotingSequence, CuspReversesTheDirection) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  // An S with a cusp, as Reeds-Shepp paths have: forwards left, then backwards right and
  // straight.
  const PlanarPath path = pathFrom({2.0, 2.0, 0.0}, {piece(PathPiece::Kind::Left, 0.8, true),
                                                     piece(PathPiece::Kind::Right, 0.8, false),
                                                     piece(PathPiece::Kind::Straight, 0.5, false)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  const double worst = expectValidSequence(scene, seg, seq, settings,
                                           [&](const Pose2& e) { return distanceToPath(path, e); });
  EXPECT_LT(worst, 0.01);
  // Pivots advancing (left vertex counterclockwise) before the cusp, backing after it.
  const Pose2 cusp = path.at(0.8);
  int forwards = 0, backwards = 0;
  bool reversed = false;
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i) {
    const Pivot& p = seq.pivots[static_cast<std::size_t>(i)];
    const bool advancing = (p.vertex == 0 ? p.angle : -p.angle) > 0.0;
    if (!reversed && planarDistance(p.edgeAfter, cusp) < 0.01) reversed = true;
    if (!reversed) forwards += advancing ? 1 : -100;
    if (reversed && planarDistance(p.edgeBefore, cusp) > 0.05) backwards += advancing ? -100 : 1;
  }
  EXPECT_TRUE(reversed);
  EXPECT_GT(forwards, 10);
  EXPECT_GT(backwards, 20);
}

TEST(PivotingSequence, RotationInPlaceTurnsAboutBothVertices) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  PathPiece turn{PathPiece::Kind::Linear, 1.0, true, {0.0, 0.0, 1.2}};
  const PlanarPath path = pathFrom({2.0, 2.0, 0.3}, {turn});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  const Pose2 centre = path.start();
  const double worst = expectValidSequence(
      scene, seg, seq, settings, [&](const Pose2& e) { return planarDistance(centre, e); });
  EXPECT_LE(worst, settings.tolerance);
  double total = 0.0;
  for (const Pivot& p : seq.pivots) total += p.angle;
  EXPECT_NEAR(total, 1.2, 1.0 * kDeg);
  // Both vertices turn the box the same way; 1.2 rad takes at least 6 pivots.
  for (int i = 0; i + seq.correction_pivots < seq.pivotCount(); ++i)
    EXPECT_GT(seq.pivots[static_cast<std::size_t>(i)].angle, 0.0) << i;
  EXPECT_GE(seq.pivotCount(), 6);
}

// Box footprint corners at `object`.
std::array<Eigen::Vector2d, 4> corners(const Scene& scene, const Pose2& object) {
  std::array<Eigen::Vector2d, 4> out;
  for (int i = 0; i < 4; ++i) {
    const Pose2 c = compose(object, {(i & 1 ? 0.5 : -0.5) * scene.object_sx,
                                     (i & 2 ? 0.5 : -0.5) * scene.object_sy, 0.0});
    out[static_cast<std::size_t>(i)] = {c.x, c.y};
  }
  return out;
}

// True when the box swept by every pivot stays free, checked at 1/100 of each rotation.
bool sweepsFree(const PivotingSequence& seq, const FootprintFree& free) {
  for (int phase = 1; phase <= seq.pivotCount(); ++phase) {
    for (int k = 0; k <= 100; ++k) {
      const Pose2 edge = edgePoseAt(seq, phase, k / 100.0);
      if (!free(compose(edge, seq.object_in_edge))) return false;
    }
  }
  return true;
}

TEST(PivotingSequence, NarrowPlacesTakeSmallerPivots) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  const PlanarPath path = pathFrom({1.0, 1.0, 0.0}, {piece(PathPiece::Kind::Straight, 2.0, true)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  // A wall along the box's left side, 1 cm from it where x is in [1.8, 2.6]: a full pivot would
  // swing the box's far corner 5 cm into it.
  const FootprintFree wall = [&](const Pose2& object) {
    for (const Eigen::Vector2d& c : corners(scene, object))
      if (c.y() > 1.26 && c.x() > 1.8 && c.x() < 2.6) return false;
    return true;
  };
  const PivotingSequence free = planPivoting(scene, seg, kNothing, settings);
  const PivotingSequence narrow = planPivoting(scene, seg, wall, settings);
  expectValidSequence(scene, seg, narrow, settings,
                      [&](const Pose2& e) { return distanceToPath(path, e); });
  EXPECT_TRUE(sweepsFree(narrow, wall));
  EXPECT_FALSE(sweepsFree(free, wall));  // the open-floor sequence would hit it
  EXPECT_GT(narrow.pivotCount(), free.pivotCount() + 10);
  // Beside the wall the pivots are small; away from it, full again.
  double besideWall = 0.0;
  for (const Pivot& p : narrow.pivots) {
    if (p.objectAfter.x > 2.0 && p.objectAfter.x < 2.4)
      besideWall = std::max(besideWall, std::abs(p.angle));
  }
  EXPECT_GT(besideWall, 0.0);
  EXPECT_LT(besideWall, 0.1);
  EXPECT_GE(pivotsAtLeast(narrow, 0.18), 10);
}

TEST(PivotingSequence, BlockedPathFailsWithTheSampleAndDistance) {
  const Scene scene = boxScene();
  const PlanarPath path = pathFrom({1.0, 1.0, 0.0}, {piece(PathPiece::Kind::Straight, 2.0, true)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  // A wall across the path at x = 2.3: the box's front reaches it when the edge is at 1.8.
  const FootprintFree wall = [&](const Pose2& object) {
    for (const Eigen::Vector2d& c : corners(scene, object))
      if (c.x() > 2.3) return false;
    return true;
  };
  const PivotingSequence seq = planPivoting(scene, seg, wall);
  EXPECT_FALSE(seq.ok);
  EXPECT_NE(seq.message.find("sample " + std::to_string(seq.failed_sample)), std::string::npos)
      << seq.message;
  EXPECT_NE(seq.message.find("s = "), std::string::npos) << seq.message;
  EXPECT_NEAR(seq.failed_arc_length, 0.8, 0.05) << seq.message;
  EXPECT_NEAR(planarDistance(*seg.samples[seq.failed_sample].edge, path.start()),
              seq.failed_arc_length, 0.02);
  // What was made up to there is sound.
  EXPECT_TRUE(sweepsFree(seq, wall));

  // A box that cannot move at all: everything collides.
  const PivotingSequence stuck = planPivoting(scene, seg, [](const Pose2&) { return false; });
  EXPECT_FALSE(stuck.ok);
  EXPECT_EQ(stuck.failed_sample, 0);
  EXPECT_NE(stuck.message.find("collides"), std::string::npos) << stuck.message;
}

TEST(PivotingSequence, RefusesWhatIsNotATransfer) {
  const Scene scene = boxScene();
  PlanSegment transit;
  transit.type = PlanSegment::Type::Transit;
  transit.samples.push_back({});
  EXPECT_FALSE(planPivoting(scene, transit, kNothing).ok);
  PlanSegment empty;
  EXPECT_FALSE(planPivoting(scene, empty, kNothing).ok);
  PlanSegment badGrasp =
      sampleTransfer(scene, 0, pathFrom({1, 1, 0}, {piece(PathPiece::Kind::Straight, 0.5, true)}));
  badGrasp.grasp = 7;
  const PivotingSequence seq = planPivoting(scene, badGrasp, kNothing);
  EXPECT_FALSE(seq.ok);
  EXPECT_NE(seq.message.find("grasp 7"), std::string::npos) << seq.message;
}

TEST(PivotingSequence, StandingStillNeedsNoPivot) {
  const Scene scene = boxScene();
  PlanSegment seg = sampleTransfer(scene, 1, pathFrom({1, 1, 0.4}, {}));
  ASSERT_EQ(seg.samples.size(), 1u);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing);
  EXPECT_TRUE(seq.ok) << seq.message;
  EXPECT_EQ(seq.pivotCount(), 0);
  EXPECT_EQ(seq.phaseCount(), 2);
}

TEST(PivotingSequence, TiltUpPivotAndSetDown) {
  const Scene scene = boxScene();
  const PivotingSettings settings;
  const PlanarPath path = pathFrom({1.0, 1.0, 0.0}, {piece(PathPiece::Kind::Straight, 0.5, true)});
  const PlanSegment seg = sampleTransfer(scene, kBackFace, path);
  const PivotingSequence seq = planPivoting(scene, seg, kNothing, settings);
  ASSERT_TRUE(seq.ok) << seq.message;
  ASSERT_GE(seq.pivotCount(), 2);
  const double hx = scene.object_sx / 2, hy = scene.object_sy / 2, hz = scene.object_sz / 2;
  // The supporting edge is the box's bottom edge on the robot's side (its -x face here).
  EXPECT_NEAR(seq.vertices[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(seq.vertices[0].y(), hy, 1e-12);
  EXPECT_NEAR(seq.vertices[1].y(), -hy, 1e-12);
  auto corner = [&](const Eigen::Isometry3d& box, double x, double y, double z) {
    return Eigen::Vector3d(box * Eigen::Vector3d(x, y, z));
  };
  // Flat at the start and the end, the centre half the height up.
  const Eigen::Isometry3d start = boxPoseAt(seq, 0, 0.0);
  EXPECT_NEAR(start.translation().x(), seg.samples.front().object.x, 1e-12);
  EXPECT_NEAR(start.translation().z(), hz, 1e-12);
  EXPECT_NEAR(corner(start, hx, hy, -hz).z(), 0.0, 1e-12);
  const Eigen::Isometry3d end = boxPoseAt(seq, seq.phaseCount() - 1, 1.0);
  EXPECT_NEAR(end.translation().x(), seq.pivots.back().objectAfter.x, 1e-12);
  EXPECT_NEAR(end.translation().y(), seq.pivots.back().objectAfter.y, 1e-12);
  EXPECT_NEAR(corner(end, hx, -hy, -hz).z(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(tiltAt(seq, seq.phaseCount() - 1, 1.0), 0.0);
  // Tilted up: the supporting edge stays on the floor, the far bottom edge lifts by
  // 0.5 sin(0.1), and the top leans towards the robot (-x).
  const Eigen::Isometry3d up = boxPoseAt(seq, 0, 1.0);
  EXPECT_DOUBLE_EQ(tiltAt(seq, 0, 1.0), settings.tilt);
  EXPECT_NEAR(corner(up, -hx, hy, -hz).z(), 0.0, 1e-12);
  EXPECT_NEAR(corner(up, -hx, -hy, -hz).z(), 0.0, 1e-12);
  EXPECT_NEAR(corner(up, -hx, -hy, -hz).x(), corner(start, -hx, -hy, -hz).x(), 1e-12);
  EXPECT_NEAR(corner(up, hx, 0.0, -hz).z(), scene.object_sx * std::sin(settings.tilt), 1e-12);
  EXPECT_LT(corner(up, 0.0, 0.0, hz).x(), corner(start, 0.0, 0.0, hz).x() - 0.05);
  EXPECT_NEAR(tiltAt(seq, 0, 0.5), settings.tilt / 2.0, 1e-12);
  // While pivoting, the box stays tilted and its pivot vertex stays put on the floor.
  for (int phase = 1; phase <= seq.pivotCount(); ++phase) {
    const Pivot& p = seq.pivots[static_cast<std::size_t>(phase - 1)];
    const double side = p.vertex == 0 ? hy : -hy;
    for (double u : {0.0, 0.3, 0.7, 1.0}) {
      EXPECT_DOUBLE_EQ(tiltAt(seq, phase, u), settings.tilt);
      const Eigen::Vector3d v = corner(boxPoseAt(seq, phase, u), -hx, side, -hz);
      EXPECT_NEAR(v.x(), p.center.x(), 1e-12);
      EXPECT_NEAR(v.y(), p.center.y(), 1e-12);
      EXPECT_NEAR(v.z(), 0.0, 1e-12);
    }
    const Pose2 mid = edgePoseAt(seq, phase, 0.5);
    EXPECT_NEAR(wrapAngle(mid.yaw - p.edgeBefore.yaw), p.angle / 2.0, 1e-12);
  }
  // Phases join: the end of one is the start of the next.
  for (int phase = 0; phase + 1 < seq.phaseCount(); ++phase) {
    EXPECT_TRUE(boxPoseAt(seq, phase, 1.0).isApprox(boxPoseAt(seq, phase + 1, 0.0), 1e-12));
  }
}

// Plans a reference scene as the planner's tests do.
Plan planScene(const Scene& scene, std::uint64_t seed) {
  RegraspSettings settings;
  settings.seed = seed;
  settings.time_limit_s = scene.planner.time_limit_s;
  RegraspPlanner planner(scene, settings);
  return runPlanning(planner, scene, settings).plan;
}

class PlannedScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(PlannedScenes, EveryTransferBecomesFreePivotsEndingOnThePlan) {
  const Scene scene = loadScene(test::sourceFile(std::string("scenes/") + GetParam() + ".json"));
  const Plan plan = planScene(scene, 1);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.message;
  const CollisionWorld world(scene);
  const FootprintFree free = boxFootprintFree(world, scene);
  const PivotingSettings settings;
  int transfers = 0;
  for (const PlanSegment& seg : plan.segments) {
    if (seg.type != PlanSegment::Type::Transfer) continue;
    ++transfers;
    SCOPED_TRACE("transfer " + std::to_string(transfers));
    const PivotingSequence seq = planPivoting(scene, seg, free, settings);
    ASSERT_TRUE(seq.ok) << seq.message;
    expectValidSequence(scene, seg, seq, settings,
                        [&](const Pose2& e) { return distanceToSamples(seg, e); });
    EXPECT_TRUE(sweepsFree(seq, free));
    // Roughly one pivot per 5 cm of the path on open floor, more in narrow places.
    double length = 0.0;
    for (std::size_t i = 1; i < seg.samples.size(); ++i)
      length += planarDistance(*seg.samples[i - 1].edge, *seg.samples[i].edge);
    EXPECT_GE(seq.pivotCount(), length / 0.06);
  }
  EXPECT_EQ(transfers, plan.regrasps() + 1);
}

INSTANTIATE_TEST_SUITE_P(Seed1, PlannedScenes,
                         ::testing::Values("open_room", "one_passage", "two_passages"));

}  // namespace
}  // namespace pivot
