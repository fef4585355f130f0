// Roadmaps as the renderer draws them: every edge along the very curve the planner steered and
// checked, the drawing of an earlier trace step a prefix of a later one's, and node markers in
// their colours where the nodes are.
#include <gtest/gtest.h>

#include <memory>

#include "../unit/TestFiles.h"
#include "RoadmapFixtures.h"
#include "pipeline/PlanningRun.h"
#include "render/EglContext.h"
#include "render/RoadmapGeometry.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "scene/InputLimits.h"
#include "scene/SceneJson.h"
#include "trace/TraceReplay.h"

namespace pivot::render {
namespace {

struct PlannedRun {
  Scene scene;
  std::vector<TraceEvent> events;
};

PlannedRun planOnePassage() {
  PlannedRun r{loadScene(test::sourceFile("scenes/one_passage.json")), {}};
  RegraspSettings settings;
  settings.seed = 2;
  RegraspPlanner planner(r.scene, settings);
  runPlanning(planner, r.scene, settings);
  r.events = planner.trace().events();
  return r;
}

std::vector<RoadmapRef> allRefs(int grasps) {
  std::vector<RoadmapRef> refs = {
      {RoadmapRef::Kind::Object, 0}, {RoadmapRef::Kind::Regrasp, 0}, {RoadmapRef::Kind::Walk, 0}};
  for (int g = 0; g < grasps; ++g) refs.push_back({RoadmapRef::Kind::Grasp, g});
  return refs;
}

TEST(RoadmapGeometry, EveryEdgeIsDrawnAlongTheCurveThePlannerChecked) {
  const PlannedRun run = planOnePassage();
  const int grasps = static_cast<int>(run.scene.grasps.size());
  const RoadmapState state = replay(run.events, run.events.size(), grasps);
  int checked = 0;
  for (const RoadmapRef& ref : allRefs(grasps)) {
    const RoadmapGeometry geometry(run.scene, ref, run.scene.planner.turning_radius);
    const Roadmap& roadmap = state.roadmap(ref);
    const std::span<const PlanarPath> walks = ref.kind == RoadmapRef::Kind::Regrasp
                                                  ? std::span<const PlanarPath>(state.regraspWalks)
                                                  : std::span<const PlanarPath>();
    for (int e = 0; e < roadmap.edgeCount(); ++e) {
      const RoadmapEdge& edge = roadmap.edge(e);
      const PlanarPath curve = geometry.edgeCurve(roadmap, e, walks);
      ASSERT_NEAR(curve.length(), edge.length, 1e-9) << ref.name() << " edge " << e;
      if (ref.kind != RoadmapRef::Kind::Regrasp) {
        EXPECT_EQ(curve.word(), edge.word) << ref.name() << " edge " << e;
      }
      const Pose2 a = geometry.nodePoint(roadmap.node(edge.a).q),
                  b = geometry.nodePoint(roadmap.node(edge.b).q);
      EXPECT_LT(planarDistance(curve.start(), a), 1e-9) << ref.name() << " edge " << e;
      EXPECT_LT(planarDistance(curve.end(), b), 1e-6) << ref.name() << " edge " << e;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(RoadmapGeometry, AnEarlierStepIsAPrefixOfALaterOne) {
  const PlannedRun run = planOnePassage();
  const int grasps = static_cast<int>(run.scene.grasps.size());
  const RoadmapRef ref{RoadmapRef::Kind::Grasp, 0};
  RoadmapGeometry grown(run.scene, ref, run.scene.planner.turning_radius);
  const RoadmapState all = replay(run.events, run.events.size(), grasps);
  grown.sync(all.roadmap(ref));
  ASSERT_GT(all.roadmap(ref).edgeCount(), 20);
  for (std::size_t step : {run.events.size() / 3, run.events.size() / 2, run.events.size()}) {
    const RoadmapState s = replay(run.events, step, grasps);
    const Roadmap& r = s.roadmap(ref);
    RoadmapGeometry fresh(run.scene, ref, run.scene.planner.turning_radius);
    fresh.sync(r);
    grown.sync(r);  // going back keeps what was built
    EXPECT_TRUE(grown.appendedOnly());
    const auto counts = grown.counts(r.nodeCount(), r.edgeCount());
    ASSERT_EQ(counts.lines, fresh.drawing().lines.size()) << "step " << step;
    ASSERT_EQ(counts.markers, fresh.drawing().markers.size()) << "step " << step;
    for (std::size_t i = 0; i < counts.lines; ++i)
      ASSERT_EQ(grown.drawing().lines[i].x, fresh.drawing().lines[i].x);
  }
  // Another roadmap in the same place starts the drawing over.
  Roadmap other;
  other.addNode({1.0, 1.0, 0.0}, NodeKind::Seed);
  grown.sync(other);
  EXPECT_FALSE(grown.appendedOnly());
  EXPECT_EQ(grown.drawing().markers.size(), 1u);
}

TEST(RoadmapGeometry, CurvesAreSampledRoundAndStraightsInOneStep) {
  PlanarPath p({0, 0, 0}, 0.5);
  p.append({PathPiece::Kind::Straight, 1.0, true, {}});
  p.append({PathPiece::Kind::Left, 0.5 * 1.2, true, {}});  // 1.2 rad of turning
  const std::vector<Pose2> points = sampleCurve(p, 0.12);
  ASSERT_EQ(points.size(), 1u + 1u + 10u);
  EXPECT_NEAR(points[1].x, 1.0, 1e-12);
  EXPECT_NEAR(points.back().yaw, 1.2, 1e-9);
}

// A file may carry a walk of 6 m at a radius of 1e-7 m (6e7 radians of turning): its drawing
// stays bounded instead of taking gigabytes.
TEST(RoadmapGeometry, ATightCurveIsSampledIntoBoundedPoints) {
  PlanarPath p({0, 0, 0}, 1e-7);
  p.append({PathPiece::Kind::Left, 6.0, true, {}});
  p.append({PathPiece::Kind::Straight, 1.0, true, {}});
  const std::vector<Pose2> points = sampleCurve(p);
  EXPECT_LE(points.size(), 1u + static_cast<std::size_t>(limits::kCurvePoints));
  EXPECT_GT(points.size(), 1000u);
}

::testing::AssertionResult colourAt(const Image& image, double px, double py, Rgba want) {
  const auto got = image.pixel(static_cast<int>(px), static_cast<int>(py));
  const auto w = want.bytes();
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(got[c]) - int(w[c])) > 6)
      return ::testing::AssertionFailure()
             << "pixel (" << int(px) << ", " << int(py) << ") is " << int(got[0]) << ","
             << int(got[1]) << "," << int(got[2]) << ", expected " << int(w[0]) << "," << int(w[1])
             << "," << int(w[2]);
  return ::testing::AssertionSuccess();
}

TEST(RoadmapGeometry, NodeMarkersHaveTheirColoursWhereTheNodesAre) {
  const Scene scene = loadScene(test::testData("empty_room.json"));
  const Trace trace = fixtures::everyRoadmapKind(scene);
  const RoadmapState state = replay(trace.events(), trace.size(), 4);
  const Size size{640, 480};
  std::unique_ptr<EglContext> context;
  ASSERT_TRUE(EglContext::create(size, context).ok());
  std::unique_ptr<SceneRenderer> renderer;
  ASSERT_TRUE(SceneRenderer::create(renderer).ok());
  Frame f;
  f.scene = &scene;
  f.roadmaps = &state;
  f.turningRadius = scene.planner.turning_radius;
  f.layers = LayerSet::all();
  f.layers.set(Layer::Boxes, false);
  const TopCamera cam = TopCamera::frame(scene.bounds, size, 0.05, {0, renderer->legendWidth(f)});
  ASSERT_TRUE(renderer->draw(*context, cam.view(), f).ok());
  Image image;
  ASSERT_TRUE(context->readPixels(image).ok());
  auto at = [&](const Pose2& p, Rgba c) {
    return colourAt(image, cam.pixelX(p.x), cam.pixelY(p.y), c);
  };
  const Roadmap& object = state.object;
  EXPECT_TRUE(at(object.node(2).q, palette::kGuard));
  EXPECT_TRUE(at(object.node(4).q, palette::kConnector));
  EXPECT_TRUE(at(object.node(0).q, palette::kStartGoalNode));
  // A grasp's nodes sit on its supporting edge, off the box's centre.
  const Pose2 seed = edgePoseForGrasp(scene, state.grasps[0].node(1).q, 0);
  EXPECT_TRUE(at(seed, palette::graspColour(0)));
  // The regrasp roadmap's nodes are robot poses.
  EXPECT_TRUE(at(state.regrasp.node(1).q, palette::kRegraspNode));
  // A diffusion node is a ring in its own colour (its hollow shows the edges through it).
  const Pose2 ring = edgePoseForGrasp(scene, state.grasps[1].node(1).q, 1);
  int ringPixels = 0;
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx)
      ringPixels +=
          colourAt(image, cam.pixelX(ring.x) + dx, cam.pixelY(ring.y) + dy, palette::kDiffusion)
              ? 1
              : 0;
  EXPECT_GE(ringPixels, 4);
  // Turning the grasp roadmaps off leaves the floor where grasp 0's node was.
  f.layers.set(Layer::Grasps, false);
  ASSERT_TRUE(renderer->draw(*context, cam.view(), f).ok());
  ASSERT_TRUE(context->readPixels(image).ok());
  EXPECT_TRUE(at(seed, palette::kFloor));
  EXPECT_TRUE(at(object.node(2).q, palette::kGuard));
  renderer.reset();
}

}  // namespace
}  // namespace pivot::render
