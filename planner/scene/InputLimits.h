#pragma once

#include <cstddef>

namespace pivot {

/// What every reader accepts at most. A file beyond a limit is refused with exit 2 and the JSON
/// path, before the work it would cost; docs/formats.md lists the limits and why each is where
/// it is (well above any real scene, plan, trace or motion, well below what exhausts the stack,
/// the memory or the time).
namespace limits {

inline constexpr std::size_t kJsonFileBytes = std::size_t{1} << 30;  ///< 1 GiB per JSON file
inline constexpr int kJsonDepth = 64;               ///< nesting of arrays and objects
inline constexpr std::size_t kStringBytes = 65536;  ///< one string field (a name, a path, a note)
inline constexpr std::size_t kObstacles = 100000;   ///< obstacles in a scene
inline constexpr std::size_t kMeshTriangles = 10000000;  ///< triangles of one mesh file
inline constexpr std::size_t kGrasps = 64;               ///< grasps in a scene
inline constexpr std::size_t kPlanSamples = 10000000;    ///< samples of all a plan's segments
inline constexpr std::size_t kTraceEvents = 50000000;    ///< events in a trace
inline constexpr std::size_t kWalkPieces = 10000;        ///< pieces of one walk in a trace
inline constexpr std::size_t kMotionFrames = 10000000;   ///< frames of a motion
inline constexpr std::size_t kScriptActions = 100000;    ///< actions of a GUI script
/// Largest coordinate, m, and size of an obstacle, m: well above any room, well below where areas
/// and distances overflow.
inline constexpr double kCoordinate = 1e6;
/// Largest angle, rad (a yaw is wrapped by the planner; 1e300 would have no digits left).
inline constexpr double kAngle = 1e3;
/// Largest dimension of the box and of the robot, m.
inline constexpr double kBodySize = 100.0;
/// Turning radii of a scene's planner settings, m.
inline constexpr double kSceneMinTurningRadius = 0.01;
inline constexpr double kSceneMaxTurningRadius = 100.0;
/// Smallest turning radius of a steered curve, m: sampling a curve costs its turning angle, so
/// a radius far below any robot's would cost unbounded points.
inline constexpr double kMinTurningRadius = 0.001;
/// Largest turning radius of a steered curve in a plan or a trace, m (as large as a coordinate).
inline constexpr double kMaxTurningRadius = kCoordinate;
/// Points one drawn curve is sampled into at most, whatever its length and radius.
inline constexpr int kCurvePoints = 4096;

}  // namespace limits
}  // namespace pivot
