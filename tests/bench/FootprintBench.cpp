// Planar queries against walls written as boxes and as meshes, and the reduction of a large mesh
// to its footprint. Distance* report ns_per_query on the same random box poses;
// DistanceRatio times box and mesh walls interleaved and reports mesh_over_box. Reduce1M writes
// a room of about a million triangles to OBJ once, then times loading and reducing it.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <random>
#include <vector>

#include "collision/CollisionWorld.h"
#include "collision/Footprint.h"
#include "collision/MeshLoader.h"
#include "scene/SceneJson.h"

namespace {

using namespace pivot;
constexpr std::size_t kPoses = 4096;

const std::vector<Pose2>& poses() {
  static const std::vector<Pose2> p = [] {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> x(0.5, 13.5), y(0.5, 6.5),
        yaw(-std::numbers::pi, std::numbers::pi);
    std::vector<Pose2> out;
    for (std::size_t i = 0; i < kPoses; ++i) out.push_back({x(rng), y(rng), yaw(rng)});
    return out;
  }();
  return p;
}

struct Loaded {
  Scene scene;
  CollisionWorld world;
  Assembly body;
  explicit Loaded(const std::string& name)
      : scene(loadScene(std::string(PIVOT_SOURCE_DIR) + "/scenes/" + name + ".json")),
        world(scene),
        body(transferAssembly(scene, 0)) {}
};

const Loaded& loaded(const std::string& name) {
  static std::vector<std::unique_ptr<Loaded>> cache;
  for (const auto& l : cache)
    if (l->scene.name == name) return *l;
  cache.push_back(std::make_unique<Loaded>(name));
  return *cache.back();
}

void distanceOf(benchmark::State& state, const std::string& name) {
  const Loaded& l = loaded(name);
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    sum += l.world.distance(l.body, poses()[i++ % kPoses]);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_query"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DistanceBoxWalls(benchmark::State& s) {
  distanceOf(s, "two_passages");
}
void BM_DistanceMeshWalls(benchmark::State& s) {
  distanceOf(s, "two_passages_walls");
}
void BM_DistanceRoomMesh(benchmark::State& s) {
  distanceOf(s, "two_passages_room");
}
BENCHMARK(BM_DistanceBoxWalls);
BENCHMARK(BM_DistanceMeshWalls);
BENCHMARK(BM_DistanceRoomMesh);

// Box walls and the one-OBJ-per-wall twin, 4096 poses each in turn, so both see the same load.
void BM_DistanceRatio(benchmark::State& state) {
  const Loaded& boxes = loaded("two_passages");
  const Loaded& meshes = loaded("two_passages_walls");
  using Clock = std::chrono::steady_clock;
  double box = 0.0, mesh = 0.0, sum = 0.0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (const Pose2& p : poses()) sum += boxes.world.distance(boxes.body, p);
    auto t1 = Clock::now();
    for (const Pose2& p : poses()) sum += meshes.world.distance(meshes.body, p);
    auto t2 = Clock::now();
    box += std::chrono::duration<double>(t1 - t0).count();
    mesh += std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(sum);
  }
  state.counters["mesh_over_box"] = mesh / box;
}
BENCHMARK(BM_DistanceRatio)->Unit(benchmark::kMillisecond);

// A 40 x 25 m room as a scan would give it: walls of no thickness, 30 closed round pillars and
// a floor, each surface finely tessellated (about 1,000,000 triangles in all).
std::filesystem::path millionTriangleRoom() {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "pivot_bench_million_triangles.obj";
  if (std::filesystem::exists(file)) return file;
  std::ofstream out(file);
  out << std::setprecision(9);
  std::size_t vertices = 0;
  // A surface patch p(u, v), u and v in [0, 1], as an n x m grid of quads.
  const auto patch = [&](auto p, int n, int m) {
    const std::size_t base = vertices;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= m; ++j) {
        const auto [x, y, z] = p(static_cast<double>(i) / n, static_cast<double>(j) / m);
        out << "v " << x << ' ' << y << ' ' << z << '\n';
        ++vertices;
      }
    const auto at = [&](int i, int j) {
      return base + static_cast<std::size_t>(i * (m + 1) + j) + 1;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) {
        out << "f " << at(i, j) << ' ' << at(i + 1, j) << ' ' << at(i + 1, j + 1) << '\n';
        out << "f " << at(i, j) << ' ' << at(i + 1, j + 1) << ' ' << at(i, j + 1) << '\n';
      }
  };
  using P = std::array<double, 3>;
  patch([](double u, double v) { return P{40.0 * u, 25.0 * v, 0.0}; }, 400, 250);  // floor
  for (const double y : {0.0, 25.0})
    patch([y](double u, double v) { return P{40.0 * u, y, 2.5 * v}; }, 400, 25);
  for (const double x : {0.0, 40.0})
    patch([x](double u, double v) { return P{x, 25.0 * u, 2.5 * v}; }, 250, 25);
  for (int k = 0; k < 30; ++k) {
    // Closed: the side, and top and bottom discs that share its rim.
    const double cx = 4.0 + 6.0 * (k % 6), cy = 4.0 + 4.5 * (k / 6);
    const auto rim = [cx, cy](double u, double r, double z) {
      const double a = 2.0 * std::numbers::pi * u;
      return P{cx + r * std::cos(a), cy + r * std::sin(a), z};
    };
    patch([&](double u, double v) { return rim(u, 0.3, 2.5 * v); }, 300, 33);
    for (const double z : {0.0, 2.5})
      patch([&](double u, double v) { return rim(u, 0.3 * v, z); }, 300, 4);
  }
  return file;
}

void BM_Reduce1M(benchmark::State& state) {
  const std::filesystem::path file = millionTriangleRoom();
  using Clock = std::chrono::steady_clock;
  double load = 0.0, reduce = 0.0;
  std::size_t triangles = 0, vertices = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    const TriangleMesh mesh = loadTriangleMesh(file);
    auto t1 = Clock::now();
    const Footprint f = meshFootprint(mesh, {}, 1.0, {kFloorTolerance, 1.54});
    auto t2 = Clock::now();
    load += std::chrono::duration<double>(t1 - t0).count();
    reduce += std::chrono::duration<double>(t2 - t1).count();
    triangles = mesh.triangles.size();
    vertices = f.vertexCount();
    benchmark::DoNotOptimize(f);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["load_s"] = load / n;
  state.counters["reduce_s"] = reduce / n;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["footprint_vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_Reduce1M)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
