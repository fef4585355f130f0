#include "motion/PivotingSequence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "collision/CollisionWorld.h"
#include "motion/Fixed.h"

namespace pivot {

namespace {

// Meters per radian when a pose's heading is compared with the path's: small, so that the
// nearest path point is found by position on moving pieces and by heading on rotations in place.
constexpr double kHeadingWeight = 0.05;
// Meters per radian of the box's yaw error when the final correction is solved.
constexpr double kFinalHeadingWeight = 0.5;
// Candidate pivot angles tried on each side of zero.
constexpr int kCandidates = 40;
// Heading offset per metre of the edge origin's sideways distance from the path, rad/m. On the
// planner's tightest arcs (0.5 m) the swing lags the turn by about half the window (0.05 rad),
// which 20 rad/m balances with 2.5 mm of offset.
constexpr double kSteeringGain = 20.0;
constexpr double kEps = 1e-9;
constexpr double kUnlimited = std::numeric_limits<double>::infinity();

Eigen::Vector2d xy(const Pose2& p) {
  return {p.x, p.y};
}

Eigen::Vector2d toWorld(const Pose2& frame, const Eigen::Vector2d& local) {
  const Pose2 p = compose(frame, {local.x(), local.y(), 0.0});
  return {p.x, p.y};
}

// How the edge frame moves between two samples.
enum class Motion { None, Forward, Backward, TurnLeft, TurnRight };

Motion classify(const Pose2& a, const Pose2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double dyaw = wrapAngle(b.yaw - a.yaw);
  if (std::hypot(dx, dy) < 1e-7) {
    if (std::abs(dyaw) < kEps) return Motion::None;
    return dyaw > 0.0 ? Motion::TurnLeft : Motion::TurnRight;
  }
  const double h = a.yaw + dyaw / 2.0;
  return dx * std::cos(h) + dy * std::sin(h) >= 0.0 ? Motion::Forward : Motion::Backward;
}

// Where a pose is nearest to the reference, as a fractional sample index.
struct Match {
  double sigma = 0.0;
  double deviation = 0.0;  // distance of the pose's origin from the path
  double heading = 0.0;    // yaw minus the path's heading at sigma
  double cost = 0.0;       // weighted squared distance to the path pose at sigma
};

// The planned edge poses, and where a pose is nearest to them within one piece and the window
// of it one pivot can reach.
class Reference {
 public:
  explicit Reference(std::vector<Pose2> poses) : poses_(std::move(poses)) {
    arc_.assign(poses_.size(), 0.0);
    span_.assign(poses_.size(), 0.0);
    for (std::size_t i = 1; i < poses_.size(); ++i) {
      const double d = planarDistance(poses_[i - 1], poses_[i]);
      arc_[i] = arc_[i - 1] + d;
      span_[i] = span_[i - 1] + d + kHeadingWeight * angleDistance(poses_[i - 1], poses_[i]);
    }
  }

  int size() const { return static_cast<int>(poses_.size()); }
  // The sample nearest to sigma.
  int nearest(double sigma) const {
    return std::clamp(static_cast<int>(std::lround(sigma)), 0, size() - 1);
  }
  double span(int i) const { return span_[static_cast<std::size_t>(i)]; }
  const Pose2& pose(int i) const { return poses_[static_cast<std::size_t>(i)]; }

  Pose2 at(double sigma) const {
    const int i = std::clamp(static_cast<int>(std::floor(sigma)), 0, size() - 1);
    if (i + 1 >= size()) return poses_.back();
    return interpolateLinear(pose(i), pose(i + 1), sigma - i);
  }

  double arcLength(double sigma) const {
    const int i = std::clamp(static_cast<int>(std::floor(sigma)), 0, size() - 1);
    if (i + 1 >= size()) return arc_.back();
    return arc_[i] + (sigma - i) * (arc_[i + 1] - arc_[i]);
  }

  // Samples [first, last] of one piece; intervals from just behind `sigma` to `reach` ahead.
  Match match(const Pose2& e, int first, int last, double sigma, double reach) const {
    const int lo = std::max(first, static_cast<int>(std::floor(sigma)) - 1);
    const double spanLimit = span_[std::min(last, static_cast<int>(std::ceil(sigma)))] + reach;
    Match best;
    best.cost = std::numeric_limits<double>::infinity();
    best.deviation = std::numeric_limits<double>::infinity();
    if (first == last) {
      best.sigma = first;
      best.deviation = planarDistance(e, pose(first));
      best.heading = wrapAngle(e.yaw - pose(first).yaw);
      best.cost = std::pow(best.deviation, 2) + std::pow(kHeadingWeight * best.heading, 2);
      return best;
    }
    for (int i = lo; i < last; ++i) {
      if (i > lo && span_[i] > spanLimit) break;
      const Pose2& a = pose(i);
      const Pose2& b = pose(i + 1);
      const Eigen::Vector2d q = xy(e) - xy(a);
      const Eigen::Vector2d d = xy(b) - xy(a);
      const double dyaw = wrapAngle(b.yaw - a.yaw);
      const double phi = wrapAngle(e.yaw - a.yaw);
      const double k2 = kHeadingWeight * kHeadingWeight;
      const double den = d.squaredNorm() + k2 * dyaw * dyaw;
      // Beyond the piece's ends the first and last intervals extend straight, so progress keeps
      // counting for a box slightly behind the start or past the end (a cusp overshot).
      const double tmin = i == first ? -kUnlimited : 0.0;
      const double tmax = i + 1 == last ? kUnlimited : 1.0;
      const double t = den > 0.0 ? std::clamp((q.dot(d) + k2 * phi * dyaw) / den, tmin, tmax) : 0.0;
      const double heading = phi - t * dyaw;
      const double cost = (q - t * d).squaredNorm() + k2 * heading * heading;
      const double dn = d.squaredNorm();
      const double tp = dn > 0.0 ? std::clamp(q.dot(d) / dn, 0.0, 1.0) : 0.0;
      best.deviation = std::min(best.deviation, (q - tp * d).norm());
      if (cost < best.cost) {
        best.cost = cost;
        best.sigma = i + t;
        best.heading = heading;
      }
    }
    return best;
  }

 private:
  std::vector<Pose2> poses_;
  std::vector<double> arc_;   // distance travelled by the edge origin
  std::vector<double> span_;  // the same plus weighted turning, for windows on rotations
};

// A run of samples [first, last] with one kind of motion: forwards, backwards or turning in
// place. Cusps and reversals of turning start a new piece.
struct Piece {
  int first = 0, last = 0;
  Motion motion = Motion::None;
};

std::vector<Piece> pieces(const Reference& ref) {
  std::vector<Piece> out;
  Piece current;
  for (int i = 0; i + 1 < ref.size(); ++i) {
    const Motion m = classify(ref.pose(i), ref.pose(i + 1));
    if (m == Motion::None) continue;
    if (current.motion != Motion::None && m != current.motion) {
      current.last = i;
      out.push_back(current);
      current.first = i;
    }
    current.motion = m;
  }
  if (current.motion != Motion::None) {
    current.last = ref.size() - 1;
    out.push_back(current);
  }
  return out;
}

// The box's geometry in the edge frame and the checks of its motions.
class Pivoter {
 public:
  Pivoter(const PivotingSequence& seq, const FootprintFree& isFree, const PivotingSettings& s)
      : seq_(seq), isFree_(isFree), s_(s) {}

  void setCorners(const std::array<Eigen::Vector2d, 4>& corners) { corners_ = corners; }

  Eigen::Vector2d vertexWorld(const Pose2& edge, int v) const {
    return toWorld(edge, seq_.vertices[static_cast<std::size_t>(v)]);
  }

  Pose2 object(const Pose2& edge) const { return compose(edge, seq_.object_in_edge); }
  bool isFree(const Pose2& edge) const { return isFree_(object(edge)); }
  // Distance from the edge frame's origin to the farther end vertex.
  double vertexRadius() const { return std::max(seq_.vertices[0].norm(), seq_.vertices[1].norm()); }

  // True when the footprint stays free while `edge` turns by `angle` about vertex `v`.
  bool sweepFree(const Pose2& edge, int v, double angle) const {
    const Eigen::Vector2d c = vertexWorld(edge, v);
    double reach = 0.0;
    for (const Eigen::Vector2d& k : corners_)
      reach = std::max(reach, (toWorld(edge, k) - c).norm());
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(angle) * reach / s_.check_step)));
    // The end pose first: where a too large pivot usually collides.
    if (!isFree_(object(rotateAbout(edge, c, angle)))) return false;
    for (int i = 1; i < n; ++i) {
      if (!isFree_(object(rotateAbout(edge, c, angle * i / n)))) return false;
    }
    return true;
  }

  Pivot make(const Pose2& edge, int v, double angle, int sample) const {
    Pivot p;
    p.vertex = v;
    p.center = vertexWorld(edge, v);
    p.angle = angle;
    p.edgeBefore = edge;
    p.edgeAfter = rotateAbout(edge, p.center, angle);
    p.objectBefore = object(p.edgeBefore);
    p.objectAfter = object(p.edgeAfter);
    p.sample = sample;
    return p;
  }

 private:
  const PivotingSequence& seq_;
  const FootprintFree& isFree_;
  const PivotingSettings& s_;
  std::array<Eigen::Vector2d, 4> corners_;
};

// One candidate pivot and where it leaves the edge along the reference.
struct Choice {
  double angle = 0.0;
  Match match;
  bool atEnd = false;
  double endCost = 0.0;  // distance to the piece's last sample, heading weighted
};

// Picks pivots that advance along a piece: the largest progress whose end pose is within the
// tolerances, with the heading window shifted to steer the edge back onto the path; colliding
// pivots are halved.
class Tracker {
 public:
  enum class Failure { None, NoProgress, Collision };

  Tracker(const Reference& ref, const Pivoter& pv, const PivotingSettings& s, double reach)
      : ref_(ref), pv_(pv), s_(s), reach_(reach) {
    // How far the box may swing about each sample's pose: the heading tolerance, halved until
    // the box turned that much (and half as much again for steering) about either end vertex
    // is free. Narrow places ahead then shrink the swing before the box gets there.
    swing_.assign(static_cast<std::size_t>(ref.size()), 0.0);
    for (int i = 0; i < ref.size(); ++i) {
      double w = s_.heading_tolerance;
      auto fits = [&](double a) {
        for (int v = 0; v < 2; ++v) {
          for (double sign : {-1.0, 1.0}) {
            const Pose2& e = ref.pose(i);
            if (!pv_.isFree(rotateAbout(e, pv_.vertexWorld(e, v), sign * 1.5 * a))) return false;
          }
        }
        return true;
      };
      // Where the planned pose itself collides the box fails anyway; say so there, not before.
      if (pv_.isFree(ref.pose(i)))
        while (w > s_.min_angle && !fits(w)) w /= 2.0;
      swing_[static_cast<std::size_t>(i)] = w;
    }
  }

  // The pivot about `vertex` to make from `edge`; with `lookahead`, one after which the other
  // vertex can still advance, so the box does not swing into a place it cannot leave.
  std::optional<Choice> choose(const Pose2& edge, int vertex, const Piece& piece, double sigma,
                               bool lookahead, Failure* why, double* smallest = nullptr) const {
    double limit = s_.max_angle;
    const double window = swing(piece, sigma);
    const double bias = steering(edge, vertex, piece, sigma, window);
    std::optional<Choice> fallback;  // free, but the other vertex is stuck after it
    Failure last = Failure::NoProgress;
    Failure ignored = Failure::None;
    for (;;) {
      const std::optional<Choice> c = best(edge, vertex, piece, sigma, limit, bias, window);
      if (!c) break;
      if (smallest) *smallest = std::abs(c->angle);
      if (!pv_.sweepFree(edge, vertex, c->angle)) {
        last = Failure::Collision;
      } else if (lookahead && !c->atEnd &&
                 !choose(rotateAbout(edge, pv_.vertexWorld(edge, vertex), c->angle), 1 - vertex,
                         piece, c->match.sigma, false, &ignored)) {
        if (!fallback) fallback = c;
      } else {
        return c;
      }
      limit = std::abs(c->angle) / 2.0;
      if (limit < s_.min_angle) break;
    }
    // Out of a dead end nothing is better: take the free pivot, the next one says what is wrong.
    if (fallback) return fallback;
    *why = last;
    return std::nullopt;
  }

 private:
  // Heading offset that brings the edge origin back towards the path: turning towards the path
  // makes the next pivots drift onto it (mirrored when driving backwards). It never moves the
  // window so far that `vertex`, which can only turn one way while advancing, is left without
  // half a window to turn into: that would be a dead end.
  double steering(const Pose2& edge, int vertex, const Piece& piece, double sigma,
                  double window) const {
    const Match m = ref_.match(edge, piece.first, piece.last, sigma, reach_);
    double bias = 0.0;
    double turn = 0.0;  // the way `vertex` turns the edge while advancing
    if (piece.motion == Motion::Forward || piece.motion == Motion::Backward) {
      const Pose2 r = ref_.at(m.sigma);
      const double lateral = -std::sin(r.yaw) * (edge.x - r.x) + std::cos(r.yaw) * (edge.y - r.y);
      const double dir = piece.motion == Motion::Forward ? 1.0 : -1.0;
      bias = std::clamp(-kSteeringGain * lateral * dir, -window / 2.0, window / 2.0);
      turn = (vertex == 0 ? 1.0 : -1.0) * dir;
    } else {
      turn = piece.motion == Motion::TurnLeft ? 1.0 : -1.0;
    }
    const double room = window / 2.0;
    if (turn > 0.0) bias = std::max(bias, m.heading - window + room);
    if (turn < 0.0) bias = std::min(bias, m.heading + window - room);
    return bias;
  }

  // The smallest swing allowed over the samples one pivot can reach from sigma.
  double swing(const Piece& piece, double sigma) const {
    const int from = static_cast<int>(std::floor(sigma));
    const double limit = ref_.span(from) + reach_;
    double w = s_.heading_tolerance;
    for (int i = from; i <= piece.last && (i == from || ref_.span(i) <= limit); ++i)
      w = std::min(w, swing_[static_cast<std::size_t>(i)]);
    return w;
  }

  std::optional<Choice> best(const Pose2& edge, int vertex, const Piece& piece, double sigma,
                             double limit, double bias, double window) const {
    std::optional<Choice> best;
    const Pose2& end = ref_.pose(piece.last);
    // Turning in place, each pivot moves the edge origin back and forth by about r * angle:
    // centring that wobble on the path (the first pivot a half one) leaves room at the end.
    double tolerance = s_.tolerance;
    if (piece.motion == Motion::TurnLeft || piece.motion == Motion::TurnRight)
      tolerance = std::min(tolerance, pv_.vertexRadius() * s_.max_angle / 2.0 + 1e-6);
    const Eigen::Vector2d center = pv_.vertexWorld(edge, vertex);
    for (int j = -kCandidates; j <= kCandidates; ++j) {
      if (j == 0) continue;
      Choice c;
      c.angle = limit * j / kCandidates;
      const Pose2 e = rotateAbout(edge, center, c.angle);
      c.match = ref_.match(e, piece.first, piece.last, sigma, reach_);
      if (c.match.deviation > tolerance + kEps) continue;
      if (std::abs(c.match.heading - bias) > window + kEps) continue;
      if (c.match.sigma <= sigma + 1e-6) continue;
      c.atEnd = c.match.sigma >= piece.last - kEps;
      c.endCost = planarDistance(e, end) + kFinalHeadingWeight * angleDistance(e, end);
      // The most progress; once the end is reached, the pose nearest it.
      const bool better = !best || (c.atEnd && best->atEnd ? c.endCost < best->endCost
                                                           : c.match.sigma > best->match.sigma);
      if (better) best = c;
    }
    return best;
  }

  const Reference& ref_;
  const Pivoter& pv_;
  const PivotingSettings& s_;
  double reach_;
  std::vector<double> swing_;  // per sample
};

// The final pose of `edge` after pivots `angles` starting with vertex `v`.
Pose2 applyPivots(const Pivoter& pv, Pose2 edge, int v, const Eigen::VectorXd& angles) {
  for (Eigen::Index i = 0; i < angles.size(); ++i) {
    edge = rotateAbout(edge, pv.vertexWorld(edge, v), angles[i]);
    v = 1 - v;
  }
  return edge;
}

// Box centre error of `edge` against `goal`, heading weighted, plus a small pull of the angles
// towards zero so that more pivots than needed stay small.
Eigen::VectorXd correctionResidual(const Pivoter& pv, const Pose2& edge, int v, const Pose2& goal,
                                   const Eigen::VectorXd& angles) {
  const Pose2 o = pv.object(applyPivots(pv, edge, v, angles));
  Eigen::VectorXd r(3 + angles.size());
  r << o.x - goal.x, o.y - goal.y, kFinalHeadingWeight * wrapAngle(o.yaw - goal.yaw), 1e-3 * angles;
  return r;
}

// Levenberg-Marquardt on the pivot angles, each kept within +-limit.
Eigen::VectorXd solveCorrection(const Pivoter& pv, const Pose2& edge, int v, const Pose2& goal,
                                Eigen::VectorXd a, double limit) {
  double lambda = 1e-3;
  Eigen::VectorXd r = correctionResidual(pv, edge, v, goal, a);
  for (int iter = 0; iter < 200 && r.head<3>().norm() > 1e-7; ++iter) {
    Eigen::MatrixXd jac(r.size(), a.size());
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      Eigen::VectorXd b = a;
      b[i] += 1e-7;
      jac.col(i) = (correctionResidual(pv, edge, v, goal, b) - r) / 1e-7;
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd m = jtj;
      m.diagonal() += lambda * (jtj.diagonal().array() + 1e-9).matrix();
      const Eigen::VectorXd step = m.ldlt().solve(-jac.transpose() * r);
      const Eigen::VectorXd next = (a + step).cwiseMax(-limit).cwiseMin(limit);
      const Eigen::VectorXd rn = correctionResidual(pv, edge, v, goal, next);
      if (rn.squaredNorm() < r.squaredNorm()) {
        a = next;
        r = rn;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  return a;
}

// Starting angles for the correction: zero, and patterns of pairs forwards and backwards with
// a few sizes, since the sideways corrections lie far from zero.
std::vector<Eigen::VectorXd> correctionStarts(int n) {
  std::vector<Eigen::VectorXd> starts{Eigen::VectorXd::Zero(n)};
  const int patterns[][4] = {{1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, -1, -1}};
  for (double size : {0.05, 0.1, 0.2}) {
    for (const auto& pattern : patterns) {
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd a(n);
        for (int i = 0; i < n; ++i) a[i] = sign * size * pattern[i % 4];
        starts.push_back(a);
      }
    }
  }
  return starts;
}

const char* vertexName(int v) {
  return v == 0 ? "left" : "right";
}

}  // namespace

Pose2 rotateAbout(const Pose2& pose, const Eigen::Vector2d& center, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double dx = pose.x - center.x(), dy = pose.y - center.y();
  return {center.x() + c * dx - s * dy, center.y() + s * dx + c * dy, wrapAngle(pose.yaw + angle)};
}

FootprintFree boxFootprintFree(const CollisionWorld& world, const Scene& scene) {
  return [&world, box = objectAssembly(scene)](const Pose2& object) {
    return !world.collides(box, object);
  };
}

PivotingSequence planPivoting(const Scene& scene, const PlanSegment& transfer,
                              const FootprintFree& isFree, const PivotingSettings& settings) {
  PivotingSequence seq;
  seq.tilt = settings.tilt;
  seq.object_height = scene.object_sz;
  auto fail = [&](std::string why) {
    seq.ok = false;
    seq.message = std::move(why);
    return seq;
  };
  if (transfer.type != PlanSegment::Type::Transfer) return fail("not a transfer segment");
  if (transfer.samples.empty()) return fail("the transfer has no samples");
  if (transfer.grasp < 0 || transfer.grasp >= static_cast<int>(scene.grasps.size()))
    return fail("grasp " + std::to_string(transfer.grasp) + " is not a grasp of the scene");
  std::vector<Pose2> edges;
  for (std::size_t i = 0; i < transfer.samples.size(); ++i) {
    const PlanSample& sample = transfer.samples[i];
    edges.push_back(sample.edge ? *sample.edge
                                : edgePoseForGrasp(scene, sample.object, transfer.grasp));
  }
  const Reference ref(std::move(edges));

  // The supporting edge: the box's side nearest the robot (smallest x in the edge frame).
  const Pose2 edgeInObject = compose(scene.grasps[static_cast<std::size_t>(transfer.grasp)],
                                     edgeInRobotFrame(scene.robot));
  seq.object_in_edge = inverse(edgeInObject);
  std::array<Eigen::Vector2d, 4> corners;
  for (int i = 0; i < 4; ++i) {
    const double u = (i & 1) ? 0.5 : -0.5, w = (i & 2) ? 0.5 : -0.5;
    corners[static_cast<std::size_t>(i)] =
        toWorld(seq.object_in_edge, {u * scene.object_sx, w * scene.object_sy});
  }
  std::array<Eigen::Vector2d, 4> byX = corners;
  std::sort(byX.begin(), byX.end(), [](auto& a, auto& b) { return a.x() < b.x(); });
  if (std::abs(byX[0].x() - byX[1].x()) > 1e-6)
    return fail("grasp " + std::to_string(transfer.grasp) +
                ": the edge frame is not square to a face of the box");
  seq.vertices[0] = byX[0].y() > byX[1].y() ? byX[0] : byX[1];
  seq.vertices[1] = byX[0].y() > byX[1].y() ? byX[1] : byX[0];
  const double edgeLength = (seq.vertices[0] - seq.vertices[1]).norm();

  Pivoter pv(seq, isFree, settings);
  pv.setCorners(corners);
  seq.start_edge = ref.pose(0);
  Pose2 edge = ref.pose(0);
  int vertex = 0;
  // How far one pivot can move the edge along the reference, with room to spare.
  const double reach = 2.0 * edgeLength * settings.max_angle + 0.05;
  auto where = [&](double sigma) {
    return "sample " + std::to_string(ref.nearest(sigma)) +
           " (s = " + fixed(ref.arcLength(sigma), 2) + " m)";
  };

  const Tracker tracker(ref, pv, settings, reach);
  const std::vector<Piece> route = pieces(ref);
  for (const Piece& piece : route) {
    double sigma = ref.match(edge, piece.first, piece.last, piece.first, reach).sigma;
    while (sigma < piece.last - kEps) {
      Tracker::Failure why = Tracker::Failure::None;
      double smallest = settings.max_angle;
      const std::optional<Choice> c =
          tracker.choose(edge, vertex, piece, sigma, true, &why, &smallest);
      if (!c) {
        seq.end_edge = edge;
        seq.failed_sample = ref.nearest(sigma);
        seq.failed_arc_length = ref.arcLength(sigma);
        if (why == Tracker::Failure::Collision)
          return fail(where(sigma) + ": the box's footprint collides while pivoting about the " +
                      vertexName(vertex) + " vertex, even by " + fixed(smallest, 4) + " rad");
        return fail(where(sigma) + ": no pivot about the " + vertexName(vertex) +
                    " vertex advances within " + fixed(settings.tolerance, 3) +
                    " m of the edge path");
      }
      const Pivot p = pv.make(edge, vertex, c->angle, ref.nearest(c->match.sigma));
      seq.pivots.push_back(p);
      seq.max_deviation = std::max(seq.max_deviation, c->match.deviation);
      edge = p.edgeAfter;
      sigma = c->match.sigma;
      vertex = 1 - vertex;
    }
  }

  // Correction pivots to the last sample: the fewest that reach it closely and stay free.
  const Pose2 goal = pv.object(ref.pose(ref.size() - 1));
  auto errors = [&](const Pose2& e) {
    const Pose2 o = pv.object(e);
    return std::pair{planarDistance(o, goal), angleDistance(o, goal)};
  };
  // Aim well inside the final tolerances.
  const double targetM = 0.3 * settings.final_tolerance_m;
  const double targetRad = 0.3 * settings.final_tolerance_rad;
  auto [em, er] = errors(edge);
  if (em > targetM || er > targetRad) {
    // Along-path and yaw errors take a pair of pivots; a sideways error is of second order in
    // the angles (like parallel parking), so it takes more, and several starts.
    // Deviation from the whole path: the last piece may be a short wiggle after a cusp.
    const int first = 0;
    bool corrected = false;
    for (int n = 2; n <= 6 && !corrected; ++n) {
      std::optional<Eigen::VectorXd> chosen;
      double chosenDeviation = 0.0;
      for (const Eigen::VectorXd& start : correctionStarts(n)) {
        const Eigen::VectorXd a =
            solveCorrection(pv, edge, vertex, goal, start, settings.max_angle);
        const auto [cm, cr] = errors(applyPivots(pv, edge, vertex, a));
        if (cm > targetM || cr > targetRad) continue;
        Pose2 e = edge;
        int v = vertex;
        double deviation = 0.0;
        for (int i = 0; i < n; ++i) {
          e = rotateAbout(e, pv.vertexWorld(e, v), a[i]);
          deviation =
              std::max(deviation, ref.match(e, first, ref.size() - 1, first, kUnlimited).deviation);
          v = 1 - v;
        }
        if (deviation > settings.tolerance || (chosen && deviation >= chosenDeviation)) continue;
        e = edge;
        v = vertex;
        bool free = true;
        for (int i = 0; i < n && free; ++i) {
          free = pv.sweepFree(e, v, a[i]);
          e = rotateAbout(e, pv.vertexWorld(e, v), a[i]);
          v = 1 - v;
        }
        if (!free) continue;
        chosen = a;
        chosenDeviation = deviation;
      }
      if (!chosen) continue;
      for (int i = 0; i < n; ++i) {
        seq.pivots.push_back(pv.make(edge, vertex, (*chosen)[i], ref.size() - 1));
        edge = seq.pivots.back().edgeAfter;
        vertex = 1 - vertex;
      }
      seq.correction_pivots = n;
      seq.max_deviation = std::max(seq.max_deviation, chosenDeviation);
      corrected = true;
    }
    if (!corrected) {
      seq.end_edge = edge;
      seq.failed_sample = ref.size() - 1;
      seq.failed_arc_length = ref.arcLength(ref.size() - 1);
      return fail(where(ref.size() - 1) + ": no free correction pivots reach the final pose (" +
                  fixed(em * 100.0, 1) + " cm, " + fixed(er * 180.0 / std::numbers::pi, 1) +
                  " deg away)");
    }
    std::tie(em, er) = errors(edge);
  }
  seq.end_edge = edge;
  seq.final_error_m = em;
  seq.final_error_rad = er;
  seq.ok = true;
  return seq;
}

Pose2 edgePoseAt(const PivotingSequence& sequence, int phase, double u) {
  if (phase <= 0) return sequence.start_edge;
  if (phase > sequence.pivotCount()) return sequence.end_edge;
  const Pivot& p = sequence.pivots[static_cast<std::size_t>(phase - 1)];
  return rotateAbout(p.edgeBefore, p.center, std::clamp(u, 0.0, 1.0) * p.angle);
}

double tiltAt(const PivotingSequence& sequence, int phase, double u) {
  const double rise = (1.0 - std::cos(std::numbers::pi * std::clamp(u, 0.0, 1.0))) / 2.0;
  if (phase <= 0) return sequence.tilt * rise;
  if (phase > sequence.pivotCount()) return sequence.tilt * (1.0 - rise);
  return sequence.tilt;
}

Eigen::Isometry3d boxPoseTilted(const Pose2& edge, const Pose2& objectInEdge,
                                double supportingEdgeX, double objectHeight, double tilt) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(edge.x, edge.y, 0.0));
  t.rotate(Eigen::AngleAxisd(edge.yaw, Eigen::Vector3d::UnitZ()));
  // A rotation about the supporting edge (the edge frame's y axis through x = supportingEdgeX);
  // -tilt about +y moves the top towards -x, the robot.
  t.translate(Eigen::Vector3d(supportingEdgeX, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(objectInEdge.x - supportingEdgeX, objectInEdge.y, objectHeight / 2));
  t.rotate(Eigen::AngleAxisd(objectInEdge.yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Isometry3d boxPoseAt(const PivotingSequence& sequence, int phase, double u) {
  return boxPoseTilted(edgePoseAt(sequence, phase, u), sequence.object_in_edge,
                       sequence.vertices[0].x(), sequence.object_height,
                       tiltAt(sequence, phase, u));
}

}  // namespace pivot
