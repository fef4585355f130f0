// The physics replay (simulate/): the short push's motion run in MuJoCo stands and delivers the
// box; closed loop the corridor's robot stays on its planned stance, open loop it drifts; a box too
// heavy for the robot or a grip too weak for the box fails, with the time and cause; same input,
// same result; the progress callback can stop it; a motion that does not fit the robot is refused.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <sstream>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "motion/MotionGenerator.h"
#include "motion/MotionJson.h"
#include "pipeline/PlanningRun.h"
#include "plan/PlanJson.h"
#include "scene/JsonReader.h"
#include "scene/SceneJson.h"
#include "simulate/MujocoScene.h"
#include "simulate/PhysicsReplay.h"
#include "simulate/SimulationReport.h"

namespace pivot {
namespace {

const RobotModel& hrp2() {
  static const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  return model;
}

struct ShortPush {
  Scene scene;
  Motion motion;
};

// The 0.6 m push planned and made into a whole-body motion once per test program.
const ShortPush& shortPush() {
  static const ShortPush push = [] {
    ShortPush p;
    p.scene = loadScene(test::testData("short_push.json"));
    RegraspSettings settings;
    settings.seed = 1;
    RegraspPlanner planner(p.scene, settings);
    const Plan plan = runPlanning(planner, p.scene, settings).plan;
    const CollisionWorld world(p.scene);
    MotionResult r = generateMotion(p.scene, plan, hrp2(), world);
    EXPECT_TRUE(r.ok) << r.message;
    p.motion = std::move(r.motion);
    return p;
  }();
  return push;
}

TEST(Simulation, ShortPushStandsAndDeliversTheBox) {
  const ShortPush& p = shortPush();
  ASSERT_FALSE(p.motion.frames.empty());
  const PhysicsSettings settings = physicsFor(p.scene);
  const SimulationResult r = simulateMotion(hrp2(), p.scene, p.motion, settings);
  EXPECT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.failure.empty());
  EXPECT_NEAR(r.simulated_s, r.duration_s, 0.02);
  EXPECT_LT(r.max_tilt_deg, 10.0);
  EXPECT_LT(r.final_box_position_error_m, settings.goal_position_tol_m);
  EXPECT_LT(r.final_box_angle_error_deg, settings.goal_angle_tol_deg);
  // The hands did hold the box.
  EXPECT_GT(r.max_hand_force_n, 10.0);
  EXPECT_GT(r.max_hand_torque_nm, 0.0);
  // A sample and a simulated frame for every step between two frames of the motion.
  EXPECT_EQ(r.samples.size(), p.motion.frames.size() - 1);
  EXPECT_EQ(r.simulated.frames.size(), r.samples.size());
  EXPECT_EQ(r.simulated.joint_names, p.motion.joint_names);
  // The soles carried the robot's weight while it stood.
  EXPECT_NEAR(r.samples[50].sole_force_n, hrp2().totalMass() * 9.81, 30.0);
  EXPECT_TRUE(r.samples[50].has_zmp);
  EXPECT_GT(r.samples[50].zmp_margin_m, 0.0);

  const Json report = simulationReportJson(r, settings, "scene.json", "motion.json");
  EXPECT_EQ(report["format"], "pivot-simulation/1");
  EXPECT_EQ(report["ok"], true);
  EXPECT_EQ(report["samples"]["t"].size(), r.samples.size());
  EXPECT_NE(simulationLine(r).find("upright, box at its goal"), std::string::npos);
}

TEST(Simulation, ClosedLoopKeepsTheStanceOnItsPlan) {
  // The corridor's transfer: 64.5 s, 44 pivots and 40 steps.
  const Scene scene = loadScene(test::testData("corridor.json"));
  RegraspSettings planning;
  planning.seed = 1;
  RegraspPlanner planner(scene, planning);
  const Plan plan = runPlanning(planner, scene, planning).plan;
  const CollisionWorld world(scene);
  const MotionResult motion = generateMotion(scene, plan, hrp2(), world);
  ASSERT_TRUE(motion.ok) << motion.message;
  PhysicsSettings settings = physicsFor(scene);
  ASSERT_TRUE(settings.closed_loop);
  const SimulationResult closed = simulateMotion(hrp2(), scene, motion.motion, settings);
  settings.closed_loop = false;
  const SimulationResult open = simulateMotion(hrp2(), scene, motion.motion, settings);
  EXPECT_TRUE(closed.ok) << closed.failure;
  EXPECT_TRUE(open.ok) << open.failure;
  // Open loop the soles slip and turn with the pivots and the whole plan drifts with them
  // (2.0 cm and 1.2 degrees); closed loop each step puts its foot back.
  EXPECT_GT(open.max_stance_drift_m, 0.01);
  EXPECT_LT(closed.max_stance_drift_m, open.max_stance_drift_m / 3.0);
  EXPECT_LT(closed.max_stance_turn_deg, open.max_stance_turn_deg / 3.0);
  EXPECT_EQ(simulationReportJson(closed, physicsFor(scene), "s", "m")["settings"]["closed_loop"],
            true);
  EXPECT_EQ(simulationReportJson(open, settings, "s", "m")["settings"]["closed_loop"], false);
}

TEST(Simulation, WalkingAloneStandsOnlyWithTheBalanceStabilizer) {
  // The hand-made corridor plan: a transfer, the release at 33.5 s, then a walk alone (sideways
  // steps). Without the stabilizer the stiff robot rocks on its soles' edges from the release
  // on and falls walking at 42.9 s; with it, it walks on.
  const Scene scene = loadScene(test::testData("corridor.json"));
  const Plan plan = loadPlan(test::testData("corridor_plan.json"));
  const CollisionWorld world(scene);
  MotionResult made = generateMotion(scene, plan, hrp2(), world);
  ASSERT_TRUE(made.ok) << made.message;
  Motion walk = std::move(made.motion);
  while (walk.frames.size() > 2 && walk.frames.back().t > 50.0) walk.frames.pop_back();
  PhysicsSettings settings = physicsFor(scene);
  ASSERT_TRUE(settings.stabilize);
  const SimulationResult steady = simulateMotion(hrp2(), scene, walk, settings);
  settings.stabilize = false;
  const SimulationResult stiff = simulateMotion(hrp2(), scene, walk, settings);
  EXPECT_TRUE(steady.ok) << steady.failure;
  EXPECT_LT(steady.max_tilt_deg, 12.0);  // the plan itself tilts the waist 7.6 deg at the release
  EXPECT_FALSE(stiff.ok);
  EXPECT_NE(stiff.failure.find("fell"), std::string::npos) << stiff.failure;
  EXPECT_GT(stiff.failure_t, 33.5);  // after the release
  EXPECT_EQ(simulationReportJson(stiff, settings, "s", "m")["settings"]["stabilize"], false);
}

TEST(Simulation, TooHeavyABoxIsLost) {
  const ShortPush& p = shortPush();
  PhysicsSettings settings = physicsFor(p.scene);
  settings.box_mass_kg = 100.0;  // the motion balances 10 kg
  const SimulationResult r = simulateMotion(hrp2(), p.scene, p.motion, settings);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.failure_t, 0.0);
  EXPECT_LT(r.failure_t, r.duration_s);
  EXPECT_NE(r.failure.find("t = "), std::string::npos) << r.failure;
  EXPECT_TRUE(r.failure.find("the box is lost") != std::string::npos ||
              r.failure.find("fell") != std::string::npos)
      << r.failure;
  // The run stops at the failure.
  EXPECT_NEAR(r.samples.back().t, r.failure_t, 0.011);
  EXPECT_NE(simulationLine(r).find("FAILED: " + r.failure), std::string::npos);
}

TEST(Simulation, TooWeakAGripLosesTheBox) {
  const ShortPush& p = shortPush();
  PhysicsSettings settings = physicsFor(p.scene);
  settings.grasp_max_force_n = 5.0;
  settings.grasp_max_torque_nm = 1.0;
  const SimulationResult r = simulateMotion(hrp2(), p.scene, p.motion, settings);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.hand_saturated_fraction, 0.1);
  EXPECT_NE(r.failure.find("the box"), std::string::npos) << r.failure;
}

TEST(Simulation, SameInputGivesTheSameReplay) {
  const ShortPush& p = shortPush();
  Motion part = p.motion;
  part.frames.resize(600);  // the walk, the grasp and the first pivots
  const PhysicsSettings settings = physicsFor(p.scene);
  const SimulationResult a = simulateMotion(hrp2(), p.scene, part, settings);
  const SimulationResult b = simulateMotion(hrp2(), p.scene, part, settings);
  EXPECT_EQ(motionToText(a.simulated), motionToText(b.simulated));
  EXPECT_EQ(a.failure, b.failure);
}

TEST(Simulation, ProgressCanStopTheReplay) {
  const ShortPush& p = shortPush();
  int calls = 0;
  const SimulationResult r =
      simulateMotion(hrp2(), p.scene, p.motion, physicsFor(p.scene), [&](double fraction) {
        EXPECT_GE(fraction, 0.0);
        EXPECT_LE(fraction, 1.0);
        return ++calls < 3;  // stops at the third report
      });
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("stopped"), std::string::npos) << r.failure;
  EXPECT_EQ(r.samples.size(), 201u);  // reports every 100 frames: at 0, 100 and 200
  EXPECT_LT(r.simulated_s, r.duration_s);
}

TEST(Simulation, RefusesAMotionOfAnotherRobot) {
  const ShortPush& p = shortPush();
  Motion other = p.motion;
  other.joint_names.back() = "NOT_A_JOINT";
  EXPECT_THROW(simulateMotion(hrp2(), p.scene, other, physicsFor(p.scene)), InputError);
  Motion one = p.motion;
  one.frames.resize(1);
  EXPECT_THROW(simulateMotion(hrp2(), p.scene, one, physicsFor(p.scene)), InputError);
}

TEST(MujocoScene, DescribesRobotBoxFloorAndObstacles) {
  Scene scene = loadScene(test::testData("short_push.json"));
  BoxObstacle wall;
  wall.cx = 3.0;
  scene.obstacles.push_back({"wall", wall, Json::object()});
  MeshObstacle mesh;
  mesh.file = "column.obj";
  mesh.resolved = test::sourceFile("assets/meshes/column.obj");
  mesh.pose = {3.0, 1.0, 0.5};
  scene.obstacles.push_back({"column", mesh, Json::object()});
  // Two pieces in one file: a cube, and an L-shaped block that is not convex.
  const test::TempDir dir;
  std::ostringstream obj;
  const auto prism = [&](const std::vector<std::array<double, 2>>& outline, int first) {
    // A prism 1 m high over a counter-clockwise outline: bottom, top, sides as quads.
    for (const auto& p : outline) obj << "v " << p[0] << " " << p[1] << " 0\n";
    for (const auto& p : outline) obj << "v " << p[0] << " " << p[1] << " 1\n";
    const int n = static_cast<int>(outline.size());
    for (int k = 1; k + 1 < n; ++k)
      obj << "f " << first << " " << first + k + 1 << " " << first + k << "\n";
    for (int k = 1; k + 1 < n; ++k)
      obj << "f " << first + n << " " << first + n + k << " " << first + n + k + 1 << "\n";
    for (int k = 0; k < n; ++k) {
      const int a = first + k, b = first + (k + 1) % n;
      obj << "f " << a << " " << b << " " << b + n << " " << a + n << "\n";
    }
  };
  prism({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1);
  prism({{3, 0}, {5, 0}, {5, 1}, {4, 1}, {4, 2}, {3, 2}}, 9);
  const std::filesystem::path pieces = dir.write("pieces.obj", obj.str());
  MeshObstacle twoPieces;
  twoPieces.file = "pieces.obj";
  twoPieces.resolved = pieces;
  scene.obstacles.push_back({"pieces", twoPieces, Json::object()});
  const MujocoScene m = buildMujocoScene(hrp2(), scene, PhysicsSettings{});
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = m.mjcf.find(what); at != std::string::npos;
         at = m.mjcf.find(what, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count("<freejoint"), 2u);  // the robot's root and the box
  EXPECT_EQ(count("<motor "), static_cast<std::size_t>(hrp2().dof()));
  EXPECT_EQ(
      count("<inertial "), 1u + [] {
        std::size_t massive = 0;
        for (const RobotLink& link : hrp2().links()) massive += link.mass > 0;
        return massive;
      }());
  EXPECT_EQ(count("name=\"obstacle:wall\""), 1u);
  // The column and the cube as convex meshes; the L-shaped piece left out, and said.
  EXPECT_EQ(count("name=\"obstacle:column:0\" type=\"mesh\""), 1u);
  EXPECT_EQ(count("name=\"obstacle:pieces:0\" type=\"mesh\""), 1u);
  EXPECT_EQ(count("name=\"obstacle:pieces:1\""), 0u);
  ASSERT_EQ(m.left_out.size(), 1u);
  EXPECT_EQ(m.left_out[0].rfind("pieces piece 2: not convex", 0), 0u) << m.left_out[0];
}

}  // namespace
}  // namespace pivot
