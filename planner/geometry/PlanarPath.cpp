#include "geometry/PlanarPath.h"

#include <algorithm>
#include <cmath>

namespace pivot {

PlanarPath::PlanarPath(const Pose2& start, double radius) : start_(start), radius_(radius) {}

void PlanarPath::append(const PathPiece& piece) {
  if (!(piece.length > 0.0)) return;
  const Pose2 from = pieces_.empty() ? start_
                                     : advance(pieceStarts_.back(), pieces_.back(), radius_,
                                               pieces_.back().length);
  pieces_.push_back(piece);
  pieceStarts_.push_back(from);
  pieceOffsets_.push_back(length_);
  length_ += piece.length;
}

void PlanarPath::appendPath(const PlanarPath& other) {
  for (const PathPiece& p : other.pieces_) append(p);
}

std::size_t PlanarPath::pieceAt(double s, double* local) const {
  if (pieces_.empty()) {
    if (local) *local = 0.0;
    return 0;
  }
  s = std::clamp(s, 0.0, length_);
  auto it = std::upper_bound(pieceOffsets_.begin(), pieceOffsets_.end(), s);
  std::size_t i = static_cast<std::size_t>(it - pieceOffsets_.begin());
  i = i == 0 ? 0 : i - 1;
  if (local) *local = std::min(s - pieceOffsets_[i], pieces_[i].length);
  return i;
}

Pose2 PlanarPath::at(double s) const {
  if (pieces_.empty()) return start_;
  double local = 0.0;
  const std::size_t i = pieceAt(s, &local);
  return advance(pieceStarts_[i], pieces_[i], radius_, local);
}

Pose2 PlanarPath::advance(const Pose2& from, const PathPiece& piece, double radius, double s) {
  const double sign = piece.forward ? 1.0 : -1.0;
  switch (piece.kind) {
    case PathPiece::Kind::Straight:
      return {from.x + sign * s * std::cos(from.yaw), from.y + sign * s * std::sin(from.yaw),
              from.yaw};
    case PathPiece::Kind::Left: {
      const double phi = sign * s / radius;
      return {from.x + radius * (std::sin(from.yaw + phi) - std::sin(from.yaw)),
              from.y + radius * (std::cos(from.yaw) - std::cos(from.yaw + phi)),
              wrapAngle(from.yaw + phi)};
    }
    case PathPiece::Kind::Right: {
      const double phi = -sign * s / radius;
      return {from.x + radius * (std::sin(from.yaw) - std::sin(from.yaw + phi)),
              from.y + radius * (std::cos(from.yaw + phi) - std::cos(from.yaw)),
              wrapAngle(from.yaw + phi)};
    }
    case PathPiece::Kind::Linear: {
      const double t = piece.length > 0.0 ? s / piece.length : 0.0;
      return {from.x + t * piece.delta.x, from.y + t * piece.delta.y,
              wrapAngle(from.yaw + t * piece.delta.yaw)};
    }
  }
  return from;
}

SpeedBound PlanarPath::speedBound(std::size_t i) const {
  const PathPiece& p = pieces_.at(i);
  switch (p.kind) {
    case PathPiece::Kind::Straight:
      return {1.0, 0.0};
    case PathPiece::Kind::Left:
    case PathPiece::Kind::Right:
      return {1.0, 1.0 / radius_};
    case PathPiece::Kind::Linear:
      return {std::hypot(p.delta.x, p.delta.y) / p.length, std::abs(p.delta.yaw) / p.length};
  }
  return {};
}

SpeedBound PlanarPath::speedBound() const {
  SpeedBound b;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const SpeedBound pb = speedBound(i);
    b.linear = std::max(b.linear, pb.linear);
    b.angular = std::max(b.angular, pb.angular);
  }
  return b;
}

PlanarPath PlanarPath::reversed() const {
  PlanarPath back(end(), radius_);
  for (auto it = pieces_.rbegin(); it != pieces_.rend(); ++it) {
    PathPiece p = *it;
    p.forward = !p.forward;
    p.delta = {-p.delta.x, -p.delta.y, -p.delta.yaw};
    back.append(p);
  }
  return back;
}

PlanarPath PlanarPath::prefix(double s) const {
  PlanarPath out(start_, radius_);
  for (std::size_t i = 0; i < pieces_.size() && pieceOffsets_[i] < s; ++i) {
    PathPiece p = pieces_[i];
    const double keep = std::min(p.length, s - pieceOffsets_[i]);
    if (p.kind == PathPiece::Kind::Linear) {
      const double t = keep / p.length;
      p.delta = {p.delta.x * t, p.delta.y * t, p.delta.yaw * t};
    }
    p.length = keep;
    out.append(p);
  }
  return out;
}

std::string PlanarPath::word() const {
  std::string w;
  for (const PathPiece& p : pieces_) {
    switch (p.kind) {
      case PathPiece::Kind::Left:
        w += 'L';
        break;
      case PathPiece::Kind::Straight:
        w += 'S';
        break;
      case PathPiece::Kind::Right:
        w += 'R';
        break;
      case PathPiece::Kind::Linear:
        w += 'I';
        continue;
    }
    w += p.forward ? '+' : '-';
  }
  return w;
}

}  // namespace pivot
