// Whole-body motions of planned reference scenes. Every check of issue 6 is recomputed here from
// the frames alone (forward kinematics of the HRP-2 model, the scene's obstacles), not taken
// from the generator's report: hands on the box, feet in support still, joints within limits,
// the ZMP (cart-table, with the hands' forces on the box) inside the support polygon, box and feet
// clear of obstacles. Then the file format, determinism, the checker catching broken motions, and
// plans that cannot be executed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "motion/BoxHold.h"
#include "motion/MotionCheck.h"
#include "motion/MotionGenerator.h"
#include "motion/MotionJson.h"
#include "pipeline/PlanningRun.h"
#include "plan/MotionTime.h"
#include "plan/PlanJson.h"
#include "robot/Kinematics.h"
#include "robot/RobotBody.h"
#include "robot/SceneRobot.h"
#include "robot/Standing.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

const RobotModel& hrp2() {
  static const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  return model;
}

struct Generated {
  explicit Generated(Scene s) : scene(std::move(s)), model(loadSceneRobot(scene)) {}
  Scene scene;
  RobotModel model;  // the scene's robot
  Plan plan;
  MotionResult result;
};

// Plans a reference scene as the planner's tests do, then makes its motion (once per scene in
// a test program).
const Generated& generated(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Generated>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Generated>(loadScene(test::sourceFile("scenes/" + name + ".json")));
    RegraspSettings settings;
    settings.seed = 1;
    settings.time_limit_s = slot->scene.planner.time_limit_s;
    RegraspPlanner planner(slot->scene, settings);
    slot->plan = runPlanning(planner, slot->scene, settings).plan;
    const CollisionWorld world(slot->scene);
    slot->result = generateMotion(slot->scene, slot->plan, slot->model, world);
  }
  return *slot;
}

Pose2 floorPose(const Eigen::Isometry3d& t) {
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

struct Links {
  int soles[2], hands[2];
};
Links links(const RobotModel& m) {
  const RobotProfile& p = *m.profile();
  return {{p.soles[0], p.soles[1]}, {p.hands[0], p.hands[1]}};
}

bool supports(const MotionFrame& f, int foot) {
  return foot == 0 ? f.support != Support::Right : f.support != Support::Left;
}

void expectPivotsStepsGraspsAndReleases(const Generated& gen) {
  ASSERT_EQ(gen.plan.status, PlanStatus::Solved) << gen.plan.message;
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  ASSERT_GT(m.frames.size(), 1000u);
  EXPECT_EQ(m.joint_names, gen.model.jointNames());
  EXPECT_DOUBLE_EQ(m.dt, 0.01);
  for (std::size_t i = 0; i < m.frames.size(); ++i)
    ASSERT_NEAR(m.frames[i].t, static_cast<double>(i) * m.dt, 1e-9);
  std::map<MotionEventType, int> events;
  for (const MotionEvent& e : m.events) ++events[e.type];
  int transfers = 0;
  for (const PlanSegment& s : gen.plan.segments) transfers += s.type == PlanSegment::Type::Transfer;
  EXPECT_EQ(events[MotionEventType::Grasp], transfers);
  EXPECT_EQ(events[MotionEventType::Release], transfers);  // at each regrasp and at the goal
  EXPECT_EQ(events[MotionEventType::Pivot], m.summary.pivots);
  EXPECT_EQ(events[MotionEventType::Step], m.summary.steps);
  EXPECT_GT(m.summary.pivots, 100);
  EXPECT_GT(m.summary.steps, 100);
  EXPECT_DOUBLE_EQ(m.summary.duration_s, m.frames.back().t);
  EXPECT_LE(m.summary.max_hand_error_m, 0.01);
  EXPECT_GE(m.summary.min_zmp_margin_m, 0.01);
  EXPECT_EQ(m.summary.joint_limit_violations, 0);
  // Every phase of the format appears; the box ends at the goal (within the pivoting's 1 cm).
  std::map<MotionPhase, int> phases;
  for (const MotionFrame& f : m.frames) ++phases[f.phase];
  EXPECT_EQ(phases.size(), 5u);
  const Pose2 end = flatBoxPose(m.frames.back().object, gen.scene.object_sx, gen.scene.object_sy,
                                gen.scene.object_sz);
  EXPECT_LT(planarDistance(end, gen.scene.goal), 0.01);
  EXPECT_LT(angleDistance(end, gen.scene.goal), 0.0175);
}

void expectHandsOnTwoSideFaces(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const Links l = links(gen.model);
  const Eigen::Vector3d half(gen.scene.object_sx / 2, gen.scene.object_sy / 2,
                             gen.scene.object_sz / 2);
  std::vector<Eigen::Isometry3d> poses;
  std::array<Eigen::Vector3d, 2> contact, inward;
  bool was = false;
  int periods = 0;
  double worst = 0.0, worstPalm = 0.0;
  for (const MotionFrame& f : m.frames) {
    if (!f.grasp) {
      was = false;
      continue;
    }
    forwardKinematics(gen.model, f.base, f.q, poses);
    const Eigen::Isometry3d toBox = f.object.inverse();
    if (!was) {
      ++periods;
      for (int h = 0; h < 2; ++h) contact[h] = toBox * poses[l.hands[h]].translation();
      // On a vertical face (|x| or |y| at half the size), the two hands on opposite ones, and
      // between the box's bottom and top.
      const int axis = std::abs(std::abs(contact[0].x()) - half.x()) < 0.01 ? 0 : 1;
      for (int h = 0; h < 2; ++h) {
        EXPECT_NEAR(std::abs(contact[h][axis]), half[axis], 0.01) << "t = " << f.t;
        EXPECT_LT(std::abs(contact[h][1 - axis]), half[1 - axis]) << "t = " << f.t;
        EXPECT_LT(std::abs(contact[h].z()), half.z()) << "t = " << f.t;
      }
      EXPECT_LT(contact[0][axis] * contact[1][axis], 0.0) << "t = " << f.t;
      for (int h = 0; h < 2; ++h) {
        inward[h] = Eigen::Vector3d::Zero();
        inward[h][axis] = contact[h][axis] > 0.0 ? -1.0 : 1.0;  // into the box, box frame
      }
    }
    was = true;
    for (int h = 0; h < 2; ++h) {
      worst = std::max(worst, (f.object * contact[h] - poses[l.hands[h]].translation()).norm());
      // The palm faces into the box: its normal (-y left hand, +y right) near the face's.
      const Eigen::Vector3d normal =
          poses[l.hands[h]].linear() * Eigen::Vector3d(0.0, h == 0 ? -1.0 : 1.0, 0.0);
      const Eigen::Vector3d face = f.object.linear() * inward[h];
      worstPalm = std::max(worstPalm, std::acos(std::clamp(normal.dot(face), -1.0, 1.0)));
    }
  }
  int transfers = 0;
  for (const PlanSegment& s : gen.plan.segments) transfers += s.type == PlanSegment::Type::Transfer;
  EXPECT_EQ(periods, transfers);
  EXPECT_LE(worst, 0.01);
  EXPECT_LT(worstPalm, 0.5);  // the IK's 0.35 rad cone, and a little lag
}

void expectFeetStillOrLiftingFlat(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const Links l = links(gen.model);
  std::vector<Eigen::Isometry3d> poses;
  std::array<std::optional<Eigen::Isometry3d>, 2> anchor;
  std::array<double, 2> lift{0.0, 0.0};
  int swings = 0;
  double slip = 0.0, lowSwing = 1.0;
  for (const MotionFrame& f : m.frames) {
    forwardKinematics(gen.model, f.base, f.q, poses);
    for (int foot = 0; foot < 2; ++foot) {
      const Eigen::Isometry3d& sole = poses[l.soles[foot]];
      if (!supports(f, foot)) {
        if (anchor[foot]) ++swings;
        anchor[foot].reset();
        lift[foot] = std::max(lift[foot], sole.translation().z());
        continue;
      }
      if (!anchor[foot]) {
        if (lift[foot] > 0.0) lowSwing = std::min(lowSwing, lift[foot]);
        lift[foot] = 0.0;
        anchor[foot] = sole;
        // Standing: on the floor and flat.
        EXPECT_NEAR(sole.translation().z(), 0.0, 1e-6) << "t = " << f.t;
        EXPECT_NEAR(sole.linear()(2, 2), 1.0, 1e-9) << "t = " << f.t;
      }
      slip = std::max(slip, (sole.translation() - anchor[foot]->translation()).norm());
      slip = std::max(
          slip, Eigen::AngleAxisd(sole.linear() * anchor[foot]->linear().transpose()).angle());
    }
  }
  EXPECT_EQ(swings, m.summary.steps);
  EXPECT_LT(slip, 1e-6);
  EXPECT_GT(lowSwing, 0.035);  // every swing foot rose about its 4 cm
}

void expectJointsWithinLimitsAndSpeeds(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const RobotModel& model = gen.model;
  Eigen::VectorXd speed(model.dof());
  for (const RobotJoint& j : model.joints())
    if (j.qIndex >= 0) speed[j.qIndex] = j.velocity;
  int outside = 0, tooFast = 0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const Eigen::VectorXd& q = m.frames[i].q;
    for (int j = 0; j < model.dof(); ++j) {
      outside += q[j] < model.lowerLimits()[j] - 1e-9 || q[j] > model.upperLimits()[j] + 1e-9;
      if (i > 0) tooFast += std::abs(q[j] - m.frames[i - 1].q[j]) > speed[j] * m.dt * (1.0 + 1e-6);
    }
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(tooFast, 0);
}

void expectZmpInsideTheSupportPolygon(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const Links l = links(gen.model);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Vector3d> com;
  std::vector<Stance> stances;
  for (const MotionFrame& f : m.frames) {
    forwardKinematics(gen.model, f.base, f.q, poses);
    com.push_back(centerOfMass(gen.model, poses));
    EXPECT_LT((com.back() - f.com).norm(), 1e-9);
    stances.push_back({floorPose(poses[l.soles[0]]), floorPose(poses[l.soles[1]])});
  }
  // The cart-table ZMP of the CoM, moved while grasped by the forces that hold the box.
  std::vector<Eigen::Vector2d> zmp = cartTableZmp(com, m.dt);
  EXPECT_EQ(m.box_mass_kg, gen.scene.object_mass);
  const Eigen::Vector3d size(gen.scene.object_sx, gen.scene.object_sy, gen.scene.object_sz);
  int pressed = 0;
  for (std::size_t i = 0; i < zmp.size(); ++i) {
    const MotionFrame& f = m.frames[i];
    if (!f.grasp) continue;
    forwardKinematics(gen.model, f.base, f.q, poses);
    const std::array<Eigen::Vector3d, 2> hands = {poses[l.hands[0]].translation(),
                                                  poses[l.hands[1]].translation()};
    const Eigen::Vector3d force =
        holdingForce(f.object, size, m.box_mass_kg, (hands[0] + hands[1]) / 2.0);
    pressed += force.norm() > 1.0;
    zmp[i] = zmpWithHands(zmp[i], gen.model.totalMass(), hands, force);
  }
  EXPECT_GT(pressed, 1000);  // the hands hold the box tilted for most of the pivots
  FootstepSettings soles;    // the robot's sole rectangle
  soles.sole_length = gen.model.profile()->sole_length;
  soles.sole_width = gen.model.profile()->sole_width;
  double margin = 1.0;
  int single = 0;
  for (std::size_t i = 0; i < zmp.size(); ++i) {
    const MotionFrame& f = m.frames[i];
    single += f.support != Support::Double;
    const double here =
        polygonMargin(supportPolygon(stances[i], supports(f, 0), supports(f, 1), soles), zmp[i]);
    margin = std::min(margin, here);
    EXPECT_LT((f.zmp - zmp[i]).norm(), 1e-6);
  }
  EXPECT_GE(margin, 0.01);
  EXPECT_GT(single, 1000);  // the robot walks, it does not only stand
}

void expectBoxAndFeetClear(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const Links l = links(gen.model);
  const CollisionWorld world(gen.scene);
  const Assembly box = objectAssembly(gen.scene);
  const RobotProfile& robot = *gen.model.profile();
  const Assembly sole =
      makeAssembly({PrismPart{{0.0, 0.0, 0.0}, robot.sole_length, robot.sole_width, 0.12}});
  std::vector<Eigen::Isometry3d> poses;
  int boxHits = 0, footHits = 0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const MotionFrame& f = m.frames[i];
    const Pose2 flat =
        flatBoxPose(f.object, gen.scene.object_sx, gen.scene.object_sy, gen.scene.object_sz);
    boxHits += world.collides(box, flat);
    forwardKinematics(gen.model, f.base, f.q, poses);
    const PrismPart standing = objectPrismAt(gen.scene, flat);
    for (int foot = 0; foot < 2; ++foot)
      footHits += world.collides(sole, floorPose(poses[l.soles[foot]]), &standing);
    if (i > 0 && !f.grasp && !m.frames[i - 1].grasp) {
      ASSERT_TRUE(f.object.isApprox(m.frames[i - 1].object, 1e-12)) << "t = " << f.t;
    }
  }
  EXPECT_EQ(boxHits, 0);
  EXPECT_EQ(footHits, 0);
}

void expectLinksClearOfObstaclesTheBoxAndEachOther(const Generated& gen) {
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  const Motion& m = gen.result.motion;
  const CollisionWorld world(gen.scene);
  const RobotBody body = standingBody(gen.model);
  const Links l = links(gen.model);
  const std::vector<bool> holding = wristsOn(gen.model, body, {l.hands[0], l.hands[1]});
  Solid box;
  box.size = {gen.scene.object_sx, gen.scene.object_sy, gen.scene.object_sz};
  std::vector<Eigen::Isometry3d> poses;
  int obstacleContacts = 0, boxContacts = 0, selfContacts = 0;
  std::string first;
  for (std::size_t i = 0; i < m.frames.size(); i += 3) {
    const MotionFrame& f = m.frames[i];
    forwardKinematics(gen.model, f.base, f.q, poses);
    box.pose = f.object;
    for (const auto& [contact, count] :
         {std::pair{body.obstacleContact(world, poses), &obstacleContacts},
          {body.solidContact(box, "box", poses, holding), &boxContacts},
          {body.selfContact(poses), &selfContacts}}) {
      if (!contact) continue;
      ++*count;
      if (first.empty())
        first = "t = " + std::to_string(f.t) + ": " + contact->link + " - " + contact->other;
    }
  }
  EXPECT_EQ(obstacleContacts, 0) << first;
  EXPECT_EQ(boxContacts, 0) << first;
  EXPECT_EQ(selfContacts, 0) << first;
}

// One test per scene, as making a motion takes seconds and each test runs in its own process.
class PlannedMotion : public ::testing::TestWithParam<const char*> {};

TEST_P(PlannedMotion, PassesEveryCheckRecomputedFromItsFrames) {
  const Generated& gen = generated(GetParam());
  ASSERT_EQ(gen.plan.status, PlanStatus::Solved) << gen.plan.message;
  ASSERT_TRUE(gen.result.ok) << gen.result.message;
  using Check = void (*)(const Generated&);
  const std::pair<const char*, Check> checks[] = {
      {"pivots, steps, grasps, releases", expectPivotsStepsGraspsAndReleases},
      {"hands", expectHandsOnTwoSideFaces},
      {"feet", expectFeetStillOrLiftingFlat},
      {"joints", expectJointsWithinLimitsAndSpeeds},
      {"ZMP", expectZmpInsideTheSupportPolygon},
      {"collisions", expectBoxAndFeetClear},
      {"links", expectLinksClearOfObstaclesTheBoxAndEachOther}};
  for (const auto& [what, check] : checks) {
    SCOPED_TRACE(what);
    check(gen);
  }
  // The planner weighs plans by the time their motion takes. Its estimate is a fit to HRP-2's
  // motions (MotionTimeModel) and holds within 10 % for it; the TALOS-like robot's motion of
  // talos_one_passage runs 14 % longer (334 s against 292).
  const double duration = gen.result.motion.frames.back().t;
  const bool hrp2Model = gen.model.profile()->name.rfind("HRP-2", 0) == 0;
  EXPECT_NEAR(planMotionSeconds(gen.plan), duration, (hrp2Model ? 0.10 : 0.15) * duration);
}

INSTANTIATE_TEST_SUITE_P(Seed1, PlannedMotion,
                         ::testing::Values("open_room", "one_passage", "two_passages",
                                           "talos_open_room", "talos_one_passage"));

// The corridor of hand-made plans: a transfer, a walk round the box, a transfer.
struct Corridor {
  Scene scene = loadScene(test::testData("corridor.json"));
  Plan plan = loadPlan(test::testData("corridor_plan.json"));
};

TEST(Motion, SameInputGivesTheSameMotion) {
  const Corridor c;
  const CollisionWorld world(c.scene);
  MotionResult a = generateMotion(c.scene, c.plan, hrp2(), world);
  MotionResult b = generateMotion(c.scene, c.plan, hrp2(), world);
  ASSERT_TRUE(a.ok) << a.message;
  a.motion.summary.generation_time_s = b.motion.summary.generation_time_s = 0.0;
  EXPECT_EQ(motionToText(a.motion), motionToText(b.motion));
}

TEST(Motion, ProgressReportsItsShareAndStopsWhenTold) {
  const Corridor c;
  const CollisionWorld world(c.scene);
  // Told to stop at once: no frames made, and it says it stopped (not that the plan failed).
  std::vector<double> told;
  const MotionResult stopped = generateMotion(c.scene, c.plan, hrp2(), world, {}, [&](double done) {
    told.push_back(done);
    return false;
  });
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.ok);
  EXPECT_EQ(told.size(), 1u);
  // Told to go on: the shares rise from 0 towards 1, and the motion is the one made without.
  told.clear();
  MotionResult full = generateMotion(c.scene, c.plan, hrp2(), world, {}, [&](double done) {
    told.push_back(done);
    return true;
  });
  ASSERT_TRUE(full.ok) << full.message;
  EXPECT_FALSE(full.stopped);
  ASSERT_GT(told.size(), 10u);
  EXPECT_TRUE(std::is_sorted(told.begin(), told.end()));
  EXPECT_GE(told.front(), 0.0);
  EXPECT_LE(told.back(), 1.0);
  EXPECT_GT(told.back(), 0.9);
  MotionResult plain = generateMotion(c.scene, c.plan, hrp2(), world);
  full.motion.summary.generation_time_s = plain.motion.summary.generation_time_s = 0.0;
  EXPECT_EQ(motionToText(full.motion), motionToText(plain.motion));
}

TEST(Motion, FileKeepsTheMotionAndItsChecks) {
  const Corridor c;
  const CollisionWorld world(c.scene);
  const MotionResult r = generateMotion(c.scene, c.plan, hrp2(), world);
  ASSERT_TRUE(r.ok) << r.message;
  const test::TempDir dir;
  const auto file = dir.path() / "m.json";
  saveMotion(r.motion, file);
  const Motion back = loadMotion(file);
  ASSERT_EQ(back.frames.size(), r.motion.frames.size());
  EXPECT_EQ(back.joint_names, r.motion.joint_names);
  EXPECT_EQ(back.events.size(), r.motion.events.size());
  EXPECT_EQ(back.summary.pivots, r.motion.summary.pivots);
  for (std::size_t i = 0; i < back.frames.size(); i += 97) {
    const MotionFrame &x = back.frames[i], &y = r.motion.frames[i];
    EXPECT_NEAR((x.q - y.q).cwiseAbs().maxCoeff(), 0.0, 1e-6);
    EXPECT_TRUE(x.base.isApprox(y.base, 1e-5));
    EXPECT_TRUE(x.object.isApprox(y.object, 1e-5));
    EXPECT_NEAR((x.com - y.com).norm(), 0.0, 1e-9);
    EXPECT_EQ(x.support, y.support);
    EXPECT_EQ(x.grasp, y.grasp);
    EXPECT_EQ(x.phase, y.phase);
  }
  // What was read passes the checks as well.
  const MotionCheckReport checks = checkMotion(c.scene, world, hrp2(), back);
  EXPECT_TRUE(checks.ok) << checks.message;
  EXPECT_NEAR(checks.max_hand_error_m, r.checks.max_hand_error_m, 1e-5);
  EXPECT_EQ(back.summary.link_box_contact_frames, r.checks.box_contacts.frames);
  EXPECT_EQ(checks.box_contacts.frames, r.checks.box_contacts.frames);
  EXPECT_EQ(checks.self_contacts.frames, r.checks.self_contacts.frames);
}

TEST(Motion, LoaderRefusesUnknownFormatsAndNamesWhereAFileIsWrong) {
  const test::TempDir dir;
  const auto wrong = [&](const std::string& text) {
    try {
      loadMotion(dir.write("m.json", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir.path() / "m.json").string();
  EXPECT_EQ(wrong(R"({"format": "pivot-motion/2"})"),
            file + ": format: unknown format \"pivot-motion/2\", expected \"pivot-motion/1\"");
  EXPECT_EQ(wrong(R"({"robot": "r.urdf"})"),
            file + ": (top level): missing \"format\": expected \"pivot-motion/1\"");
  const std::string head =
      R"({"format": "pivot-motion/1", "robot": "r.urdf", "dt": 0.01, "links": {"left_sole": "a",
      "right_sole": "b", "left_hand": "c", "right_hand": "d"}, "joint_names": ["j0", "j1"],
      "frames": [)";
  const std::string frame =
      R"({"t": 0, "base": [0, 0, 0.6, 1, 0, 0, 0], "q": [0, 0], "object": [1, 0, 0.35, 1, 0, 0, 0],
      "com": [0, 0, 0.74], "zmp": [0, 0], "support": "double", "grasp": false, "phase": "walk"})";
  const std::string tail = R"(], "events": [], "summary": {"duration_s": 0, "pivots": 0,
      "steps": 0, "max_hand_error_m": 0, "min_zmp_margin_m": 0.05, "joint_limit_violations": 0,
      "generation_time_s": 0}})";
  EXPECT_EQ(wrong(head + frame + tail), "no error");
  std::string badQ = frame;
  badQ.replace(badQ.find("[0, 0]"), 6, "[0]");
  EXPECT_EQ(wrong(head + badQ + tail),
            file + ": frames[0].q: expected an array of 2 numbers, got 1 elements");
  std::string badSupport = frame;
  badSupport.replace(badSupport.find("\"double\""), 8, "\"both\"");
  EXPECT_EQ(wrong(head + badSupport + tail),
            file + ": frames[0].support: expected \"double\", \"left\" or \"right\", got \"both\"");
  std::string badQuaternion = frame;
  badQuaternion.replace(badQuaternion.find("0.6, 1,"), 7, "0.6, 2,");
  EXPECT_NE(wrong(head + badQuaternion + tail).find("frames[0].base: the quaternion"),
            std::string::npos);
  EXPECT_EQ(wrong(head + frame + ", " + frame + tail),
            file + ": frames[1].t: times must increase, got 0 after 0.000000");
}

TEST(Motion, CheckerCatchesHandsOffTheBoxSlippingFeetAndJointsPastTheirLimits) {
  const Corridor c;
  const CollisionWorld world(c.scene);
  const MotionResult r = generateMotion(c.scene, c.plan, hrp2(), world);
  ASSERT_TRUE(r.ok) << r.message;
  const RobotModel& model = hrp2();
  auto first = [&](auto pred) {
    for (std::size_t i = 0; i < r.motion.frames.size(); ++i)
      if (pred(r.motion.frames[i])) return i;
    return r.motion.frames.size();
  };
  // The stored CoM follows a changed configuration, so that only the intended check fails.
  auto refresh = [&](Motion& m, std::size_t i) {
    const MotionFrame& f = m.frames[i];
    m.frames[i].com = centerOfMass(model, forwardKinematics(model, f.base, f.q));
  };
  const int elbow = model.joints()[model.jointIndex("LARM_JOINT3")].qIndex;
  const int knee = model.joints()[model.jointIndex("RLEG_JOINT3")].qIndex;
  {
    Motion m = r.motion;
    const std::size_t i = first([](const MotionFrame& f) { return f.grasp; }) + 50;
    m.frames[i].q[elbow] -= 0.2;  // the left forearm swings off the box
    refresh(m, i);
    const MotionCheckReport report = checkMotion(c.scene, world, model, m);
    EXPECT_FALSE(report.ok);
    EXPECT_NE(report.message.find("the left hand is"), std::string::npos) << report.message;
  }
  {
    Motion m = r.motion;
    const std::size_t i = first([](const MotionFrame& f) { return f.support == Support::Left; });
    m.frames[i - 1].q[knee] += 0.05;  // the right foot moves while it still supports
    refresh(m, i - 1);
    const MotionCheckReport report = checkMotion(c.scene, world, model, m);
    EXPECT_FALSE(report.ok);
    EXPECT_NE(report.message.find("right support foot"), std::string::npos) << report.message;
  }
  {
    Motion m = r.motion;
    m.frames[10].q[elbow] = model.upperLimits()[elbow] + 0.1;
    refresh(m, 10);
    const MotionCheckReport report = checkMotion(c.scene, world, model, m);
    EXPECT_EQ(report.joint_limit_violations, 1);
    EXPECT_NE(report.message.find("LARM_JOINT3"), std::string::npos) << report.message;
  }
  {
    Motion m = r.motion;
    // A CoM that jumps 2 cm for one frame: its cart-table ZMP leaves the feet.
    for (std::size_t i = 0; i < m.frames.size(); ++i) m.frames[i].com.y() += i == 500 ? 0.02 : 0;
    const MotionCheckReport report = checkMotion(c.scene, world, model, m);
    EXPECT_FALSE(report.ok);
    EXPECT_LT(report.min_zmp_margin_m, 0.0);
  }
}

TEST(Motion, CheckerCountsLinksTouchingAnObstacleAndCanRefuseThem) {
  Corridor c;
  const MotionResult r = generateMotion(c.scene, c.plan, hrp2(), CollisionWorld(c.scene));
  ASSERT_TRUE(r.ok) << r.message;
  const RobotModel& model = hrp2();
  const MotionCheckReport before = checkMotion(c.scene, CollisionWorld(c.scene), model, r.motion);
  ASSERT_TRUE(before.ok) << before.message;
  // A thin post where the left shoulder is at some frame: the frame whose shoulder is farthest
  // from every sole (half diagonal 0.14 m) and every box centre (0.35 m) of the motion, so only
  // the arm touches it.
  std::vector<Eigen::Vector2d> soles, boxes;
  for (std::size_t i = 0; i < r.motion.frames.size(); i += 5) {
    const MotionFrame& f = r.motion.frames[i];
    const auto poses = forwardKinematics(model, f.base, f.q);
    for (const char* sole : {"left_sole", "right_sole"})
      soles.push_back(
          poses[static_cast<std::size_t>(model.linkIndex(sole))].translation().head<2>());
    boxes.push_back(f.object.translation().head<2>());
  }
  const auto nearest = [](const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& at) {
    double d = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& p : points) d = std::min(d, (at - p).norm());
    return d;
  };
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
  std::size_t postFrame = 0;
  double clearest = -1.0;
  for (std::size_t i = 0; i < r.motion.frames.size(); i += 50) {
    const MotionFrame& f = r.motion.frames[i];
    const Eigen::Vector3d at =
        forwardKinematics(model, f.base,
                          f.q)[static_cast<std::size_t>(model.linkIndex("LARM_LINK1"))]
            .translation();
    const double clear =
        std::min(nearest(soles, at.head<2>()) - 0.16, nearest(boxes, at.head<2>()) - 0.37);
    if (clear > clearest) {
      clearest = clear;
      shoulder = at;
      postFrame = i;
    }
  }
  ASSERT_GT(clearest, 0.0);
  Obstacle post;
  post.name = "post";
  post.shape = BoxObstacle{shoulder.x(), shoulder.y(), 0.02, 0.02, 0.0, 2.0};
  c.scene.obstacles.push_back(post);
  const CollisionWorld world(c.scene);
  MotionCheckSettings measured;
  measured.link_contacts_fail = false;
  const MotionCheckReport counted = checkMotion(c.scene, world, model, r.motion, measured);
  EXPECT_TRUE(counted.ok) << counted.message;
  EXPECT_EQ(before.obstacle_contacts.frames, 0);
  EXPECT_GT(counted.obstacle_contacts.frames, before.obstacle_contacts.frames);
  EXPECT_NE(counted.obstacle_contacts.first.find("touches post"), std::string::npos)
      << counted.obstacle_contacts.first;
  // A viewer marks the shoulder at that frame, and nothing there without the post.
  const auto arm = static_cast<std::size_t>(model.linkIndex("LARM_LINK1"));
  const MotionFrame& at = r.motion.frames[postFrame];
  EXPECT_TRUE(linksInContact(c.scene, world, model, r.motion, at)[arm]);
  Scene without = c.scene;
  without.obstacles.pop_back();
  EXPECT_FALSE(linksInContact(without, CollisionWorld(without), model, r.motion, at)[arm]);
  // By default such a motion is refused.
  const MotionCheckReport refused = checkMotion(c.scene, world, model, r.motion);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("touches"), std::string::npos) << refused.message;
}

TEST(Motion, PlanWhoseBoxWouldCollideFailsNamingTheSegment) {
  Corridor c;
  // A crate on the first transfer's path: the box cannot be pivoted past it.
  Obstacle crate;
  crate.name = "crate";
  crate.shape = BoxObstacle{2.7, 2.0, 0.2, 0.2, 0.0, 0.5};
  c.scene.obstacles.push_back(crate);
  const CollisionWorld world(c.scene);
  const MotionResult r = generateMotion(c.scene, c.plan, hrp2(), world);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_segment, 0);
  EXPECT_EQ(r.message.rfind("segment 0 (transfer): sample ", 0), 0u) << r.message;
  EXPECT_TRUE(r.motion.frames.empty());
}

TEST(Motion, UnsolvedPlanIsRefused) {
  Corridor c;
  c.plan.status = PlanStatus::Timeout;
  const CollisionWorld world(c.scene);
  const MotionResult r = generateMotion(c.scene, c.plan, hrp2(), world);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "plan: the plan is not solved (timeout)");
}

TEST(Motion, FlatBoxPoseUndoesTheTilt) {
  Scene scene;
  scene.grasps = faceGrasps(scene.object_sx, scene.object_sy, scene.robot);
  const Pose2 edge{1.0, 2.0, 0.7};
  const Pose2 objectInEdge{0.25, 0.0, 0.0};
  for (double tilt : {0.0, 0.05, 0.1}) {
    const Pose2 flat =
        flatBoxPose(boxPoseTilted(edge, objectInEdge, 0.0, 0.7, tilt), 0.5, 0.5, 0.7);
    const Pose2 expected = compose(edge, objectInEdge);
    EXPECT_NEAR(planarDistance(flat, expected), 0.0, 1e-12) << tilt;
    EXPECT_NEAR(angleDistance(flat, expected), 0.0, 1e-12) << tilt;
  }
}

TEST(Motion, ContactPointsAreOnTheSideFacesNextToTheGraspedOne) {
  Scene scene;
  scene.grasps = faceGrasps(scene.object_sx, scene.object_sy, scene.robot);
  PlanSegment seg;
  seg.grasp = 2;  // the -x face: the side faces are +-y
  seg.samples.push_back({{1.0, 1.0, 0.0},
                         robotPoseForGrasp(scene, {1.0, 1.0, 0.0}, 2),
                         edgePoseForGrasp(scene, {1.0, 1.0, 0.0}, 2)});
  const PivotingSequence seq = planPivoting(scene, seg, [](const Pose2&) { return true; });
  ASSERT_TRUE(seq.ok) << seq.message;
  const MotionSettings settings;
  RobotProfile robot;
  robot.contact_height = 0.6;
  const HandContacts c = handContacts(seq, settings, robot);
  EXPECT_NEAR(c.points[0].y(), 0.25, 1e-12);   // left hand on the +y face
  EXPECT_NEAR(c.points[1].y(), -0.25, 1e-12);  // right hand on the -y face
  for (int h = 0; h < 2; ++h) {
    EXPECT_NEAR(c.points[h].x(), -0.25 + settings.contact_inset, 1e-12);
    EXPECT_NEAR(c.points[h].z(), robot.contact_height - 0.35, 1e-12);
    EXPECT_NEAR(c.normals[h].y(), h == 0 ? -1.0 : 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace pivot
