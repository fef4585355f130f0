#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "geometry/Pose2.h"
#include "scene/JsonReader.h"

namespace pivot {

/// An axis-aligned rectangle of the floor that everything must stay inside.
struct Bounds {
  double xmin = 0.0, ymin = 0.0, xmax = 1.0, ymax = 1.0;

  bool contains(double x, double y) const {
    return x >= xmin && x <= xmax && y >= ymin && y <= ymax;
  }
};

/// A box standing on the floor: a rectangle (centre, size, yaw) extruded to `height`.
struct BoxObstacle {
  double cx = 0.0, cy = 0.0;
  double sx = 1.0, sy = 1.0;
  double yaw = 0.0;
  double height = 1.0;
};

/// A triangle mesh placed on the floor; its vertices are in meters, z up.
struct MeshObstacle {
  std::string file;                ///< as written in the scene
  std::filesystem::path resolved;  ///< the file found on disk
  Pose2 pose;
  double scale = 1.0;
};

struct Obstacle {
  std::string name;
  std::variant<BoxObstacle, MeshObstacle> shape;
  Json extra = Json::object();  ///< unknown fields, kept on save
  std::set<std::string> given;  ///< optional fields the file wrote ("yaw"), kept on save
};

struct RobotSpec {
  std::string model = "assets/hrp2/hrp2.urdf";
  /// The robot's profile (pivot-robot-profile/1); empty: the one beside the URDF.
  std::string profile;
  // The planning volumes: the scene's, else its profile's "planning" section, else these
  // (HRP-2's figures).
  double depth = 0.36;  ///< footprint along the facing direction x
  double width = 0.62;  ///< footprint across
  double height = 1.54;
  double grasp_gap = 0.15;  ///< gap between the footprint's front edge and the grasped face
  /// Each hand and wrist beside a face next to the grasped one: this far along that face from
  /// the grasped face, and this far out from it, m.
  double hand_depth = 0.12, hand_width = 0.10;
  /// The knees while walking: this far ahead of the footprint, this wide and this high, m.
  double knee_depth = 0.08, knee_width = 0.32, knee_height = 0.6;
};

/// Planner settings stored with the scene. Defaults are documented in docs/formats.md.
struct PlannerSettings {
  double turning_radius = 0.5;  ///< Reeds-Shepp radius of the box's supporting edge, m
  std::uint64_t seed = 1;
  double time_limit_s = 60.0;
  double walk_turning_radius = 0.3;  ///< radius of the robot's smooth forward walk, m
  double walk_linear_max = 1.0;      ///< shorter walks are linear (x, y, yaw) interpolations, m
};

/// A pivot-scene/1 document: the room, the box, the robot and where the box must go.
struct Scene {
  std::string name;
  std::string note;
  Bounds bounds;
  double object_sx = 0.5, object_sy = 0.5, object_sz = 0.7;
  /// The box's mass, kg, and its Coulomb friction on the floor: what the motion's balance
  /// and the physics replay assume (the planner does not use them).
  double object_mass = 10.0;
  double object_friction = 0.6;
  RobotSpec robot;
  bool grasps_are_faces = true;  ///< "grasps": "faces"; otherwise an explicit list
  std::vector<Pose2> grasps;     ///< robot poses in the object frame, in order
  Pose2 start;
  Pose2 goal;
  std::vector<Obstacle> obstacles;
  PlannerSettings planner;

  /// What the robot section falls back to: RobotSpec's defaults with the planning volumes of
  /// the robot's profile, when it has one. A field equal to it is saved only when given.
  RobotSpec robot_defaults;

  std::filesystem::path source;  ///< the file it was read from, if any
  Json extra = Json::object();   ///< unknown fields of every section, kept on save
  /// The optional fields the file wrote ("robot.model", "planner.seed"): saved even when they
  /// hold their defaults, where an optional field the file did not have is saved only when it
  /// differs from its default.
  std::set<std::string> given;
};

/// Walls 1 m thick and 10 m high just outside the bounds (below, above, left, right): how the
/// collision world keeps every body inside them.
std::array<BoxObstacle, 4> boundsWalls(const Bounds& bounds);

/// The four face grasps of a box (+x, +y, -x, -y faces), robot poses in the object frame.
std::vector<Pose2> faceGrasps(double sx, double sy, const RobotSpec& robot);

/// The robot's planar volume while it holds the box: its footprint stretched forward by the
/// grasp gap, as a rectangle centred at `center` in the robot frame.
struct Rect {
  Pose2 center;
  double sx = 0.0, sy = 0.0;
};
Rect holdingFootprint(const RobotSpec& robot);
Rect walkingFootprint(const RobotSpec& robot);

/// The supporting edge's frame in the robot frame: on the floor at the grasped face, facing the
/// robot's direction. The edge frame is what follows the Reeds-Shepp curve during a transfer.
Pose2 edgeInRobotFrame(const RobotSpec& robot);

/// Poses derived from the object pose and a grasp index.
Pose2 robotPoseForGrasp(const Scene& scene, const Pose2& object, int grasp);
Pose2 edgePoseForGrasp(const Scene& scene, const Pose2& object, int grasp);
Pose2 objectPoseFromEdge(const Scene& scene, const Pose2& edge, int grasp);

}  // namespace pivot
