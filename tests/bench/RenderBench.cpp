// Frame times of the headless renderer (EGL, llvmpipe without a GPU) at 1280x720 with a
// 20,000-node roadmap whose edges are drawn as their Reeds-Shepp curves. Three ways to draw:
//   CachedFrame      the roadmap already in GPU buffers: what a viewer pays per frame;
//   StepThenFrame    one more node and its edges appended first: stepping a trace forward;
//   RebuiltFrame     the geometry rebuilt and uploaded from scratch every frame (the baseline
//                    that GPU-resident geometry avoids).
// Each reports ms_per_frame; docs/benchmarks.md records the figures.

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "geometry/Random.h"
#include "render/EglContext.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "scene/SceneJson.h"
#include "steering/ReedsShepp.h"
#include "trace/TraceReplay.h"

namespace {

using namespace pivot;
using namespace pivot::render;

constexpr Size kSize{1280, 720};
constexpr int kNodes = 20000;
constexpr int kEdgesPerNode = 3;

// A roadmap like a long planning run's: random box poses over the scene's floor, each joined
// to its nearest earlier nodes (by index order, a cheap stand-in for a neighbour search).
RoadmapState bigRoadmap(const Scene& scene, int nodes) {
  RoadmapState state(static_cast<int>(scene.grasps.size()));
  Rng rng(7);
  const Bounds& b = scene.bounds;
  const ReedsSheppSteering rs(scene.planner.turning_radius);
  for (int i = 0; i < nodes; ++i) {
    const Pose2 q{rng.uniform(b.xmin, b.xmax), rng.uniform(b.ymin, b.ymax), rng.angle()};
    state.object.addNode(q, i % 7 == 0   ? NodeKind::Critical
                            : i % 3 == 0 ? NodeKind::Connector
                                         : NodeKind::Guard);
    // Nearest among the last 200 nodes, so edges stay local as a PRM's do.
    std::vector<std::pair<double, int>> near;
    for (int j = std::max(0, i - 200); j < i; ++j)
      near.push_back({planarDistance(q, state.object.node(j).q), j});
    std::partial_sort(near.begin(),
                      near.begin() + std::min<std::size_t>(kEdgesPerNode, near.size()), near.end());
    for (std::size_t k = 0; k < near.size() && k < kEdgesPerNode; ++k) {
      const Pose2& p = state.object.node(near[k].second).q;
      state.object.addEdge(near[k].second, i, rs.distance(p, q), rs.word(p, q).text());
    }
  }
  return state;
}

struct Bench {
  Scene scene;
  std::unique_ptr<EglContext> context;
  std::unique_ptr<SceneRenderer> renderer;
  CameraView camera;

  Bench() : scene(loadScene(PIVOT_SOURCE_DIR "/scenes/two_passages.json")) {
    if (!EglContext::create(kSize, context).ok() || !SceneRenderer::create(renderer).ok())
      context.reset();
    camera = TopCamera::frame(scene.bounds, kSize).view();
  }
  ~Bench() { renderer.reset(); }
};

Frame frameOf(const Bench& b, const RoadmapState& state) {
  Frame f;
  f.scene = &b.scene;
  f.roadmaps = &state;
  f.turningRadius = b.scene.planner.turning_radius;
  return f;
}

void report(benchmark::State& state, double seconds, int frames, const RoadmapState& roadmaps) {
  state.counters["ms_per_frame"] = 1000.0 * seconds / frames;
  state.counters["nodes"] = roadmaps.object.nodeCount();
  state.counters["edges"] = roadmaps.object.edgeCount();
}

void CachedFrame(benchmark::State& state) {
  Bench b;
  if (!b.context) return state.SkipWithError("no EGL display");
  const RoadmapState roadmaps = bigRoadmap(b.scene, kNodes);
  const Frame f = frameOf(b, roadmaps);
  b.renderer->draw(*b.context, b.camera, f);  // first frame builds and uploads
  double seconds = 0.0;
  int frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    b.renderer->draw(*b.context, b.camera, f);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++frames;
  }
  report(state, seconds, frames, roadmaps);
}

void StepThenFrame(benchmark::State& state) {
  Bench b;
  if (!b.context) return state.SkipWithError("no EGL display");
  // Replaying a growing roadmap: the renderer sees one more node (and its edges) each frame.
  const RoadmapState full = bigRoadmap(b.scene, kNodes + 2000);
  RoadmapState roadmaps = bigRoadmap(b.scene, kNodes);
  b.renderer->draw(*b.context, b.camera, frameOf(b, roadmaps));
  double seconds = 0.0;
  int frames = 0, next = kNodes, nextEdge = roadmaps.object.edgeCount();
  for (auto _ : state) {
    if (next >= full.object.nodeCount()) break;
    roadmaps.object.addNode(full.object.node(next).q, full.object.node(next).kind);
    while (nextEdge < full.object.edgeCount() && full.object.edge(nextEdge).b == next) {
      const RoadmapEdge& e = full.object.edge(nextEdge++);
      roadmaps.object.addEdge(e.a, e.b, e.length, e.word);
    }
    ++next;
    const auto t0 = std::chrono::steady_clock::now();
    b.renderer->draw(*b.context, b.camera, frameOf(b, roadmaps));
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++frames;
  }
  report(state, seconds, frames, roadmaps);
}

void RebuiltFrame(benchmark::State& state) {
  Bench b;
  if (!b.context) return state.SkipWithError("no EGL display");
  const RoadmapState roadmaps = bigRoadmap(b.scene, kNodes);
  double seconds = 0.0;
  int frames = 0;
  for (auto _ : state) {
    // A new renderer holds nothing: every curve is sampled and uploaded again.
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<SceneRenderer> fresh;
    SceneRenderer::create(fresh);
    fresh->draw(*b.context, b.camera, frameOf(b, roadmaps));
    fresh.reset();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++frames;
  }
  report(state, seconds, frames, roadmaps);
}

BENCHMARK(CachedFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(StepThenFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RebuiltFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
