// Golden pictures: small renders compared with the PNGs in tests/golden/ within a tolerance
// (like Filament's: a channel may be off by 5 of 255, and at most 0.1% of pixels may fail). On a
// failure the actual picture and a diff land in the build's golden_output/ folder. To accept new
// pictures on purpose: PIVOT_UPDATE_GOLDENS=1 build/release/tests/pivot_render_tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "../unit/TestFiles.h"
#include "RoadmapFixtures.h"
#include "pipeline/PlanningRun.h"
#include "render/EglContext.h"
#include "render/ImageCompare.h"
#include "render/OrbitCamera.h"
#include "render/Png.h"
#include "render/RobotGeometry.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "scene/SceneJson.h"
#include "trace/TraceReplay.h"

namespace pivot::render {
namespace {

constexpr Size kSize{320, 240};
const GoldenTolerance kTolerance;

void expectGolden(const std::string& name, const Frame& frame, bool perspective = false,
                  const Bounds* framing = nullptr) {
  std::unique_ptr<EglContext> context;
  const Status opened = EglContext::create(kSize, context);
  ASSERT_TRUE(opened.ok()) << opened.message;
  std::unique_ptr<SceneRenderer> renderer;
  ASSERT_TRUE(SceneRenderer::create(renderer).ok());
  const Bounds& b = framing != nullptr ? *framing : frame.scene->bounds;
  const CameraView camera =
      perspective ? OrbitCamera::frame(b, kSize, 1.6).view()
                  : TopCamera::frame(b, kSize, 0.05, {0, renderer->legendWidth(frame)}).view();
  Status s = renderer->draw(*context, camera, frame);
  ASSERT_TRUE(s.ok()) << s.message;
  Image actual;
  ASSERT_TRUE(context->readPixels(actual).ok());
  renderer.reset();

  const std::filesystem::path golden =
      std::filesystem::path(PIVOT_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  if (std::getenv("PIVOT_UPDATE_GOLDENS") != nullptr) {
    ASSERT_TRUE(writePng(actual, golden).ok());
    std::cout << "updated " << golden << "\n";
    return;
  }
  Image expected;
  ASSERT_TRUE(readPng(golden, expected).ok())
      << golden << " is missing or unreadable; write it with PIVOT_UPDATE_GOLDENS=1";
  const ImageDifference d = compareImages(actual, expected, kTolerance.maxChannel);
  ASSERT_TRUE(d.sameSize) << name << ": the golden is " << expected.width << "x" << expected.height;
  if (matchesGolden(d, kTolerance)) return;
  const std::filesystem::path out = std::filesystem::path(PIVOT_TEST_OUTPUT);
  std::filesystem::create_directories(out);
  writePng(actual, out / (name + ".actual.png"));
  writePng(d.diff, out / (name + ".diff.png"));
  ADD_FAILURE() << name << ": " << d.failing << " pixels (" << 100.0 * d.failingFraction
                << "%) differ by more than " << kTolerance.maxChannel << "/255, mean difference "
                << d.meanChannel << "/255; see " << (out / (name + ".actual.png")) << " and "
                << (out / (name + ".diff.png"));
}

// At 320x240 a legend would hide half the picture: only the roadmap-kinds golden has one.
Frame sceneOnly(const Scene& scene) {
  Frame f;
  f.scene = &scene;
  f.layers.set(Layer::Legend, false);
  return f;
}

TEST(Golden, EmptyScene) {
  const Scene scene = loadScene(test::testData("empty_room.json"));
  expectGolden("empty_room_top", sceneOnly(scene));
}

TEST(Golden, ReferenceScenesTopView) {
  for (const char* name : {"open_room", "one_passage", "two_passages", "unreachable"}) {
    const Scene scene = loadScene(test::sourceFile(std::string("scenes/") + name + ".json"));
    expectGolden(std::string(name) + "_top", sceneOnly(scene));
  }
}

TEST(Golden, EveryRoadmapKindAtOneStep) {
  const Scene scene = loadScene(test::testData("empty_room.json"));
  const Trace trace = fixtures::everyRoadmapKind(scene);
  const RoadmapState state = replay(trace.events(), trace.size(), 4);
  Frame f = sceneOnly(scene);
  f.roadmaps = &state;
  f.turningRadius = scene.planner.turning_radius;
  f.layers = LayerSet::all();
  expectGolden("every_roadmap_kind_top", f);
}

// Real planner output, seeded, so the picture is the same on every run.
struct Planned {
  Scene scene;
  Plan plan;
  std::vector<TraceEvent> events;
};

Planned planned(const std::string& name, std::uint64_t seed) {
  Planned p{loadScene(test::sourceFile("scenes/" + name + ".json")), {}, {}};
  RegraspSettings settings;
  settings.seed = seed;
  RegraspPlanner planner(p.scene, settings);
  p.plan = runPlanning(planner, p.scene, settings).plan;
  p.events = planner.trace().events();
  return p;
}

TEST(Golden, OnePassageRoadmapsAfterSeeding) {
  const Planned p = planned("one_passage", 1);
  ASSERT_EQ(p.plan.status, PlanStatus::Solved);
  std::size_t end = p.events.size();
  for (std::size_t i = 0; i < p.events.size(); ++i)
    if (p.events[i].type == TraceEvent::Type::Phase && p.events[i].phase > Phase::Seeding) {
      end = i;
      break;
    }
  const RoadmapState state = replay(p.events, end, static_cast<int>(p.scene.grasps.size()));
  EXPECT_GT(state.object.nodeCount(), 10);
  EXPECT_GT(state.regrasp.edgeCount(), 0);
  Frame f = sceneOnly(p.scene);
  f.roadmaps = &state;
  f.turningRadius = p.scene.planner.turning_radius;
  expectGolden("one_passage_seeding_top", f);
}

TEST(Golden, TwoPassagesPlanWithRegrasps) {
  const Planned p = planned("two_passages", 3);
  ASSERT_EQ(p.plan.status, PlanStatus::Solved);
  ASSERT_GE(p.plan.regrasps(), 2);
  Frame f = sceneOnly(p.scene);
  f.plan = &p.plan;
  expectGolden("two_passages_plan_top", f);
  // Half way through, in perspective: the box and the robot's footprint where they are then.
  f.time = PlanPlayback(p.plan).duration() / 2.0;
  expectGolden("two_passages_plan_perspective", f, true);
}

// Both URDFs at once, close up: HRP-2 half-sitting, and the test arm with its joints turned
// (a box, cylinders, a sphere and a mesh).
TEST(Golden, RobotsInPerspective) {
  const Scene scene = loadScene(test::testData("empty_room.json"));
  DrawList bodies;
  const RobotModel hrp2 = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  const Eigen::VectorXd half = standingConfiguration(hrp2);
  RobotGeometry(hrp2).build(standingBase(hrp2, half, {2.6, 2.6, -0.6}), half, bodies);
  const RobotModel arm = RobotModel::load(test::sourceFile("assets/robots/test_arm.urdf"));
  Eigen::VectorXd q = standingConfiguration(arm);
  for (int i = 0; i < arm.dof(); ++i)
    q[i] = std::clamp(0.4 * (i + 1), arm.lowerLimits()[i], arm.upperLimits()[i]);
  RobotGeometry(arm).build(standingBase(arm, q, {1.6, 2.6, 0.3}), q, bodies);
  Frame f = sceneOnly(scene);
  f.robot = &bodies;
  f.layers.set(Layer::Boxes, false);
  const Bounds closeUp{1.3, 2.1, 3.0, 3.1};
  expectGolden("robots_perspective", f, true, &closeUp);
}

}  // namespace
}  // namespace pivot::render
