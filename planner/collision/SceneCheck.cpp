#include "collision/SceneCheck.h"

#include <cstdio>

#include "collision/RectDistance.h"
#include "scene/SceneJson.h"

namespace pivot {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

std::string poseText(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", p.x, p.y, p.yaw);
  return buf;
}

void checkPlacement(const Scene& scene, const CollisionWorld& world, const char* key,
                    const Pose2& pose, std::vector<SceneProblem>& out) {
  const Bounds& b = scene.bounds;
  if (!b.contains(pose.x, pose.y)) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " is outside the bounds [%g, %g, %g, %g]", b.xmin, b.ymin,
                  b.xmax, b.ymax);
    out.push_back({true, key, poseText(pose) + buf});
    return;
  }
  const std::vector<std::string> hit = world.obstaclesHit(objectAssembly(scene), pose);
  if (!hit.empty()) {
    out.push_back({true, key, "the box at " + poseText(pose) + " collides with " + joinNames(hit)});
    return;
  }
  if (freeGrasps(scene, world, pose).empty()) {
    std::string detail;
    for (std::size_t g = 0; g < scene.grasps.size(); ++g) {
      const auto robotHit =
          world.obstaclesHit(holdingRobotAssembly(scene, static_cast<int>(g)), pose);
      detail += (detail.empty() ? "" : "; ") + std::string("grasp ") + std::to_string(g) +
                " hits " + joinNames(robotHit);
    }
    out.push_back({true, key, "no grasp whose robot is collision-free (" + detail + ")"});
  }
}

// Farthest the robot's walking footprint may stand from the box and still hold it, m: arms
// reach about this far in front of the body.
constexpr double kGraspReach = 0.5;

// A listed grasp the robot could not hold: standing in the box, or out of its arms' reach.
void checkGrasps(const Scene& scene, std::vector<SceneProblem>& out) {
  if (scene.grasps_are_faces) return;
  const Pose2 box{0.0, 0.0, 0.0};
  const FloorRect boxRect = FloorRect::make(box, scene.object_sx, scene.object_sy);
  const Rect walker = walkingFootprint(scene.robot);
  for (std::size_t g = 0; g < scene.grasps.size(); ++g) {
    const Pose2 at = compose(robotPoseForGrasp(scene, box, static_cast<int>(g)), walker.center);
    const std::string key = "grasps[" + std::to_string(g) + "]";
    // Touching is holding; overlapping by more than a millimetre is standing in it.
    if (rectsOverlap(boxRect, FloorRect::make(at, walker.sx - 0.002, walker.sy - 0.002))) {
      out.push_back({true, key, "the robot stands inside the box (its footprint overlaps it)"});
      continue;
    }
    const double gap = rectDistance(boxRect, FloorRect::make(at, walker.sx, walker.sy));
    if (gap > kGraspReach) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "the robot stands %.3g m from the box, beyond the %.3g m its arms reach", gap,
                    kGraspReach);
      out.push_back({true, key, buf});
    }
  }
}

}  // namespace

std::string SceneProblem::format(const Scene& scene) const {
  return scene.source.string() + ": " + path + ": " + (error ? "" : "warning: ") + message;
}

std::vector<int> freeGrasps(const Scene& scene, const CollisionWorld& world, const Pose2& object) {
  std::vector<int> free;
  for (std::size_t g = 0; g < scene.grasps.size(); ++g) {
    if (!world.collides(holdingRobotAssembly(scene, static_cast<int>(g)), object))
      free.push_back(static_cast<int>(g));
  }
  return free;
}

std::vector<SceneProblem> checkScene(const Scene& scene, const CollisionWorld& world) {
  std::vector<SceneProblem> problems;
  checkGrasps(scene, problems);
  checkPlacement(scene, world, "start", scene.start, problems);
  checkPlacement(scene, world, "goal", scene.goal, problems);
  const HeightBand band = planningBand(scene);
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (!world.footprints()[i].empty()) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "' has no footprint: none of it lies between %g m (floor) and %g m (the "
                  "bodies' top), so planning ignores it",
                  band.floor, band.top);
    problems.push_back(
        {false, "obstacles[" + std::to_string(i) + "]", "'" + scene.obstacles[i].name + buf});
  }
  if (!resolveScenePath(scene, scene.robot.model)) {
    problems.push_back({false, "robot.model",
                        "file '" + scene.robot.model +
                            "' not found; planning uses the footprint, drawing the robot and "
                            "making its whole-body motion need the model"});
  }
  return problems;
}

}  // namespace pivot
