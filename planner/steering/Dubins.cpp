#include "steering/Dubins.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace pivot {
namespace {

using Kind = PathPiece::Kind;
constexpr Kind L = Kind::Left;
constexpr Kind S = Kind::Straight;
constexpr Kind R = Kind::Right;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHalfPi = 0.5 * std::numbers::pi;
// An arc this close to a full turn is a zero arc that rounding pushed below zero.
constexpr double kFullTurnSlack = 1e-12;
// Pieces shorter than this (units of the radius) are rounding noise.
constexpr double kTinyPiece = 1e-12;

/// A forward turn angle in [0, 2 pi); the arguments are sums of a few angles, |a| < 6 pi.
double forwardAngle(double a) {
  while (a < 0.0) a += kTwoPi;
  while (a >= kTwoPi) a -= kTwoPi;
  return a >= kTwoPi - kFullTurnSlack ? 0.0 : a;
}

/// Three forward pieces; lengths in units of the radius.
struct Word {
  std::array<Kind, 3> kinds{L, S, L};
  std::array<double, 3> lengths{0.0, 0.0, 0.0};
  double total = std::numeric_limits<double>::infinity();
};

/// The goal seen from the start, in units of the radius; `mirror` swaps left and right.
struct Problem {
  double x, y, phi, s, c;
  bool mirror;
};

Problem mirrored(const Problem& p) {
  return {p.x, -p.y, -p.phi, -p.s, p.c, !p.mirror};
}

void offer(Word& best, const Problem& p, std::array<Kind, 3> kinds, double t, double u, double v) {
  if (!(t + u + v < best.total)) return;
  if (p.mirror)
    for (Kind& k : kinds) k = k == L ? R : k == R ? L : S;
  best = {kinds, {t, u, v}, t + u + v};
}

// In the start's frame its left circle is centred at (0, 1); the goal's left circle at
// (x - sin phi, y + cos phi) and its right circle at (x + sin phi, y - cos phi).

// L S L: outer tangent of the two left circles.
void lsl(const Problem& p, Word& best) {
  const double xi = p.x - p.s, eta = p.y - 1.0 + p.c;
  const double t = forwardAngle(std::atan2(eta, xi));
  offer(best, p, {L, S, L}, t, std::sqrt(xi * xi + eta * eta), forwardAngle(p.phi - t));
}

// L S R: inner tangent from the left circle to the goal's right circle.
void lsr(const Problem& p, Word& best) {
  const double xi = p.x + p.s, eta = p.y - 1.0 - p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 < 4.0) return;  // the circles overlap
  const double u = std::sqrt(n2 - 4.0);
  // The centre line turned left by atan2(2, u) is the straight's heading.
  const double t = forwardAngle(std::atan2(2.0 * xi + u * eta, u * xi - 2.0 * eta));
  offer(best, p, {L, S, R}, t, u, forwardAngle(t - p.phi));
}

// L R L: a right circle touching both left circles; both of its two positions are tried.
void lrl(const Problem& p, Word& best) {
  const double xi = p.x - p.s, eta = p.y - 1.0 + p.c;
  const double n2 = xi * xi + eta * eta;
  if (n2 > 16.0 || n2 == 0.0) return;  // too far apart, or the same circle (L S L covers it)
  const double n = std::sqrt(n2);
  const double h = std::sqrt(4.0 - 0.25 * n2) / n;  // offset of the middle centre, per unit n
  for (const double side : {1.0, -1.0}) {
    // From the start's left centre to the middle centre, and from there to the goal's.
    const double ax = 0.5 * xi - side * h * eta, ay = 0.5 * eta + side * h * xi;
    const double bx = xi - ax, by = eta - ay;
    const double t = forwardAngle(std::atan2(ay, ax) + kHalfPi);
    const double heading = std::atan2(by, bx) - kHalfPi;  // at the second tangent point
    offer(best, p, {L, R, L}, t, forwardAngle(t - heading), forwardAngle(p.phi - heading));
  }
}

Word shortest(const Pose2& a, const Pose2& b, double radius) {
  const double ca = std::cos(a.yaw), sa = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double phi = wrapAngle(b.yaw - a.yaw);
  const Problem p{(ca * dx + sa * dy) / radius,
                  (ca * dy - sa * dx) / radius,
                  phi,
                  std::sin(phi),
                  std::cos(phi),
                  false};
  const Problem m = mirrored(p);
  Word best;
  for (const Problem& q : {p, m}) {
    lsl(q, best);
    lsr(q, best);
    lrl(q, best);
  }
  // Rounding noise is no piece; without it an L 0 L is one arc.
  for (double& l : best.lengths)
    if (l < kTinyPiece) l = 0.0;
  if (best.lengths[1] == 0.0 && best.kinds[0] == best.kinds[2]) {
    best.lengths[0] += best.lengths[2];
    best.lengths[2] = 0.0;
  }
  return best;
}

}  // namespace

DubinsSteering::DubinsSteering(double radius) : radius_(radius) {}

double DubinsSteering::distance(const Pose2& a, const Pose2& b) const {
  const Word w = shortest(a, b, radius_);
  // Summed like PlanarPath::append does, so that distance() == path().length() exactly.
  double length = 0.0;
  for (double l : w.lengths)
    if (l > 0.0) length += radius_ * l;
  return length;
}

PlanarPath DubinsSteering::path(const Pose2& a, const Pose2& b) const {
  const Word w = shortest(a, b, radius_);
  PlanarPath path(a, radius_);
  for (int i = 0; i < 3; ++i) path.append({w.kinds[i], radius_ * w.lengths[i], true, {}});
  return path;
}

}  // namespace pivot
