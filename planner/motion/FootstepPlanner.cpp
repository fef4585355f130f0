#include "motion/FootstepPlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/Fixed.h"

namespace pivot {

namespace {

// A landing closer than this to where the foot is needs no step.
constexpr double kSamePlaceM = 1e-4;
constexpr double kSamePlaceRad = 1e-3;
// Path poses farther than this from the last landing cannot be reached in one step.
constexpr double kScanReach = 0.8;

double sideSign(Foot f) {
  return f == Foot::Left ? 1.0 : -1.0;
}

std::array<Eigen::Vector2d, 4> soleCorners(const Pose2& pose, const FootstepSettings& s) {
  std::array<Eigen::Vector2d, 4> out;
  int i = 0;
  for (double u : {-0.5, 0.5})
    for (double v : {-0.5, 0.5}) {
      const Pose2 c = compose(pose, {u * s.sole_length, v * s.sole_width, 0.0});
      out[static_cast<std::size_t>(i++)] = {c.x, c.y};
    }
  return out;
}

// The smallest signed lateral distance of `other`'s sole corners on `side` of `frame`'s sole
// centre line, minus the sole's half-width: how far the soles are apart across.
double lateralGap(const Pose2& frame, double side, const Pose2& other, const FootstepSettings& s) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& c : soleCorners(other, s)) {
    const Pose2 local = relative(frame, {c.x(), c.y(), 0.0});
    gap = std::min(gap, side * local.y - s.sole_width / 2.0);
  }
  return gap;
}

bool samePlace(const Pose2& a, const Pose2& b) {
  return planarDistance(a, b) < kSamePlaceM && angleDistance(a, b) < kSamePlaceRad;
}

}  // namespace

const char* footName(Foot foot) {
  return foot == Foot::Left ? "left" : "right";
}

Pose2 footAt(const Pose2& robot, Foot f, const FootstepSettings& settings) {
  return compose(robot, {0.0, sideSign(f) * settings.step_width / 2.0, 0.0});
}

Stance stanceAt(const Pose2& robot, const FootstepSettings& settings) {
  return {footAt(robot, Foot::Left, settings), footAt(robot, Foot::Right, settings)};
}

Pose2 stanceCenter(const Stance& stance) {
  const double dyaw = wrapAngle(stance.left.yaw - stance.right.yaw);
  return {(stance.left.x + stance.right.x) / 2.0, (stance.left.y + stance.right.y) / 2.0,
          wrapAngle(stance.right.yaw + dyaw / 2.0)};
}

bool stepAllowed(const Pose2& stance, Foot swing, const Pose2& landing, const FootstepSettings& s,
                 std::string* why) {
  const Pose2 d = relative(stance, landing);
  const double side = sideSign(swing);
  auto no = [&](const std::string& what) {
    if (why) *why = what;
    return false;
  };
  if (d.x > s.max_forward + 1e-12)
    return no("a step of " + fixed(d.x, 3) + " m forward (at most " + fixed(s.max_forward, 3) +
              ")");
  if (d.x < -s.max_backward - 1e-12)
    return no("a step of " + fixed(-d.x, 3) + " m backward (at most " + fixed(s.max_backward, 3) +
              ")");
  if (side * d.y < s.min_width - 1e-12)
    return no("feet " + fixed(side * d.y, 3) + " m apart (at least " + fixed(s.min_width, 3) + ")");
  if (side * d.y > s.step_width + s.max_outward + 1e-12)
    return no("feet " + fixed(side * d.y, 3) + " m apart (at most " +
              fixed(s.step_width + s.max_outward, 3) + ")");
  if (std::abs(d.yaw) > s.max_turn + 1e-12)
    return no("a turn of " + fixed(d.yaw, 3) + " rad (at most " + fixed(s.max_turn, 3) + ")");
  if (lateralGap(stance, side, landing, s) < s.sole_gap ||
      lateralGap(landing, -side, stance, s) < s.sole_gap)
    return no("soles closer than " + fixed(s.sole_gap, 3) + " m");
  return true;
}

FootstepPlan stepsAlong(const Stance& start, const std::vector<Pose2>& path,
                        const FootstepSettings& s) {
  FootstepPlan plan;
  plan.end = start;
  if (path.empty()) {
    plan.ok = true;
    return plan;
  }
  const int n = static_cast<int>(path.size());
  Stance feet = start;
  // The path index each foot last landed for.
  std::array<int, 2> index{0, 0};

  // The farthest path pose, through a run of allowed ones from `from`, where `swing` may land.
  auto reach = [&](Foot swing, int from) {
    int best = -1;
    const Pose2& stance = feet.foot(otherFoot(swing));
    for (int k = from; k < n; ++k) {
      if (planarDistance(path[static_cast<std::size_t>(from)], path[static_cast<std::size_t>(k)]) >
          kScanReach)
        break;
      if (!stepAllowed(stance, swing, footAt(path[static_cast<std::size_t>(k)], swing, s), s)) {
        if (best >= 0) break;
        continue;
      }
      best = k;
    }
    return best;
  };
  auto done = [&] {
    return samePlace(feet.left, footAt(path.back(), Foot::Left, s)) &&
           samePlace(feet.right, footAt(path.back(), Foot::Right, s));
  };

  // Start with the foot that gets farther; on a tie, the one on the side the path goes.
  const int reachLeft = reach(Foot::Left, 0), reachRight = reach(Foot::Right, 0);
  Foot swing = Foot::Right;
  if (reachLeft > reachRight) {
    swing = Foot::Left;
  } else if (reachLeft == reachRight && reachLeft >= 0) {
    const Pose2 d = relative(path.front(), path[static_cast<std::size_t>(reachLeft)]);
    if (d.y > 1e-9 || (std::abs(d.y) <= 1e-9 && d.yaw > 1e-9)) swing = Foot::Left;
  }

  int idle = 0;  // swings in a row that did not move a foot
  const int maxSteps = 4 * n + 8;
  while (!done()) {
    if (static_cast<int>(plan.steps.size()) > maxSteps || idle > 2) {
      plan.message = "the footsteps make no progress at path pose " +
                     std::to_string(std::max(index[0], index[1])) + " of " + std::to_string(n);
      return plan;
    }
    const int from = std::max(index[0], index[1]);
    const int j = reach(swing, from);
    if (j < 0) {
      std::string why;
      stepAllowed(feet.foot(otherFoot(swing)), swing,
                  footAt(path[static_cast<std::size_t>(from)], swing, s), s, &why);
      if (idle > 0) {
        plan.message = "no " + std::string(footName(swing)) + " step at path pose " +
                       std::to_string(from) + " of " + std::to_string(n) + ": " + why;
        return plan;
      }
      ++idle;
      swing = otherFoot(swing);
      continue;
    }
    const Pose2 landing = footAt(path[static_cast<std::size_t>(j)], swing, s);
    if (samePlace(feet.foot(swing), landing)) {
      ++idle;
    } else {
      plan.steps.push_back({swing, feet.foot(swing), landing});
      feet.foot(swing) = landing;
      idle = 0;
    }
    index[static_cast<std::size_t>(swing)] = j;
    swing = otherFoot(swing);
  }
  plan.ok = true;
  plan.end = feet;
  return plan;
}

FootstepPlan stepsTo(const Stance& start, const Pose2& target, const FootstepSettings& s) {
  const Pose2 from = stanceCenter(start);
  // A centimetre or a hundredth of a radian between poses: finer than any step limit.
  const double span =
      std::max(planarDistance(from, target) / 0.01, angleDistance(from, target) / 0.01);
  const int pieces = std::max(1, static_cast<int>(std::ceil(span)));
  std::vector<Pose2> path;
  path.reserve(static_cast<std::size_t>(pieces) + 1);
  for (int i = 0; i <= pieces; ++i)
    path.push_back(interpolateLinear(from, target, static_cast<double>(i) / pieces));
  return stepsAlong(start, path, s);
}

double smoothStep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

Pose2 floorPose(const Eigen::Isometry3d& t) {
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

Eigen::Isometry3d solePose(const Pose2& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d swingFootPose(const Footstep& step, double u, const FootstepSettings& s) {
  u = std::clamp(u, 0.0, 1.0);
  const double a = smoothStep(u);
  Pose2 p = interpolateLinear(step.from, step.to, a);
  Eigen::Isometry3d t = solePose(p);
  // 64 u^3 (1 - u)^3 peaks at 1 for u = 1/2 and leaves and lands with zero speed.
  const double lift = 64.0 * std::pow(u * (1.0 - u), 3);
  t.translation().z() = s.swing_height * lift;
  return t;
}

std::vector<Eigen::Vector2d> supportPolygon(const Stance& stance, bool left, bool right,
                                            const FootstepSettings& s) {
  std::vector<Eigen::Vector2d> points;
  if (left)
    for (const Eigen::Vector2d& c : soleCorners(stance.left, s)) points.push_back(c);
  if (right)
    for (const Eigen::Vector2d& c : soleCorners(stance.right, s)) points.push_back(c);
  // Andrew's monotone chain.
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

double polygonMargin(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n < 3) return -std::numeric_limits<double>::infinity();
  double inside = std::numeric_limits<double>::infinity();
  double outside = std::numeric_limits<double>::infinity();
  bool isInside = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    // Counter-clockwise: the inside is on the left of every edge.
    const double signedDistance = (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / len;
    if (signedDistance < 0.0) isInside = false;
    inside = std::min(inside, signedDistance);
    const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
    outside = std::min(outside, (p - (a + t * e)).norm());
  }
  return isInside ? inside : -outside;
}

}  // namespace pivot
