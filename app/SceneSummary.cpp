#include "SceneSummary.h"

#include <cstdio>
#include <ostream>

#include "collision/SceneCheck.h"

namespace pivot::app {

namespace {

std::string graspList(const std::vector<int>& grasps) {
  std::string s;
  for (int g : grasps) s += (s.empty() ? "" : ", ") + std::to_string(g);
  return s.empty() ? "none" : s;
}

}  // namespace

void printSceneSummary(const LoadedScene& loaded, std::ostream& out) {
  const Scene& s = loaded.scene;
  std::size_t meshes = 0;
  for (const Obstacle& o : s.obstacles)
    meshes += std::holds_alternative<MeshObstacle>(o.shape) ? 1 : 0;
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "scene %s (%s)\n"
      "  room      %.2f x %.2f m, %zu obstacles (%zu boxes, %zu meshes)\n"
      "  box       %.2f x %.2f x %.2f m, from [%.2f, %.2f, %.3f] to [%.2f, %.2f, %.3f]\n"
      "  robot     footprint %.2f x %.2f m, height %.2f m, grasp gap %.2f m, %zu grasps (%s)\n",
      s.name.c_str(), s.source.string().c_str(), s.bounds.xmax - s.bounds.xmin,
      s.bounds.ymax - s.bounds.ymin, s.obstacles.size(), s.obstacles.size() - meshes, meshes,
      s.object_sx, s.object_sy, s.object_sz, s.start.x, s.start.y, s.start.yaw, s.goal.x, s.goal.y,
      s.goal.yaw, s.robot.depth, s.robot.width, s.robot.height, s.robot.grasp_gap, s.grasps.size(),
      s.grasps_are_faces ? "faces" : "listed");
  out << buf;
  out << "  grasps    free at start: " << graspList(freeGrasps(s, loaded.world, s.start))
      << "; free at goal: " << graspList(freeGrasps(s, loaded.world, s.goal)) << "\n";
  std::snprintf(buf, sizeof buf, "  planner   turning radius %.2f m, seed %llu, time limit %g s\n",
                s.planner.turning_radius, static_cast<unsigned long long>(s.planner.seed),
                s.planner.time_limit_s);
  out << buf;
}

}  // namespace pivot::app
