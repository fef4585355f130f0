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

void printFootprints(const LoadedScene& loaded, bool vertices, std::ostream& out) {
  const Scene& s = loaded.scene;
  const HeightBand band = planningBand(s);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "footprints (what planning sees: geometry from %.3f m to %.2f m, projected)\n",
                band.floor, band.top);
  out << buf;
  const auto ring = [&](const char* what, const std::vector<Point2>& points) {
    out << "      " << what;
    for (const Point2& p : points) {
      std::snprintf(buf, sizeof buf, " (%.6f, %.6f)", p[0], p[1]);
      out << buf;
    }
    out << "\n";
  };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Footprint& f = loaded.world.footprints()[i];
    std::size_t holes = 0;
    for (const FootprintPolygon& p : f.polygons) holes += p.holes.size();
    std::snprintf(buf, sizeof buf, "  %-16s %zu polygons, %zu holes, %zu lines, %zu vertices",
                  ("'" + s.obstacles[i].name + "'").c_str(), f.polygons.size(), holes,
                  f.lines.size(), f.vertexCount());
    out << buf;
    if (f.triangles > 0) {
      std::snprintf(buf, sizeof buf, "; %zu triangles, %zu floor, %zu above", f.triangles,
                    f.floorTriangles, f.aboveTriangles);
      out << buf;
    }
    out << (f.empty() ? " (empty: ignored)\n" : "\n");
    if (!vertices) continue;
    for (const FootprintPolygon& p : f.polygons) {
      ring("outline", p.outer);
      for (const auto& h : p.holes) ring("hole   ", h);
    }
    for (const auto& l : f.lines) ring("line   ", l);
  }
}

}  // namespace pivot::app
