#include "plan/PlanValidator.h"

#include <cmath>
#include <cstdio>

#include "collision/Assembly.h"
#include "collision/MotionValidator.h"
#include "geometry/PlanarPath.h"

namespace pivot {

namespace {

std::string poseText(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g, %.6g]", p.x, p.y, p.yaw);
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

class Checker {
 public:
  Checker(const Scene& scene, const CollisionWorld& world, const Plan& plan,
          const PlanTolerances& tol)
      : scene_(scene), world_(world), plan_(plan), tol_(tol), motion_(world, tol.clearance_m) {}

  PlanReport run() {
    try {
      checkAll();
    } catch (const PlanViolation& v) {
      report_.violation = v;
    }
    return report_;
  }

 private:
  [[noreturn]] void fail(int segment, int sample, const std::string& what) {
    throw PlanViolation{segment, sample, what};
  }

  bool same(const Pose2& a, const Pose2& b) const {
    return planarDistance(a, b) <= tol_.pose_m && angleDistance(a, b) <= tol_.pose_rad;
  }

  void expectSame(int seg, int k, const char* what, const Pose2& actual, const Pose2& expected) {
    if (!same(actual, expected))
      fail(seg, k,
           std::string(what) + " is " + poseText(actual) + ", expected " + poseText(expected));
  }

  void checkGrasp(int seg, int g) {
    if (g < 0 || g >= static_cast<int>(scene_.grasps.size()))
      fail(seg, -1,
           "grasp " + std::to_string(g) + " is not a grasp of the scene (it has " +
               std::to_string(scene_.grasps.size()) + ")");
  }

  void checkStep(int seg, int k, const char* what, const Pose2& a, const Pose2& b) {
    const double d = planarDistance(a, b), r = angleDistance(a, b);
    if (d > tol_.max_step_m + 1e-9)
      fail(seg, k,
           std::string(what) + " moves " + num(d) + " m from the previous sample (at most " +
               num(tol_.max_step_m) + " m)");
    if (r > tol_.max_step_rad + 1e-9)
      fail(seg, k,
           std::string(what) + " turns " + num(r) + " rad from the previous sample (at most " +
               num(tol_.max_step_rad) + " rad)");
  }

  // The edge frame must move like a car: along its heading (no sideways slip), turning no
  // tighter than the turning radius.
  void checkCarLike(int seg, int k, const Pose2& a, const Pose2& b) {
    const double dth = wrapAngle(b.yaw - a.yaw);
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double chord = std::hypot(dx, dy);
    // The chord of a circular arc points along the mean heading.
    const double mean = a.yaw + dth / 2.0;
    const double slip = -std::sin(mean) * dx + std::cos(mean) * dy;
    if (std::abs(slip) > tol_.slip_m)
      fail(seg, k,
           "the edge frame slips sideways by " + num(std::abs(slip)) +
               " m (it must move like a car)");
    const double radius = scene_.planner.turning_radius;
    const double needed = 2.0 * radius * std::sin(std::abs(dth) / 2.0);
    if (chord < needed * (1.0 - 1e-6) - 1e-9)
      fail(seg, k,
           "the edge frame turns tighter than the turning radius " + num(radius) + " m (turns " +
               num(std::abs(dth)) + " rad over " + num(chord) + " m)");
  }

  void checkFree(int seg, int k, const Assembly& a, const Pose2& frame, const PrismPart* also,
                 const char* what) {
    if (!world_.collides(a, frame, also)) return;
    std::vector<std::string> hit = world_.obstaclesHit(a, frame);
    std::string names;
    for (const std::string& n : hit) names += (names.empty() ? "'" : ", '") + n + "'";
    if (names.empty()) names = "the box";
    fail(seg, k, std::string(what) + " at " + poseText(frame) + " collides with " + names);
  }

  void checkMotion(int seg, int k, const Assembly& a, const Pose2& from, const Pose2& to,
                   const PrismPart* also, const char* what) {
    PlanarPath path(from, 1.0);
    PathPiece piece;
    piece.kind = PathPiece::Kind::Linear;
    piece.delta = {to.x - from.x, to.y - from.y, wrapAngle(to.yaw - from.yaw)};
    piece.length = std::hypot(piece.delta.x, piece.delta.y) + std::abs(piece.delta.yaw);
    path.append(piece);
    double contact = 0.0;
    if (!motion_.validate(a, path, also, &contact)) {
      const std::string name = world_.nearestObstacle(a, path.at(contact), also);
      fail(seg, k,
           std::string(what) + " comes closer than " + num(2.0 * tol_.clearance_m) + " m to " +
               (name == "the box" ? name : "'" + name + "'") +
               " between this sample and the previous one");
    }
  }

  void checkTransfer(int seg, const PlanSegment& s) {
    checkGrasp(seg, s.grasp);
    const Assembly solid = transferAssembly(scene_, s.grasp);
    for (int k = 0; k < static_cast<int>(s.samples.size()); ++k) {
      const PlanSample& p = s.samples[static_cast<std::size_t>(k)];
      expectSame(seg, k, "the robot", p.robot, robotPoseForGrasp(scene_, p.object, s.grasp));
      if (!p.edge) fail(seg, k, "a transfer sample needs an edge frame");
      expectSame(seg, k, "the edge frame", *p.edge, edgePoseForGrasp(scene_, p.object, s.grasp));
      checkFree(seg, k, solid, p.object, nullptr, "the robot holding the box");
      if (k == 0) continue;
      const PlanSample& q = s.samples[static_cast<std::size_t>(k - 1)];
      checkStep(seg, k, "the box", q.object, p.object);
      checkStep(seg, k, "the robot", q.robot, p.robot);
      checkStep(seg, k, "the edge frame", *q.edge, *p.edge);
      checkCarLike(seg, k, *q.edge, *p.edge);
      checkMotion(seg, k, solid, q.object, p.object, nullptr, "the robot holding the box");
      report_.object_path_m += planarDistance(q.object, p.object);
    }
  }

  void checkTransit(int seg, const PlanSegment& s) {
    checkGrasp(seg, s.from_grasp);
    checkGrasp(seg, s.to_grasp);
    const Pose2 box = s.samples.front().object;
    checkFree(seg, 0, objectAssembly(scene_), box, nullptr, "the box");
    const PrismPart standing = objectPrismAt(scene_, box);
    const Assembly walker = walkingAssembly(scene_);
    expectSame(seg, 0, "the robot", s.samples.front().robot,
               robotPoseForGrasp(scene_, box, s.from_grasp));
    const int last = static_cast<int>(s.samples.size()) - 1;
    expectSame(seg, last, "the robot", s.samples.back().robot,
               robotPoseForGrasp(scene_, box, s.to_grasp));
    for (int k = 0; k <= last; ++k) {
      const PlanSample& p = s.samples[static_cast<std::size_t>(k)];
      if (!same(p.object, box))
        fail(seg, k,
             "the box moves during a transit (it is at " + poseText(p.object) + ", was at " +
                 poseText(box) + ")");
      checkFree(seg, k, walker, p.robot, &standing, "the walking robot");
      if (k == 0) continue;
      const PlanSample& q = s.samples[static_cast<std::size_t>(k - 1)];
      checkStep(seg, k, "the robot", q.robot, p.robot);
      checkMotion(seg, k, walker, q.robot, p.robot, &standing, "the walking robot");
      report_.walk_m += planarDistance(q.robot, p.robot);
    }
  }

  void checkAll() {
    if (plan_.status != PlanStatus::Solved)
      fail(-1, -1,
           std::string("the plan's status is '") + statusName(plan_.status) + "'" +
               (plan_.message.empty() ? "" : " (" + plan_.message + ")") + ": not a solution");
    if (plan_.turning_radius < scene_.planner.turning_radius - 1e-12)
      fail(-1, -1,
           "the plan was made with turning radius " + num(plan_.turning_radius) +
               " m, the scene asks for " + num(scene_.planner.turning_radius) + " m");
    if (plan_.segments.empty()) {
      if (!same(scene_.start, scene_.goal))
        fail(-1, -1, "the plan has no segments but start is not goal");
      return;
    }
    const PlanSample& first = plan_.segments.front().samples.front();
    expectSame(0, 0, "the box's first pose", first.object, scene_.start);
    const PlanSegment* previous = nullptr;
    for (int seg = 0; seg < static_cast<int>(plan_.segments.size()); ++seg) {
      const PlanSegment& s = plan_.segments[static_cast<std::size_t>(seg)];
      if (previous) {
        const PlanSample& end = previous->samples.back();
        const PlanSample& begin = s.samples.front();
        expectSame(seg, 0, "the box", begin.object, end.object);
        expectSame(seg, 0, "the robot", begin.robot, end.robot);
        const int held =
            previous->type == PlanSegment::Type::Transfer ? previous->grasp : previous->to_grasp;
        const int next = s.type == PlanSegment::Type::Transfer ? s.grasp : s.from_grasp;
        if (held != next)
          fail(seg, 0,
               "starts with grasp " + std::to_string(next) +
                   " but the previous segment ends with grasp " + std::to_string(held));
      }
      if (s.type == PlanSegment::Type::Transfer) {
        ++report_.transfers;
        checkTransfer(seg, s);
      } else {
        ++report_.transits;
        checkTransit(seg, s);
      }
      report_.samples += static_cast<int>(s.samples.size());
      previous = &s;
    }
    const int lastSeg = static_cast<int>(plan_.segments.size()) - 1;
    expectSame(lastSeg, static_cast<int>(previous->samples.size()) - 1, "the box's last pose",
               previous->samples.back().object, scene_.goal);
  }

  const Scene& scene_;
  const CollisionWorld& world_;
  const Plan& plan_;
  PlanTolerances tol_;
  MotionValidator motion_;
  PlanReport report_;
};

}  // namespace

std::string PlanViolation::describe() const {
  std::string where;
  if (segment >= 0) where += "segment " + std::to_string(segment);
  if (sample >= 0) where += ", sample " + std::to_string(sample);
  return where.empty() ? what : where + ": " + what;
}

std::string PlanReport::summary() const {
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "%d segments (%d transfers, %d transits), %d regrasps, %d samples, box path %.2f m, "
      "walk %.2f m",
      transfers + transits, transfers, transits, transits, samples, object_path_m, walk_m);
  return buf;
}

PlanReport validatePlan(const Scene& scene, const CollisionWorld& world, const Plan& plan,
                        const PlanTolerances& tolerances) {
  return Checker(scene, world, plan, tolerances).run();
}

std::optional<std::string> planMismatch(const Scene& scene, const Plan& plan) {
  const int grasps = static_cast<int>(scene.grasps.size());
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const PlanSegment& s = plan.segments[i];
    const bool transfer = s.type == PlanSegment::Type::Transfer;
    for (const int g : {transfer ? s.grasp : s.from_grasp, transfer ? s.grasp : s.to_grasp})
      if (g < 0 || g >= grasps)
        return "segments[" + std::to_string(i) + "] uses grasp " + std::to_string(g) +
               " but the scene has " + std::to_string(grasps) + " grasps (0.." +
               std::to_string(grasps - 1) + "): was it planned on another scene?";
  }
  return std::nullopt;
}

}  // namespace pivot
