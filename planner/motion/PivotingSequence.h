#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/Pose2.h"
#include "plan/Plan.h"
#include "scene/Scene.h"

namespace pivot {

class CollisionWorld;

/// How a transfer's edge path becomes pivots. The defaults suit the reference box (0.5 m wide
/// faces, 0.7 m high) and HRP-2, whose steps while manipulating are 0.1-0.3 m long.
struct PivotingSettings {
  /// Largest rotation of one pivot, rad. 0.2 rad: the moving end of a 0.5 m supporting edge
  /// travels w beta = 0.1 m, which HRP-2's hands follow without a step, and a pivot advances the
  /// edge's midpoint w sin(beta / 2) = 5 cm (a tenth of the box), so a pair of pivots makes
  /// 0.1 m: one short step per pair, half of HRP-2's usual 0.2-0.3 m stride, as suits a robot
  /// leaning on a load. The box's yaw then swings only +-0.1 rad about the path.
  double max_angle = 0.2;
  /// Tilt of the box towards the robot about its supporting edge while it is pivoted, rad.
  /// 0.1 rad (5.7 deg) lifts the far bottom edge of a 0.5 m box by 5 cm, clear of the floor's
  /// friction, and moves the top of a 0.7 m box only 7 cm towards the robot, so its weight stays
  /// mostly on the floor and the lean stays inside the robot's holding volume.
  double tilt = 0.1;
  /// Largest distance of the edge frame's origin (the supporting edge's midpoint for face
  /// grasps) from the planned edge path at the end of each pivot, m. 4 cm, under a tenth of the
  /// box: lines, arcs and cusps are followed within a few millimetres; the slack serves the
  /// final correction and turns in place, whose wobble is r max_angle / 2 = 2.5 cm. It bounds
  /// how far the robot strays from its certified path; the box itself is checked anyway.
  double tolerance = 0.04;
  /// Half-width of the window for the edge's yaw about the path's heading where it is nearest,
  /// rad. max_angle / 2 lets straight pieces use full pivots that swing the box symmetrically.
  /// The window narrows ahead of places where the box swung that far would collide, and shifts
  /// by up to half its width to steer the edge back onto the path.
  double heading_tolerance = 0.1;
  /// The segment must end this close to its last sample (box centre, m and rad).
  double final_tolerance_m = 0.01;
  double final_tolerance_rad = 0.017453292519943295;  ///< 1 deg
  /// A colliding pivot is halved until it is free or smaller than this, rad.
  double min_angle = 0.002;
  /// Largest motion of any point of the box's footprint between two footprint checks of a
  /// rotation, m. The predicate is boolean, so this step is the resolution of the sweep.
  double check_step = 0.005;
};

/// One rotation of the tilted box about a vertical axis through one end vertex of its
/// supporting edge.
struct Pivot {
  /// 0: the left end vertex (+y of the edge frame: on the left of the robot facing the box),
  /// 1: the right end vertex (-y).
  int vertex = 0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< the vertex on the floor, world frame
  double angle = 0.0;                                ///< signed rotation about +z, rad
  Pose2 objectBefore, objectAfter;                   ///< box centre, flat
  Pose2 edgeBefore, edgeAfter;                       ///< the edge frame, flat
  int sample = 0;  ///< the plan sample nearest to where the pivot ends
};

/// The box's motion for one transfer segment. It has phaseCount() phases: 0 tilts the box up
/// about its supporting edge, 1..n are the pivots (the box stays tilted), n + 1 sets it down
/// flat, ready to be released at a regrasp or at the goal.
struct PivotingSequence {
  bool ok = false;
  std::string message;           ///< why not, naming the sample index and the arc length
  int failed_sample = -1;        ///< plan sample nearest to where it failed
  double failed_arc_length = 0;  ///< distance along the edge path to there, m
  std::vector<Pivot> pivots;
  Pose2 start_edge, end_edge;  ///< the edge frame before the first and after the last pivot
  Pose2 object_in_edge;        ///< the box centre in the edge frame (fixed by the grasp)
  /// The supporting edge's end vertices in the edge frame: [0] left (+y), [1] right (-y).
  std::array<Eigen::Vector2d, 2> vertices{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double object_height = 0.0;
  double tilt = 0.0;
  double max_deviation = 0.0;  ///< largest distance of the edge origin from the path, pivot ends
  double final_error_m = 0.0;  ///< box centre after the last pivot vs the last sample
  double final_error_rad = 0.0;
  int correction_pivots = 0;  ///< pivots appended at the end to reach the final pose

  int pivotCount() const { return static_cast<int>(pivots.size()); }
  int phaseCount() const { return pivotCount() + 2; }
};

/// True when the box, standing flat with its centre at `object`, touches nothing.
using FootprintFree = std::function<bool(const Pose2& object)>;

/// The box alone checked against `world`'s obstacles and bounds (as the planner checks it).
/// `world` and `scene` must outlive the returned predicate.
FootprintFree boxFootprintFree(const CollisionWorld& world, const Scene& scene);

/// Turns one transfer segment into pivots about alternating end vertices of the supporting edge
/// that keep the edge within the settings' tolerances of the planned edge path (forwards,
/// backwards through cusps, arcs and rotations in place), keep the swept footprint free
/// (halving colliding pivots), and end at the last sample within the final tolerances.
PivotingSequence planPivoting(const Scene& scene, const PlanSegment& transfer,
                              const FootprintFree& isFree, const PivotingSettings& settings = {});

/// `pose` rotated by `angle` about the vertical axis through `center`.
Pose2 rotateAbout(const Pose2& pose, const Eigen::Vector2d& center, double angle);

/// The flat edge frame at fraction u in [0, 1] of `phase` (see PivotingSequence).
Pose2 edgePoseAt(const PivotingSequence& sequence, int phase, double u);
/// The tilt at fraction u of `phase`: rising smoothly in phase 0, constant during the pivots,
/// falling to 0 in the last phase.
double tiltAt(const PivotingSequence& sequence, int phase, double u);

/// The 3D pose of the box's centre (half its height above the floor when flat) with its edge
/// frame at `edge` and the box tilted by `tilt` about the supporting edge towards the robot:
/// the box's far side lifts while the edge stays on the floor.
Eigen::Isometry3d boxPoseTilted(const Pose2& edge, const Pose2& objectInEdge,
                                double supportingEdgeX, double objectHeight, double tilt);
/// The box's 3D pose at fraction u of `phase`.
Eigen::Isometry3d boxPoseAt(const PivotingSequence& sequence, int phase, double u);

}  // namespace pivot
