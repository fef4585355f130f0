#include "steering/ReedsShepp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

// The shortest Reeds-Shepp path is the shortest of the candidates of the paper's formulas
// 8.1-8.11, each applied to the goal as seen in four mirror problems (timeflip, reflect, both)
// and, for the asymmetric families, also with start and goal swapped ("backward").
//
// Speed: distance() is the hot query of the roadmaps. Every candidate first meets a cheap lower
// bound (its straight part, the turning it must do) against the best length so far, then its
// sign conditions (t >= 0, v <= 0, ...) as signs of sines, computed from the tangent directions
// without any trigonometric call; only survivors pay for atan2/asin/acos. For some families the
// total turning is fixed by the heading change alone, so their length needs no angle at all.
// The exact pieces are computed lazily, only when a word is asked for.

namespace pivot {
namespace {

using Kind = PathPiece::Kind;
constexpr Kind L = Kind::Left;
constexpr Kind S = Kind::Straight;
constexpr Kind R = Kind::Right;

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = 0.5 * std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on the paper's sign conditions: a piece that is zero up to rounding must not disqualify
// its path.
constexpr double kSlack = 10.0 * std::numeric_limits<double>::epsilon();
// "t + v = phi (mod 2 pi)" cannot tell a total turn of 0 from one of 2 pi near there; those
// rare cases compute the angles.
constexpr double kNearFullTurn = 1e-6;
// Pieces shorter than this (units of rho) are rounding noise and are left out of words.
constexpr double kTinyPiece = 1e-12;

/// Wraps into [-pi, pi]; the arguments here are sums of a few angles, so no fmod is needed.
inline double wrapPi(double a) {
  if (a > kPi) {
    a -= kTwoPi;
    if (a > kPi) a -= kTwoPi;
  } else if (a < -kPi) {
    a += kTwoPi;
    if (a < -kPi) a += kTwoPi;
  }
  return a;
}

/// Wraps an angle in [-4 pi, 2 pi) into [0, 2 pi).
inline double wrapTwoPi(double a) {
  if (a < 0.0) a += kTwoPi;
  if (a < 0.0) a += kTwoPi;
  return a;
}

/// A cheap lower bound of acos(z), z in [-1, 1]: acos lies above its chord on [0, 1], where it
/// is concave, and above its tangent at 0 on [-1, 0], where it is convex.
inline double acosLowerBound(double z) {
  return z >= 0.0 ? kHalfPi * (1.0 - z) : kHalfPi - z;
}

/// sqrt(q) >= m, decided without the square root.
inline bool rootAtLeast(double q, double m) {
  return !(m > 0.0) || q >= m * m;
}

inline bool nearFullTurn(double a) {
  return a < kNearFullTurn || a > kTwoPi - kNearFullTurn;
}

/// The goal seen from the start, in units of rho, for one of the mirror problems.
struct Problem {
  double x = 0.0, y = 0.0;
  double phi = 0.0;       ///< heading change, in [-pi, pi]
  double s = 0.0;         ///< sin(phi)
  double c = 1.0;         ///< cos(phi)
  double turn = 0.0;      ///< |phi|: every path turns at least this much in total
  bool timeflip = false;  ///< solution pieces are driven the other way
  bool reflect = false;   ///< solution pieces turn the other way
  bool backward = false;  ///< solution pieces come in reverse order
};

// A path to (-x, y, -phi) with every piece driven the other way reaches (x, y, phi).
Problem timeflipped(Problem p) {
  p.x = -p.x;
  p.phi = -p.phi;
  p.s = -p.s;
  p.timeflip = !p.timeflip;
  return p;
}

// A path to (x, -y, -phi) with left and right swapped reaches (x, y, phi).
Problem reflected(Problem p) {
  p.y = -p.y;
  p.phi = -p.phi;
  p.s = -p.s;
  p.reflect = !p.reflect;
  return p;
}

// The start seen from the goal, timeflipped: a path to it, pieces in reverse order, reaches the
// goal. Heading change, and so sin and cos, stay the same.
Problem backwards(Problem p) {
  const double x = p.x * p.c + p.y * p.s, y = p.x * p.s - p.y * p.c;
  p.x = x;
  p.y = y;
  p.backward = !p.backward;
  return p;
}

/// A candidate in its formula's own orientation: kinds and signed lengths (units of rho).
struct Base {
  std::array<Kind, 5> kinds{};
  std::array<double, 5> lengths{};
  int count = 0;
};

/// The candidate as a path of the original problem, units of rho, pieces not yet trimmed.
Base orient(Base b, const Problem& p) {
  for (int i = 0; i < b.count; ++i) {
    if (p.timeflip) b.lengths[i] = -b.lengths[i];
    if (p.reflect && b.kinds[i] != S) b.kinds[i] = b.kinds[i] == L ? R : L;
  }
  if (p.backward) {
    std::reverse(b.kinds.begin(), b.kinds.begin() + b.count);
    std::reverse(b.lengths.begin(), b.lengths.begin() + b.count);
  }
  return b;
}

/// Scales to meters and leaves out the pieces of zero length; the pieces either side of one
/// merge if they turn and drive the same way (an R- 0 L R- is one R-).
ReedsSheppWord toWord(const Base& b, double rho) {
  ReedsSheppWord w;
  for (int i = 0; i < b.count; ++i) {
    if (!(std::abs(b.lengths[i]) > kTinyPiece)) continue;
    const double length = rho * b.lengths[i];
    if (w.count > 0 && w.kinds[w.count - 1] == b.kinds[i] &&
        (w.lengths[w.count - 1] > 0.0) == (length > 0.0)) {
      w.lengths[w.count - 1] += length;
    } else {
      w.kinds[w.count] = b.kinds[i];
      w.lengths[w.count] = length;
      ++w.count;
    }
    w.length += std::abs(length);
  }
  return w;
}

// Sinks receive the candidates: offer(length, problem, make) where make() gives the Base; limit()
// is the length a candidate must beat to matter (candidates at or above it may be skipped).

/// Keeps the shortest length only: distance().
struct ShortestLength {
  double best = kInf;
  double limit() const { return best; }
  template <class Make>
  void offer(double length, const Problem&, const Make&) {
    if (length < best) best = length;
  }
};

/// Keeps the shortest candidate's pieces too: word() and path().
struct ShortestWord {
  double best = kInf;
  Base word;
  double limit() const { return best; }
  template <class Make>
  void offer(double length, const Problem& p, const Make& make) {
    if (length < best) {
      best = length;
      word = orient(make(), p);
    }
  }
};

/// Keeps every valid candidate: tests.
struct AllCandidates {
  std::vector<Base> all;
  double limit() const { return kInf; }
  template <class Make>
  void offer(double, const Problem& p, const Make& make) {
    all.push_back(orient(make(), p));
  }
};

// In the formulas below (xi, eta) is the vector from the start's left turning circle, centred
// at (0, 1), to a turning circle of the goal: its left one at (x - sin phi, y + cos phi) or its
// right one at (x + sin phi, y - cos phi). Directions such as "(ct, st) = k (cos t, sin t)" are
// kept unnormalised, so sign tests need no division. Lower bounds come before square roots
// (rootAtLeast) and sign tests before angles, because most candidates fail one of them.

// L+ S+ L+ (8.1): the straight is an outer tangent of the two left circles.
template <class Sink>
void lsl(const Problem& p, Sink& sink) {
  const double xi = p.x - p.s, eta = p.y - 1.0 + p.c;
  const double n2 = xi * xi + eta * eta;
  if (rootAtLeast(n2, sink.limit() - p.turn)) return;  // u = sqrt(n2), plus the turning
  // t is the heading of the straight and v = phi - t; both arcs go forward: sin t, sin v >= 0.
  const double slack = kSlack * (std::abs(xi) + std::abs(eta));
  if (eta < -slack || p.s * xi - p.c * eta < -slack) return;
  const auto angles = [&] {
    const double t = std::atan2(eta, xi);
    return std::array<double, 2>{t, wrapPi(p.phi - t)};
  };
  // With t and v in [0, pi], t + v is phi taken into [0, 2 pi): no atan2 needed.
  double turn = wrapTwoPi(p.phi);
  if (nearFullTurn(turn)) {
    const auto [t, v] = angles();
    turn = std::abs(t) + std::abs(v);
  }
  const double u = std::sqrt(n2);
  sink.offer(u + turn, p, [&] {
    const auto [t, v] = angles();
    return Base{{L, S, L}, {t, u, v}, 3};
  });
}

// L+ S+ R+ (8.2): the straight is an inner tangent from the left circle to the goal's right one.
template <class Sink>
void lsr(const Problem& p, Sink& sink) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 < 4.0) return;  // the circles overlap: no inner tangent
  if (rootAtLeast(n2 - 4.0, sink.limit() - p.turn)) return;
  const double u = std::sqrt(n2 - 4.0);
  // The centre line turned left by atan2(2, u), times n2.
  const double ct = u * xi - 2.0 * eta, st = 2.0 * xi + u * eta;
  // t >= 0 and v = t - phi >= 0.
  if (st < -kSlack * n2 || st * p.c - ct * p.s < -kSlack * n2) return;
  // Bound the arcs from their cosines before paying for atan2.
  const double inv = 1.0 / n2, cosV = (ct * p.c + st * p.s) * inv;
  if (u + acosLowerBound(ct * inv) + acosLowerBound(cosV) >= sink.limit()) return;
  const double t = std::atan2(st, ct), v = wrapPi(t - p.phi);
  sink.offer(std::abs(t) + u + std::abs(v), p, [&] { return Base{{L, S, R}, {t, u, v}, 3}; });
}

// L+ R- L (8.3): arcs on three touching circles, the middle one driven backward. With the last
// arc of either sign and the backward problem this covers C|C|C, C|CC and CC|C.
template <class Sink>
void lrl(const Problem& p, Sink& sink) {
  const double xi = p.x - p.s, eta = p.y - 1.0 + p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 > 16.0) return;  // no circle touches both left circles
  // |u| = 2 asin(n / 4) >= n / 2.
  if (rootAtLeast(0.25 * n2, sink.limit())) return;
  const double n = std::sqrt(n2);
  // t = atan2(eta, xi) + u / 2 + pi; n (cos t, sin t) from cos(u / 2) and sin(u / 2) = -n / 4.
  const double halfCos = std::sqrt(std::max(0.0, 1.0 - n2 / 16.0));
  const double ct = -halfCos * xi - 0.25 * n * eta, st = 0.25 * n * xi - halfCos * eta;
  if (st < -kSlack * n) return;  // t >= 0
  if (0.5 * n + (n > 0.0 ? acosLowerBound(ct / n) : 0.0) >= sink.limit()) return;
  const double u = -2.0 * std::asin(0.25 * n);
  // t + v = phi + u (mod 2 pi), so the outer arcs turn at least |wrap(phi + u)|.
  if (-u + std::abs(wrapPi(p.phi + u)) >= sink.limit()) return;
  const double t = wrapPi(std::atan2(eta, xi) + 0.5 * u + kPi);
  const double v = wrapPi(p.phi - t + u);
  sink.offer(std::abs(t) - u + std::abs(v), p, [&] { return Base{{L, R, L}, {t, u, v}, 3}; });
}

// L+ R+ L- R- (8.7): four arcs, the middle two of equal length u, a cusp between them.
template <class Sink>
void lrlrCuspMiddle(const Problem& p, Sink& sink) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 > 4.0 || p.turn >= sink.limit()) return;  // cos u = (2 + n) / 4 <= 1; all of it turns
  const double cu = 0.25 * (2.0 + std::sqrt(n2));
  // 2 u >= 4 sin(u / 2) = sqrt(8 (1 - cos u)).
  if (rootAtLeast(8.0 * (1.0 - cu), sink.limit())) return;
  const double su = std::sqrt(std::max(0.0, 1.0 - cu * cu));  // u in [0, pi / 3]
  // The paper's tau(u, -u) with delta = 2 u; its sign test (2 cos u - 1)^2 >= 0 always holds.
  const double sd = 2.0 * su * cu, cd = 2.0 * cu * cu - 1.0;
  const double a = su - sd, b = cu - cd - 1.0;
  const double st = eta * a - xi * b, ct = xi * a + eta * b;
  const double slack = kSlack * (std::abs(st) + std::abs(ct));
  if (st < -slack) return;  // t >= 0
  // v = t - 2 u - phi <= 0: sin(t - (2 u + phi)) <= 0.
  const double c2 = cd * p.c - sd * p.s, s2 = sd * p.c + cd * p.s;
  if (st * c2 - ct * s2 > slack) return;
  const double t = std::atan2(st, ct), u = std::acos(cu);
  const double v = wrapPi(t - 2.0 * u - p.phi);
  sink.offer(std::abs(t) + 2.0 * u + std::abs(v), p, [&] {
    return Base{{L, R, L, R}, {t, u, -u, v}, 4};
  });
}

// L+ R- L- R+ (8.8): four arcs, cusps around the middle two of equal length u.
template <class Sink>
void lrlrCuspsAround(const Problem& p, Sink& sink) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  const double cu = (20.0 - n2) / 16.0;  // cos u, u in [-pi / 2, 0]
  if (!(cu >= 0.0 && cu <= 1.0) || p.turn >= sink.limit()) return;
  if (rootAtLeast(8.0 * (1.0 - cu), sink.limit())) return;
  const double su = -std::sqrt(std::max(0.0, 1.0 - cu * cu));
  // The paper's tau(u, u): delta = 0 and the sign test 5 - 4 cos u > 0 always holds.
  const double a = su, b = cu - 2.0;
  const double st = eta * a - xi * b, ct = xi * a + eta * b;
  const double slack = kSlack * (std::abs(st) + std::abs(ct));
  // t >= 0 and v = t - phi >= 0.
  if (st < -slack || st * p.c - ct * p.s < -slack) return;
  const double t = std::atan2(st, ct), u = -std::acos(cu);
  const double v = wrapPi(t - p.phi);
  sink.offer(std::abs(t) - 2.0 * u + std::abs(v), p, [&] {
    return Base{{L, R, L, R}, {t, u, u, v}, 4};
  });
}

// L+ R- S- L- (8.9): a quarter turn before the straight, which ends on the goal's left circle.
template <class Sink>
void lrsl(const Problem& p, Sink& sink) {
  const double xi = p.x - p.s, eta = p.y - 1.0 + p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 < 8.0) return;  // u = 2 - sqrt(n2 - 4) must be <= 0
  // t + v = wrap(phi - pi / 2) with t >= 0 >= v, so |t| + |v| is at least its size.
  const double turn = std::abs(wrapPi(p.phi - kHalfPi));
  if (rootAtLeast(n2 - 4.0, sink.limit() - kHalfPi + 2.0 - turn)) return;
  const double r = std::sqrt(n2 - 4.0), u = 2.0 - r;
  // t = atan2(eta, xi) + atan2(r, -2), times n2.
  const double ct = -2.0 * xi - r * eta, st = r * xi - 2.0 * eta;
  // t >= 0 and v = phi - pi / 2 - t <= 0, i.e. cos(phi - t) >= 0.
  if (st < -kSlack * n2 || p.c * ct + p.s * st < -kSlack * n2) return;
  const double inv = 1.0 / n2, cosV = (p.s * ct - p.c * st) * inv;  // cos v = sin(phi - t)
  if (kHalfPi - u + acosLowerBound(ct * inv) + acosLowerBound(cosV) >= sink.limit()) return;
  const double t = std::atan2(st, ct), v = wrapPi(p.phi - kHalfPi - t);
  sink.offer(std::abs(t) + kHalfPi - u + std::abs(v), p, [&] {
    return Base{{L, R, S, L}, {t, -kHalfPi, u, v}, 4};
  });
}

// L+ R- S- R- (8.10): a quarter turn before the straight, which ends on the goal's right circle.
template <class Sink>
void lrsr(const Problem& p, Sink& sink) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 < 4.0) return;
  // t = atan2(xi, -eta) >= 0, and v = t + pi / 2 - phi <= 0, i.e. cos(t - phi) <= 0.
  const double slack = kSlack * (std::abs(xi) + std::abs(eta));
  if (xi < -slack || p.s * xi - p.c * eta > slack) return;
  const auto angles = [&] {
    const double t = std::atan2(xi, -eta);
    return std::array<double, 2>{t, wrapPi(t + kHalfPi - p.phi)};
  };
  // t - v = phi - pi / 2 (mod 2 pi) with t in [0, pi] and v in [-pi, 0]: no atan2 needed.
  double turn = wrapTwoPi(p.phi - kHalfPi);
  if (nearFullTurn(turn)) {
    const auto [t, v] = angles();
    turn = std::abs(t) + std::abs(v);
  }
  if (rootAtLeast(n2, sink.limit() - kHalfPi + 2.0 - turn)) return;  // |u| = sqrt(n2) - 2
  const double u = 2.0 - std::sqrt(n2);
  sink.offer(kHalfPi - u + turn, p, [&] {
    const auto [t, v] = angles();
    return Base{{L, R, S, R}, {t, -kHalfPi, u, v}, 4};
  });
}

// L+ R- S- L- R+ (8.11): quarter turns on both sides of the straight.
template <class Sink>
void lrslr(const Problem& p, Sink& sink) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 < 20.0) return;  // u = 4 - sqrt(n2 - 4) must be <= 0
  if (rootAtLeast(n2 - 4.0, sink.limit() - kPi + 4.0 - p.turn)) return;
  const double r = std::sqrt(n2 - 4.0), u = 4.0 - r;
  const double ct = -2.0 * xi - r * eta, st = r * xi - 2.0 * eta;
  // t >= 0 and v = t - phi >= 0.
  if (st < -kSlack * n2 || st * p.c - ct * p.s < -kSlack * n2) return;
  const double inv = 1.0 / n2, cosV = (ct * p.c + st * p.s) * inv;
  if (kPi - u + acosLowerBound(ct * inv) + acosLowerBound(cosV) >= sink.limit()) return;
  const double t = std::atan2(st, ct), v = wrapPi(t - p.phi);
  sink.offer(std::abs(t) + kPi - u + std::abs(v), p, [&] {
    return Base{{L, R, S, L, R}, {t, -kHalfPi, u, -kHalfPi, v}, 5};
  });
}

/// Offers every family in every mirror problem to the sink.
template <class Sink>
void solve(const Problem& base, Sink& sink) {
  const Problem reflect = reflected(base);
  const Problem mirrors[4] = {base, timeflipped(base), reflect, timeflipped(reflect)};
  const Problem back = backwards(base), backReflect = reflected(back);
  const Problem backMirrors[4] = {back, timeflipped(back), backReflect, timeflipped(backReflect)};

  // The families that usually win for poses far apart come first, those whose length needs no
  // angle (L S L, L R S R) before the others, so that the best so far prunes the rest early.
  for (const Problem& p : mirrors) lsl(p, sink);
  for (const Problem& p : mirrors) lrsr(p, sink);
  for (const Problem& p : backMirrors) lrsr(p, sink);
  for (const Problem& p : mirrors) lsr(p, sink);
  for (const Problem& p : mirrors) lrsl(p, sink);
  for (const Problem& p : backMirrors) lrsl(p, sink);
  for (const Problem& p : mirrors) lrslr(p, sink);
  // The arc-only families exist for close poses only; most of them fail their first test.
  for (const Problem& p : mirrors) lrl(p, sink);
  for (const Problem& p : backMirrors) lrl(p, sink);
  for (const Problem& p : mirrors) lrlrCuspMiddle(p, sink);
  for (const Problem& p : mirrors) lrlrCuspsAround(p, sink);
}

/// The goal in the start's frame, in units of rho.
Problem relativeProblem(const Pose2& a, const Pose2& b, double rho) {
  const double ca = std::cos(a.yaw), sa = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  double phi = b.yaw - a.yaw;
  phi = std::abs(phi) < 3.0 * kPi ? wrapPi(phi) : wrapAngle(phi);
  Problem p;
  p.x = (ca * dx + sa * dy) / rho;
  p.y = (ca * dy - sa * dx) / rho;
  p.phi = phi;
  p.s = std::sin(phi);
  p.c = std::cos(phi);
  p.turn = std::abs(phi);
  return p;
}

}  // namespace

std::string ReedsSheppWord::text() const {
  std::string out;
  for (int i = 0; i < count; ++i) {
    out += kinds[i] == L ? 'L' : kinds[i] == R ? 'R' : 'S';
    out += lengths[i] >= 0.0 ? '+' : '-';
  }
  return out;
}

ReedsSheppSteering::ReedsSheppSteering(double radius) : radius_(radius) {}

double ReedsSheppSteering::distance(const Pose2& a, const Pose2& b) const {
  ShortestLength sink;
  solve(relativeProblem(a, b, radius_), sink);
  return radius_ * sink.best;
}

ReedsSheppWord ReedsSheppSteering::word(const Pose2& a, const Pose2& b) const {
  ShortestWord sink;
  solve(relativeProblem(a, b, radius_), sink);
  return toWord(sink.word, radius_);
}

PlanarPath ReedsSheppSteering::path(const Pose2& a, const Pose2& b) const {
  const ReedsSheppWord w = word(a, b);
  PlanarPath path(a, radius_);
  for (int i = 0; i < w.count; ++i)
    path.append({w.kinds[i], std::abs(w.lengths[i]), w.lengths[i] > 0.0, {}});
  return path;
}

std::vector<ReedsSheppWord> ReedsSheppSteering::candidates(const Pose2& a, const Pose2& b) const {
  AllCandidates sink;
  solve(relativeProblem(a, b, radius_), sink);
  std::vector<ReedsSheppWord> out;
  out.reserve(sink.all.size());
  for (const Base& c : sink.all) out.push_back(toWord(c, radius_));
  return out;
}

}  // namespace pivot
