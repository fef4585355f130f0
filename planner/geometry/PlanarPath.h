#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/Pose2.h"

namespace pivot {

/// One piece of a planar path: a circular arc turning left or right, a straight line (each
/// driven forward or backward), or a linear interpolation of (x, y, yaw).
struct PathPiece {
  enum class Kind : std::uint8_t { Left, Straight, Right, Linear };
  Kind kind = Kind::Straight;
  double length = 0.0;  ///< span of the path parameter, meters; arc length for arcs and lines
  bool forward = true;  ///< arcs and lines: driving direction
  Pose2 delta;          ///< Linear only: world-frame change of (x, y, yaw) over the piece
};

/// How fast a frame can move along a path piece: |d position / ds| <= linear and
/// |d yaw / ds| <= angular. A point at distance r from the frame moves at most
/// (linear + r * angular) per unit of s, which is what certified validation needs.
struct SpeedBound {
  double linear = 0.0;
  double angular = 0.0;
};

/// A continuous planar motion of a frame, parameterised by s in [0, length()]. Reeds-Shepp,
/// Dubins and walking paths are all PlanarPaths, so one validator certifies them all.
class PlanarPath {
 public:
  PlanarPath() = default;
  /// An empty path at `start`; arcs appended later turn with `radius`.
  PlanarPath(const Pose2& start, double radius);

  void append(const PathPiece& piece);
  /// Appends all pieces of `other`, which must start where this path ends.
  void appendPath(const PlanarPath& other);

  double length() const { return length_; }
  double radius() const { return radius_; }
  const Pose2& start() const { return start_; }
  Pose2 end() const { return pieceStarts_.empty() ? start_ : at(length_); }
  std::span<const PathPiece> pieces() const { return pieces_; }
  bool empty() const { return pieces_.empty(); }

  /// The pose at path parameter s (clamped to [0, length()]).
  Pose2 at(double s) const;
  /// Index of the piece holding s, and s measured from that piece's start.
  std::size_t pieceAt(double s, double* local = nullptr) const;
  /// Path parameter where piece i ends (exactly where piece i + 1 starts).
  double pieceEnd(std::size_t i) const {
    return i + 1 < pieceOffsets_.size() ? pieceOffsets_[i + 1] : length_;
  }
  SpeedBound speedBound(std::size_t piece) const;
  /// The largest bound over all pieces.
  SpeedBound speedBound() const;
  /// The first `s` of the path (clamped), as a path of its own.
  PlanarPath prefix(double s) const;
  /// The same motion driven backwards, from the end to the start: pieces in reverse order, each
  /// with the same turn and the other driving direction.
  PlanarPath reversed() const;
  /// Steering word such as "L+S+R-"; a linear piece is written "I".
  std::string word() const;

  /// The pose reached by driving `piece` from `from` with turning radius `radius`.
  static Pose2 advance(const Pose2& from, const PathPiece& piece, double radius, double s);

 private:
  Pose2 start_;
  double radius_ = 1.0;
  double length_ = 0.0;
  std::vector<PathPiece> pieces_;
  std::vector<Pose2> pieceStarts_;
  std::vector<double> pieceOffsets_;
};

}  // namespace pivot
