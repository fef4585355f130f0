#include "plan/MotionTime.h"

#include <cmath>

namespace pivot {

PathExtent pathExtent(const PlanarPath& path) {
  PathExtent e;
  for (const PathPiece& piece : path.pieces()) {
    switch (piece.kind) {
      case PathPiece::Kind::Straight:
        e.distance += piece.length;
        break;
      case PathPiece::Kind::Left:
      case PathPiece::Kind::Right:
        e.distance += piece.length;
        e.turning += piece.length / path.radius();
        break;
      case PathPiece::Kind::Linear:
        e.distance += std::hypot(piece.delta.x, piece.delta.y);
        e.turning += std::abs(piece.delta.yaw);
        break;
    }
  }
  return e;
}

double carrySeconds(const MotionTimeModel& model, const PathExtent& extent) {
  return model.carry_s_per_m * extent.distance + model.carry_s_per_rad * extent.turning;
}

double walkSeconds(const MotionTimeModel& model, const PathExtent& extent) {
  return model.walk_s_per_m * extent.distance + model.walk_s_per_rad * extent.turning;
}

double planMotionSeconds(const Plan& plan, const MotionTimeModel& model) {
  double total = plan.segments.empty() ? 0.0 : model.rest_s;
  for (const PlanSegment& seg : plan.segments) {
    const bool transfer = seg.type == PlanSegment::Type::Transfer;
    PathExtent e;
    for (std::size_t k = 1; k < seg.samples.size(); ++k) {
      const Pose2& a = transfer ? *seg.samples[k - 1].edge : seg.samples[k - 1].robot;
      const Pose2& b = transfer ? *seg.samples[k].edge : seg.samples[k].robot;
      e.distance += planarDistance(a, b);
      e.turning += angleDistance(a, b);
    }
    total += transfer ? model.transfer_s + carrySeconds(model, e)
                      : model.transit_s + walkSeconds(model, e);
  }
  return total;
}

}  // namespace pivot
