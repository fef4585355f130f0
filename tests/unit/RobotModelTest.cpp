// The robot model read from URDF, the HRP-2-like model's figures, and the kinematics' Jacobians
// against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "TestFiles.h"
#include "geometry/Random.h"
#include "motion/FootstepPlanner.h"
#include "robot/Kinematics.h"
#include "robot/RobotModel.h"
#include "robot/Standing.h"
#include "scene/JsonReader.h"

namespace pivot {
namespace {

using test::sourceFile;
using test::TempDir;

constexpr double kDeg = std::numbers::pi / 180.0;

RobotModel testArm() {
  return RobotModel::load(sourceFile("assets/robots/test_arm.urdf"));
}
RobotModel hrp2() {
  return RobotModel::load(sourceFile("assets/hrp2/hrp2.urdf"));
}
RobotModel talosLike() {
  return RobotModel::load(sourceFile("assets/talos_like/talos_like.urdf"));
}

// The InputError message `load` throws for this URDF text, or "" when it loads.
std::string loadError(const TempDir& dir, const std::string& name, const std::string& xml) {
  try {
    RobotModel::load(dir.write(name, xml));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A random configuration within the limits ([-pi, pi] for continuous joints).
Eigen::VectorXd randomConfiguration(const RobotModel& model, Rng& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = std::max(model.lowerLimits()[i], -std::numbers::pi);
    const double hi = std::min(model.upperLimits()[i], std::numbers::pi);
    q[i] = rng.uniform(lo, hi);
  }
  return q;
}

Eigen::Isometry3d randomBase(Rng& rng) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0, 1));
  const Eigen::Vector3d axis =
      Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
  base.linear() = Eigen::AngleAxisd(rng.angle(), axis).toRotationMatrix();
  return base;
}

// Rotation vector w with exp(w) = a * b^T.
Eigen::Vector3d rotationBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd d(a * b.transpose());
  return d.angle() * d.axis();
}

// Half the vertical extent of a primitive shape at `pose` (the shape's own pose in the world).
double halfHeight(const RobotVisual& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  switch (shape.shape) {
    case RobotVisual::Shape::Box:
      return 0.5 * (std::abs(r(2, 0)) * shape.size.x() + std::abs(r(2, 1)) * shape.size.y() +
                    std::abs(r(2, 2)) * shape.size.z());
    case RobotVisual::Shape::Cylinder: {
      const double axisZ = std::abs(r(2, 2));
      return 0.5 * shape.size.y() * axisZ +
             shape.size.x() * std::sqrt(std::max(0.0, 1.0 - axisZ * axisZ));
    }
    case RobotVisual::Shape::Sphere:
      return shape.size.x();
    case RobotVisual::Shape::Mesh:
      break;
  }
  ADD_FAILURE() << "a mesh in the HRP-2 model";
  return 0.0;
}

double highestPoint(const RobotVisual& shape, const Eigen::Isometry3d& linkPose) {
  const Eigen::Isometry3d pose = linkPose * shape.origin;
  return pose.translation().z() + halfHeight(shape, pose);
}

double lowestPoint(const RobotVisual& shape, const Eigen::Isometry3d& linkPose) {
  const Eigen::Isometry3d pose = linkPose * shape.origin;
  return pose.translation().z() - halfHeight(shape, pose);
}

TEST(RobotModel, LoadsTheTestArm) {
  const RobotModel arm = testArm();
  ASSERT_EQ(arm.links().size(), 5u);
  EXPECT_EQ(arm.rootLink().name, "base");
  EXPECT_EQ(arm.linkIndex("base"), 0);
  EXPECT_EQ(arm.linkIndex("tool"), 4);
  EXPECT_EQ(arm.linkIndex("elsewhere"), -1);
  ASSERT_EQ(arm.joints().size(), 4u);
  EXPECT_EQ(arm.dof(), 3);
  EXPECT_EQ(arm.jointNames(), (std::vector<std::string>{"shoulder", "slide", "wrist"}));

  const RobotJoint& shoulder = arm.joints()[arm.jointIndex("shoulder")];
  EXPECT_EQ(shoulder.type, RobotJoint::Type::Revolute);
  EXPECT_EQ(shoulder.qIndex, 0);
  EXPECT_EQ(arm.links()[shoulder.parentLink].name, "base");
  EXPECT_EQ(arm.links()[shoulder.childLink].name, "upper");
  EXPECT_TRUE(shoulder.origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_TRUE(shoulder.origin.linear().isApprox(
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_DOUBLE_EQ(shoulder.velocity, 2.0);
  EXPECT_DOUBLE_EQ(shoulder.effort, 30.0);
  const RobotJoint& slide = arm.joints()[arm.jointIndex("slide")];
  EXPECT_EQ(slide.type, RobotJoint::Type::Prismatic);
  const RobotJoint& wrist = arm.joints()[arm.jointIndex("wrist")];
  EXPECT_EQ(wrist.type, RobotJoint::Type::Continuous);
  EXPECT_TRUE(wrist.axis.isApprox(Eigen::Vector3d(0, 0.6, 0.8)));
  const RobotJoint& mount = arm.joints()[arm.jointIndex("tool_mount")];
  EXPECT_EQ(mount.type, RobotJoint::Type::Fixed);
  EXPECT_EQ(mount.qIndex, -1);

  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(arm.lowerLimits(), Eigen::Vector3d(-2.0, 0.0, -inf));
  EXPECT_EQ(arm.upperLimits(), Eigen::Vector3d(2.0, 0.2, inf));
  EXPECT_NEAR(arm.totalMass(), 2.0 + 1.5 + 0.8 + 0.3, 1e-12);
}

TEST(RobotModel, ReadsShapesMaterialsAndInertials) {
  const RobotModel arm = testArm();
  const auto& links = arm.links();
  const RobotLink& base = links[arm.linkIndex("base")];
  ASSERT_EQ(base.visuals.size(), 1u);
  EXPECT_EQ(base.visuals[0].shape, RobotVisual::Shape::Box);
  EXPECT_EQ(base.visuals[0].size, Eigen::Vector3d(0.2, 0.2, 0.1));
  EXPECT_EQ(base.collisions.size(), 1u);

  // Two visuals with named materials: urdfdom resolves only the first one itself.
  const RobotLink& upper = links[arm.linkIndex("upper")];
  ASSERT_EQ(upper.visuals.size(), 2u);
  EXPECT_EQ(upper.visuals[0].shape, RobotVisual::Shape::Cylinder);
  EXPECT_EQ(upper.visuals[0].size, Eigen::Vector3d(0.04, 0.3, 0.0));
  EXPECT_EQ(upper.visuals[0].rgba, (std::array<float, 4>{1.0f, 0.5f, 0.0f, 1.0f}));
  EXPECT_EQ(upper.visuals[1].rgba, (std::array<float, 4>{0.6f, 0.62f, 0.65f, 1.0f}));
  EXPECT_TRUE(upper.visuals[1].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.3)));
  // The inertial frame is turned 0.2 rad about x: the tensor comes back in the link's axes.
  Eigen::Matrix3d inInertialFrame;
  inInertialFrame << 0.012, 0.001, 0, 0.001, 0.011, 0, 0, 0, 0.004;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(upper.inertia.isApprox(turn * inInertialFrame * turn.transpose(), 1e-12));
  EXPECT_NEAR(upper.inertia(1, 2), upper.inertia(2, 1), 1e-15);
  EXPECT_GT(std::abs(upper.inertia(1, 2)), 1e-4);
  EXPECT_EQ(upper.com, Eigen::Vector3d(0, 0, 0.15));
  EXPECT_DOUBLE_EQ(upper.mass, 1.5);

  const RobotLink& slider = links[arm.linkIndex("slider")];
  EXPECT_EQ(slider.visuals[0].rgba, (std::array<float, 4>{0.5f, 0.9f, 0.2f, 1.0f}));
  const RobotLink& hand = links[arm.linkIndex("hand")];
  EXPECT_EQ(hand.visuals[0].shape, RobotVisual::Shape::Sphere);
  EXPECT_DOUBLE_EQ(hand.visuals[0].size.x(), 0.04);
  EXPECT_EQ(hand.visuals[0].rgba, RobotVisual{}.rgba);  // no material: the default grey
  EXPECT_TRUE(hand.collisions.empty());

  const RobotLink& tool = links[arm.linkIndex("tool")];
  EXPECT_EQ(tool.mass, 0.0);  // no inertial
  ASSERT_EQ(tool.visuals.size(), 1u);
  EXPECT_EQ(tool.visuals[0].shape, RobotVisual::Shape::Mesh);
  EXPECT_TRUE(std::filesystem::equivalent(tool.visuals[0].mesh,
                                          sourceFile("assets/robots/test_arm_tool.obj")));
  EXPECT_EQ(tool.visuals[0].scale, Eigen::Vector3d(1, 1, 2));
}

TEST(RobotModel, StoresParentsBeforeChildren) {
  for (const RobotModel& model : {testArm(), hrp2()}) {
    EXPECT_EQ(model.rootLink().parentJoint, -1);
    int nextQ = 0;
    for (std::size_t j = 0; j < model.joints().size(); ++j) {
      const RobotJoint& joint = model.joints()[j];
      EXPECT_LT(joint.parentLink, joint.childLink) << joint.name;
      EXPECT_EQ(model.links()[joint.childLink].parentJoint, static_cast<int>(j)) << joint.name;
      if (joint.parentLink > 0) {  // the joint before the parent link comes first
        EXPECT_LT(model.links()[joint.parentLink].parentJoint, static_cast<int>(j));
      }
      if (joint.type != RobotJoint::Type::Fixed) {
        EXPECT_EQ(joint.qIndex, nextQ++);
      }
    }
    EXPECT_EQ(nextQ, model.dof());
  }
}

TEST(RobotModel, ErrorsNameTheFile) {
  const TempDir dir;
  const auto missing = dir.path() / "absent.urdf";
  try {
    RobotModel::load(missing);
    ADD_FAILURE() << "a missing file loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": no such file");
  }

  const std::string broken = "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n";
  const std::string brokenError = loadError(dir, "broken.urdf", broken);
  EXPECT_EQ(brokenError.rfind((dir.path() / "broken.urdf").string() + ":", 0), 0u) << brokenError;
  EXPECT_NE(brokenError.find("malformed XML"), std::string::npos) << brokenError;

  const std::string meshless =
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><mesh filename=\"absent.obj\"/>"
      "</geometry></visual></link></robot>";
  const std::string meshError = loadError(dir, "meshless.urdf", meshless);
  EXPECT_EQ(
      meshError.rfind((dir.path() / "meshless.urdf").string() + ": link 'a': mesh 'absent.obj'", 0),
      0u)
      << meshError;
  EXPECT_NE(meshError.find("no such file"), std::string::npos) << meshError;

  const std::string floating =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"free\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "</robot>";
  EXPECT_EQ(loadError(dir, "floating.urdf", floating),
            (dir.path() / "floating.urdf").string() +
                ": joint 'free': floating joints are not supported inside the tree (the root is "
                "the floating base); expected revolute, continuous, prismatic or fixed");

  const std::string notRobot = "<model name=\"r\"/>";
  EXPECT_EQ(
      loadError(dir, "model.urdf", notRobot),
      (dir.path() / "model.urdf").string() + ": not a URDF: the root element must be <robot>");

  const std::string noParent =
      "<robot name=\"r\"><link name=\"a\"/>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"nowhere\"/></joint>"
      "</robot>";
  const std::string invalid = loadError(dir, "invalid.urdf", noParent);
  EXPECT_EQ(invalid.rfind((dir.path() / "invalid.urdf").string() + ": not a valid URDF", 0), 0u)
      << invalid;

  // A file that is fine loads, so the errors above come from what each file got wrong.
  const std::string fine = "<robot name=\"r\"><link name=\"a\"/></robot>";
  EXPECT_EQ(loadError(dir, "fine.urdf", fine), "");
}

TEST(Hrp2, HasThirtyJointsInHrp2Order) {
  const RobotModel robot = hrp2();
  EXPECT_EQ(robot.rootLink().name, "waist");
  EXPECT_EQ(robot.dof(), 30);
  std::vector<std::string> order;
  for (const auto& [prefix, count] : {std::pair<const char*, int>{"RLEG", 6},
                                      {"LLEG", 6},
                                      {"CHEST", 2},
                                      {"HEAD", 2},
                                      {"RARM", 7},
                                      {"LARM", 7}})
    for (int i = 0; i < count; ++i)
      order.push_back(prefix + std::string("_JOINT") + std::to_string(i));
  EXPECT_EQ(robot.jointNames(), order);
  for (const char* frame : {"left_sole", "right_sole", "left_hand", "right_hand"})
    EXPECT_GE(robot.linkIndex(frame), 0) << frame;
  for (const RobotJoint& joint : robot.joints()) {
    if (joint.qIndex < 0) continue;
    EXPECT_EQ(joint.type, RobotJoint::Type::Revolute) << joint.name;
    EXPECT_LT(joint.lower, joint.upper) << joint.name;
    EXPECT_GT(joint.velocity, 0.0) << joint.name;
    EXPECT_GT(joint.effort, 0.0) << joint.name;
  }
  const auto limitsOf = [&](const std::string& name) {
    const RobotJoint& joint = robot.joints()[robot.jointIndex(name)];
    return std::pair{joint.lower / kDeg, joint.upper / kDeg};
  };
  for (const std::string leg : {"RLEG", "LLEG"}) {
    EXPECT_NEAR(limitsOf(leg + "_JOINT3").first, 0.0, 1e-4);
    EXPECT_NEAR(limitsOf(leg + "_JOINT3").second, 150.0, 1e-4);
  }
  // Pitch joints turn about +y, rolls about +x, yaws about +z.
  const auto axisOf = [&](const std::string& name) {
    return robot.joints()[robot.jointIndex(name)].axis;
  };
  for (const std::string side : {"R", "L"}) {
    EXPECT_EQ(axisOf(side + "LEG_JOINT0"), Eigen::Vector3d::UnitZ());
    EXPECT_EQ(axisOf(side + "LEG_JOINT1"), Eigen::Vector3d::UnitX());
    for (const char* pitch :
         {"LEG_JOINT2", "LEG_JOINT3", "LEG_JOINT4", "ARM_JOINT0", "ARM_JOINT3", "ARM_JOINT5"})
      EXPECT_EQ(axisOf(side + pitch), Eigen::Vector3d::UnitY()) << side + pitch;
    EXPECT_EQ(axisOf(side + "LEG_JOINT5"), Eigen::Vector3d::UnitX());
    EXPECT_EQ(axisOf(side + "ARM_JOINT1"), Eigen::Vector3d::UnitX());
    EXPECT_EQ(axisOf(side + "ARM_JOINT2"), Eigen::Vector3d::UnitZ());
  }
}

TEST(Hrp2, MassAndInertiasArePlausible) {
  const RobotModel robot = hrp2();
  EXPECT_NEAR(robot.totalMass(), 58.0, 0.01);
  int massive = 0;
  for (const RobotLink& link : robot.links()) {
    if (link.mass == 0.0) {
      EXPECT_TRUE(link.name.find("_sole") != std::string::npos ||
                  link.name.find("_hand") != std::string::npos)
          << link.name << " has no mass";
      continue;
    }
    ++massive;
    EXPECT_GT(link.mass, 0.0) << link.name;
    EXPECT_TRUE(link.inertia.isApprox(link.inertia.transpose())) << link.name;
    const Eigen::Vector3d moments =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.inertia).eigenvalues();
    EXPECT_GT(moments.minCoeff(), 0.0) << link.name;
    // Principal moments of a real body: each at most the sum of the other two.
    EXPECT_LE(moments[2], moments[0] + moments[1] + 1e-12) << link.name;
  }
  EXPECT_EQ(massive, 31);  // every link but the four frames
}

TEST(Hrp2, HalfSittingFigures) {
  const RobotModel robot = hrp2();
  const Eigen::VectorXd q = standingPose(robot);
  EXPECT_TRUE((q.array() >= robot.lowerLimits().array()).all());
  EXPECT_TRUE((q.array() <= robot.upperLimits().array()).all());
  EXPECT_NEAR(q[robot.joints()[robot.jointIndex("RLEG_JOINT3")].qIndex], 50 * kDeg, 1e-12);
  EXPECT_NEAR(q[robot.joints()[robot.jointIndex("LARM_JOINT1")].qIndex], 10 * kDeg, 1e-12);
  EXPECT_NEAR(q[robot.joints()[robot.jointIndex("RARM_JOINT1")].qIndex], -10 * kDeg, 1e-12);

  const auto poses = forwardKinematics(robot, Eigen::Isometry3d::Identity(), q);
  const auto& left = poses[robot.linkIndex("left_sole")];
  const auto& right = poses[robot.linkIndex("right_sole")];
  EXPECT_NEAR(-left.translation().z(), robot.profile()->waist_height, 1e-4);
  EXPECT_NEAR(-right.translation().z(), robot.profile()->waist_height, 1e-4);
  EXPECT_TRUE(left.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  EXPECT_TRUE(right.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  EXPECT_NEAR(left.translation().y() - right.translation().y(), 0.19, 1e-9);
  EXPECT_NEAR(left.translation().x(), right.translation().x(), 1e-12);

  for (const std::string side : {"R", "L"}) {
    const Eigen::Isometry3d& hip = poses[robot.linkIndex(side + "LEG_LINK2")];
    const Eigen::Isometry3d& knee = poses[robot.linkIndex(side + "LEG_LINK3")];
    const Eigen::Isometry3d& ankle = poses[robot.linkIndex(side + "LEG_LINK5")];
    const Eigen::Isometry3d& sole =
        poses[robot.linkIndex(side == "R" ? "right_sole" : "left_sole")];
    // Sole frame at the centre of the sole: 0.015 m ahead of the ankle and 0.105 m below it.
    EXPECT_TRUE((sole.translation() - ankle.translation())
                    .isApprox(Eigen::Vector3d(0.015, 0, -0.105), 1e-9));
    EXPECT_GT(knee.translation().x(), hip.translation().x() + 0.1);  // knees forward
    EXPECT_GT(knee.translation().x(), ankle.translation().x() + 0.1);
    EXPECT_NEAR(hip.translation().y(), ankle.translation().y(), 1e-12);
  }
  // Arms slightly away from the body, hands below the shoulders.
  EXPECT_GT(poses[robot.linkIndex("left_hand")].translation().y(), 0.25);
  EXPECT_LT(poses[robot.linkIndex("right_hand")].translation().y(), -0.25);

  // The model is left-right symmetric, so is half-sitting: the CoM is between the feet.
  const Eigen::Vector3d com = centerOfMass(robot, poses);
  EXPECT_NEAR(com.y(), 0.0, 1e-12);
  EXPECT_GT(com.x(), left.translation().x() - 0.12);
  EXPECT_LT(com.x(), left.translation().x() + 0.12);
}

TEST(Hrp2, StandingStraightIsAsTallAsHrp2) {
  const RobotModel robot = hrp2();
  const auto poses =
      forwardKinematics(robot, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(30));
  const double ground = poses[robot.linkIndex("left_sole")].translation().z();
  EXPECT_NEAR(poses[robot.linkIndex("right_sole")].translation().z(), ground, 1e-12);
  EXPECT_NEAR(-ground, 0.105 + 0.3 + 0.3, 1e-12);  // ankle height, shank, thigh
  double top = -1e9;
  double bottom = 1e9;
  std::string topLink;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    for (const RobotVisual& visual : robot.links()[i].visuals) {
      const double high = highestPoint(visual, poses[i]);
      if (high > top) {
        top = high;
        topLink = robot.links()[i].name;
      }
      bottom = std::min(bottom, lowestPoint(visual, poses[i]));
    }
  }
  EXPECT_NEAR(top - ground, 1.54, 0.01);
  EXPECT_EQ(topLink, "HEAD_LINK1");
  EXPECT_NEAR(bottom, ground, 1e-9);  // the soles' undersides are the lowest points
}

TEST(Hrp2, HalfSittingNeedsAProfile) {
  EXPECT_EQ(testArm().profile(), nullptr);
  EXPECT_THROW(standingPose(testArm()), InputError);
}

TEST(RobotProfile, Hrp2sProfileNamesItsLinksAndJoints) {
  const RobotModel robot = hrp2();
  ASSERT_NE(robot.profile(), nullptr);
  const RobotProfile& p = *robot.profile();
  EXPECT_EQ(p.soles[0], robot.linkIndex("left_sole"));
  EXPECT_EQ(p.hands[1], robot.linkIndex("right_hand"));
  EXPECT_EQ(p.knees[0], robot.linkIndex("LLEG_LINK3"));
  EXPECT_EQ(p.chest, robot.linkIndex("CHEST_LINK1"));
  EXPECT_EQ(p.soles[1], robot.linkIndex("right_sole"));
  EXPECT_EQ(p.locked.size(), 4u);
  EXPECT_EQ(p.chest_pitch, robot.joints()[robot.jointIndex("CHEST_JOINT1")].qIndex);
  // The legs are derived: the twelve joints between the waist and the soles.
  ASSERT_EQ(p.legs.size(), 12u);
  for (int q : p.legs) {
    const std::string& name = robot.jointNames()[static_cast<std::size_t>(q)];
    EXPECT_TRUE(name.rfind("RLEG", 0) == 0 || name.rfind("LLEG", 0) == 0) << name;
  }
  EXPECT_DOUBLE_EQ(p.waist_height, 0.6487);
}

// An axis-aligned box, m.
struct Extent {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  bool empty() const { return !(min.x() <= max.x()); }

  // Grows to hold a collision shape placed at `pose` (a cylinder's or a box's bounding box).
  void add(const RobotVisual& shape, const Eigen::Isometry3d& pose) {
    const Eigen::Matrix3d r = pose.linear().cwiseAbs();
    Eigen::Vector3d half;
    switch (shape.shape) {
      case RobotVisual::Shape::Box:
        half = r * (shape.size / 2.0);
        break;
      case RobotVisual::Shape::Cylinder:
        half = r * Eigen::Vector3d(shape.size.x(), shape.size.x(), shape.size.y() / 2.0);
        break;
      case RobotVisual::Shape::Sphere:
        half = Eigen::Vector3d::Constant(shape.size.x());
        break;
      default:
        return;
    }
    min = min.cwiseMin(pose.translation() - half);
    max = max.cwiseMax(pose.translation() + half);
  }
};

// The collision shapes of the robot standing, in its floor frame: the knee links', the arms'
// (the links below the shoulders'), and the others'.
struct Extents {
  Extent trunk, arms, knees;
};

Extents standingExtents(const RobotModel& robot) {
  const RobotProfile& p = *robot.profile();
  const std::vector<Eigen::Isometry3d> poses = standingLinkPoses(robot);
  const auto belowShoulder = [&](int link) {
    for (; link > 0; link = robot.joints()[robot.links()[link].parentJoint].parentLink)
      if (link == p.shoulders[0] || link == p.shoulders[1]) return true;
    return false;
  };
  Extents e;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const int link = static_cast<int>(i);
    Extent& part = link == p.knees[0] || link == p.knees[1] ? e.knees
                   : link != p.shoulders[0] && link != p.shoulders[1] && belowShoulder(link)
                       ? e.arms
                       : e.trunk;
    for (const RobotVisual& shape : robot.links()[i].collisions)
      part.add(shape, poses[i] * shape.origin);
  }
  return e;
}

// A robot's profile agrees with its model: the standing posture puts the soles on the floor
// with the root at waist_height, the palms face each other, and the planning volumes hold the
// collision shapes of the standing robot (the footprint the trunk, head, legs and shoulders,
// the knee volume ahead of it the knees), the arms hanging from the shoulders up to
// `armsOutside` beyond the footprint's sides.
void expectProfileFitsModel(const RobotModel& robot, double armsOutside) {
  const RobotProfile& p = *robot.profile();
  const std::vector<Eigen::Isometry3d> poses = standingLinkPoses(robot);
  const Eigen::Isometry3d& left = poses[static_cast<std::size_t>(p.soles[0])];
  EXPECT_NEAR(left.translation().z(), 0.0, 1e-12);
  EXPECT_NEAR(left.translation().y(), p.step_width / 2, 1e-12);
  EXPECT_TRUE(left.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));  // flat, facing x
  EXPECT_NEAR(poses[0].translation().z(), p.waist_height, 1e-4);
  for (int h = 0; h < 2; ++h) {
    const Eigen::Vector3d normal =
        poses[static_cast<std::size_t>(p.hands[static_cast<std::size_t>(h)])].linear() *
        p.palmNormal(h);
    EXPECT_GT((h == 0 ? -1.0 : 1.0) * normal.y(), 0.9) << h;
  }
  // The CoM stands over the feet, near the walking height.
  const Eigen::Vector3d com = centerOfMass(robot, poses);
  EXPECT_LT(std::abs(com.x()), p.sole_length / 4) << com.transpose();
  EXPECT_NEAR(com.z(), p.walking_com_height, 0.05) << com.transpose();

  const Extents e = standingExtents(robot);
  const RobotSpec& v = p.volumes;
  ASSERT_FALSE(e.trunk.empty());
  ASSERT_FALSE(e.knees.empty());
  EXPECT_NEAR(e.trunk.min.z(), 0.0, 1e-9);  // the soles' undersides
  EXPECT_LE(e.trunk.max.z(), v.height);
  EXPECT_GE(e.trunk.min.x(), -v.depth / 2);
  EXPECT_LE(e.trunk.max.x(), v.depth / 2);
  EXPECT_GE(e.trunk.min.y(), -v.width / 2);
  EXPECT_LE(e.trunk.max.y(), v.width / 2);
  EXPECT_LE(e.knees.max.x(), v.depth / 2 + v.knee_depth);
  EXPECT_GT(e.knees.max.x(), v.depth / 2 - 0.1);  // the knee volume is where the knees are
  EXPECT_LE(e.knees.max.z(), v.knee_height);
  EXPECT_LE(e.knees.max.y() - e.knees.min.y(), v.knee_width);
  EXPECT_GE(e.arms.min.x(), -v.depth / 2);
  EXPECT_LE(e.arms.max.x(), v.depth / 2);
  EXPECT_NEAR(e.arms.max.y(), v.width / 2 + armsOutside, 0.001);
  EXPECT_NEAR(e.arms.min.y(), -v.width / 2 - armsOutside, 0.001);
  EXPECT_LE(e.arms.max.z(), v.height);
}

TEST(RobotProfile, Hrp2sFiguresAreThoseOfItsModel) {
  const RobotModel robot = hrp2();
  const RobotProfile& p = *robot.profile();
  // Derived: the sole rectangle from the collision box under each sole frame, the step width
  // from the standing posture. They are the footstep planner's defaults, HRP-2's.
  const FootstepSettings defaults;
  EXPECT_DOUBLE_EQ(p.sole_length, defaults.sole_length);
  EXPECT_DOUBLE_EQ(p.sole_width, defaults.sole_width);
  EXPECT_NEAR(p.step_width, defaults.step_width, 1e-12);
  // The elbows and wrists hang up to 6.2 cm outside the footprint: the motion's 3D link checks
  // see them, the planning volumes do not (docs/formats.md).
  expectProfileFitsModel(robot, 0.062);
  // The same volumes as the reference scenes and the planner's defaults.
  const RobotSpec& v = p.volumes;
  const RobotSpec plannerDefaults;
  EXPECT_EQ(v.depth, plannerDefaults.depth);
  EXPECT_EQ(v.width, plannerDefaults.width);
  EXPECT_EQ(v.height, plannerDefaults.height);
  EXPECT_EQ(v.grasp_gap, plannerDefaults.grasp_gap);
  EXPECT_EQ(v.hand_depth, plannerDefaults.hand_depth);
  EXPECT_EQ(v.hand_width, plannerDefaults.hand_width);
  EXPECT_EQ(v.knee_depth, plannerDefaults.knee_depth);
  EXPECT_EQ(v.knee_width, plannerDefaults.knee_width);
  EXPECT_EQ(v.knee_height, plannerDefaults.knee_height);
}

TEST(RobotProfile, TalosLikesFiguresAreThoseOfItsModel) {
  const RobotModel robot = talosLike();
  ASSERT_NE(robot.profile(), nullptr);
  const RobotProfile& p = *robot.profile();
  EXPECT_EQ(robot.dof(), 32);  // TALOS's: 2 x 6 legs, 2 torso, 2 x 7 arms, 2 grippers, 2 head
  EXPECT_EQ(p.legs.size(), 12u);
  EXPECT_DOUBLE_EQ(p.sole_length, 0.21);
  EXPECT_DOUBLE_EQ(p.sole_width, 0.13);
  EXPECT_NEAR(p.step_width, 0.17, 1e-12);
  EXPECT_NEAR(robot.totalMass(), 95.0, 0.5);
  // Its footprint is as wide as its elbows while it holds the box (0.37 m out from the chest's
  // mid-plane, 0.045 m in radius); standing, the arms hang 4.5 cm inside it.
  expectProfileFitsModel(robot, -0.045);
}

TEST(RobotProfile, AProfileNamedIsReadInsteadOfTheOneBeside) {
  const test::TempDir dir;
  std::filesystem::copy_file(test::sourceFile("assets/hrp2/hrp2.urdf"), dir.path() / "r.urdf");
  dir.write("r.profile.json", "{}");  // broken: read only when no other profile is named
  EXPECT_THROW(RobotModel::load(dir.path() / "r.urdf"), InputError);
  const RobotModel named =
      RobotModel::load(dir.path() / "r.urdf", test::sourceFile("assets/hrp2/hrp2.profile.json"));
  ASSERT_NE(named.profile(), nullptr);
  EXPECT_EQ(named.profile()->chest, named.linkIndex("CHEST_LINK1"));
}

TEST(RobotProfile, ErrorsNameTheFileAndTheField) {
  const test::TempDir dir;
  const auto errorOf = [&](const std::string& text) -> std::string {
    const std::filesystem::path file = dir.write("hrp2.profile.json", text);
    try {
      loadRobotProfile(file, hrp2());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::ifstream in(test::sourceFile("assets/hrp2/hrp2.profile.json"));
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(errorOf(good), "");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::string knee = errorOf(replaced("\"LLEG_LINK3\"", "\"LLEG_KNEE\""));
  EXPECT_NE(knee.find("hrp2.profile.json: links.knees[0]: the robot model has no link 'LLEG_KNEE'"),
            std::string::npos)
      << knee;
  const std::string fixed = errorOf(replaced("\"CHEST_JOINT0\"", "\"left_sole_joint\""));
  EXPECT_NE(fixed.find("joints.chest_yaw: joint 'left_sole_joint' does not move"),
            std::string::npos)
      << fixed;
  const std::string format = errorOf(replaced("pivot-robot-profile/1", "pivot-robot-profile/9"));
  EXPECT_NE(format.find("format: unknown format"), std::string::npos) << format;
  const std::string posture = errorOf(replaced("\"RLEG_JOINT3\": 50", "\"RLEG_JOINT3\": \"bent\""));
  EXPECT_NE(posture.find("standing.posture_deg.RLEG_JOINT3"), std::string::npos) << posture;
  const std::string palm = errorOf(replaced("[0, -1, 0]", "[0, 0, 0]"));
  EXPECT_NE(palm.find("body.palm_normal: must not be the zero vector"), std::string::npos) << palm;
  const std::string knees = errorOf(replaced("[0.08, 0.32, 0.6]", "[0.08, 0.32]"));
  EXPECT_NE(knees.find("planning.knees"), std::string::npos) << knees;
  // A sole the collision shapes do not give must be written.
  const std::string sole =
      errorOf(replaced("\"left_sole\", \"right_sole\"", "\"left_hand\", \"right_sole\""));
  EXPECT_NE(sole.find("body: no \"sole\" [length, width], and no collision box of 'left_hand'"),
            std::string::npos)
      << sole;
  EXPECT_EQ(errorOf(replaced("\"left_sole\", \"right_sole\"", "\"left_hand\", \"right_sole\"")
                        .replace(good.find("\"com_height\""), 0, "\"sole\": [0.2, 0.1], ")),
            "");
}

// Central differences of forward kinematics along each velocity direction.
FrameJacobian numericFrameJacobian(const RobotModel& model, const Eigen::Isometry3d& base,
                                   const Eigen::VectorXd& q, int link,
                                   const Eigen::Vector3d& pointInLink) {
  const double h = 1e-6;
  FrameJacobian numeric(6, kBaseColumns + model.dof());
  const auto difference = [&](const Eigen::Isometry3d& basePlus, const Eigen::VectorXd& qPlus,
                              const Eigen::Isometry3d& baseMinus, const Eigen::VectorXd& qMinus) {
    const Eigen::Isometry3d plus = forwardKinematics(model, basePlus, qPlus)[link];
    const Eigen::Isometry3d minus = forwardKinematics(model, baseMinus, qMinus)[link];
    Eigen::Matrix<double, 6, 1> column;
    column.head<3>() = (plus * pointInLink - minus * pointInLink) / (2 * h);
    column.tail<3>() = rotationBetween(plus.linear(), minus.linear()) / (2 * h);
    return column;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    numeric.col(axis) =
        difference(Eigen::Translation3d(h * e) * base, q, Eigen::Translation3d(-h * e) * base, q);
    // Turning about a world axis through the base origin.
    const Eigen::Translation3d toOrigin(base.translation());
    numeric.col(3 + axis) =
        difference(toOrigin * Eigen::AngleAxisd(h, e) * toOrigin.inverse() * base, q,
                   toOrigin * Eigen::AngleAxisd(-h, e) * toOrigin.inverse() * base, q);
  }
  for (int i = 0; i < model.dof(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    numeric.col(kBaseColumns + i) = difference(base, plus, base, minus);
  }
  return numeric;
}

TEST(Kinematics, FrameJacobianMatchesFiniteDifferences) {
  Rng rng(7);
  for (const RobotModel& model : {testArm(), hrp2()}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::Isometry3d base = randomBase(rng);
      const auto poses = forwardKinematics(model, base, q);
      for (int link = 0; link < static_cast<int>(model.links().size()); ++link) {
        const Eigen::Vector3d point(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                                    rng.uniform(-0.1, 0.1));
        const FrameJacobian analytic = frameJacobian(model, poses, link, point);
        const FrameJacobian numeric = numericFrameJacobian(model, base, q, link, point);
        ASSERT_EQ(analytic.cols(), 6 + model.dof());
        EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6)
            << model.links()[link].name << "\nanalytic\n"
            << analytic << "\nnumeric\n"
            << numeric;
      }
    }
  }
}

TEST(Kinematics, FrameJacobianIgnoresOtherBranches) {
  const RobotModel robot = hrp2();
  Rng rng(3);
  const auto poses = forwardKinematics(robot, randomBase(rng), randomConfiguration(robot, rng));
  const FrameJacobian j = frameJacobian(robot, poses, robot.linkIndex("left_hand"), {0, 0, 0});
  for (int i = 0; i < robot.dof(); ++i) {
    const std::string& name = robot.jointNames()[i];
    const bool moves = name.rfind("LARM", 0) == 0 || name.rfind("CHEST", 0) == 0;
    const bool gripper = name == "LARM_JOINT6";  // the finger is a child of the palm, not above it
    EXPECT_EQ(j.col(kBaseColumns + i).isZero(0.0), !moves || gripper) << name;
  }
}

TEST(Kinematics, ComJacobianMatchesFiniteDifferences) {
  Rng rng(11);
  const double h = 1e-6;
  for (const RobotModel& model : {testArm(), hrp2()}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::Isometry3d base = randomBase(rng);
      const ComJacobian analytic = comJacobian(model, forwardKinematics(model, base, q));
      const auto comAt = [&](const Eigen::Isometry3d& b, const Eigen::VectorXd& qq) {
        return centerOfMass(model, forwardKinematics(model, b, qq));
      };
      ComJacobian numeric(3, kBaseColumns + model.dof());
      const Eigen::Translation3d toOrigin(base.translation());
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        numeric.col(axis) = (comAt(Eigen::Translation3d(h * e) * base, q) -
                             comAt(Eigen::Translation3d(-h * e) * base, q)) /
                            (2 * h);
        numeric.col(3 + axis) =
            (comAt(toOrigin * Eigen::AngleAxisd(h, e) * toOrigin.inverse() * base, q) -
             comAt(toOrigin * Eigen::AngleAxisd(-h, e) * toOrigin.inverse() * base, q)) /
            (2 * h);
      }
      for (int i = 0; i < model.dof(); ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += h;
        minus[i] -= h;
        numeric.col(kBaseColumns + i) = (comAt(base, plus) - comAt(base, minus)) / (2 * h);
      }
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6) << "\n"
                                                                  << analytic << "\n"
                                                                  << numeric;
    }
  }
}

TEST(Kinematics, CenterOfMassIsTheMassWeightedMean) {
  const RobotModel arm = testArm();
  const Eigen::Vector3d q(0.4, 0.1, -1.0);
  const auto poses = forwardKinematics(arm, Eigen::Isometry3d::Identity(), q);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const char* name : {"base", "upper", "slider", "hand"}) {
    const RobotLink& link = arm.links()[arm.linkIndex(name)];
    sum += link.mass * (poses[arm.linkIndex(name)] * link.com);
  }
  EXPECT_TRUE(centerOfMass(arm, poses).isApprox(sum / 4.6, 1e-12));
}

TEST(Kinematics, ForwardKinematicsOfTheTestArmByHand) {
  const RobotModel arm = testArm();
  const Eigen::Vector3d q(0.5, 0.15, 0.0);
  const auto poses = forwardKinematics(arm, Eigen::Isometry3d::Identity(), q);
  // Shoulder: 0.1 up, yaw 0.3 + 0.5; slide: 0.05 ahead and 0.3 up, pitched 0.4, out 0.15 along x.
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d slider =
      Eigen::Vector3d(0, 0, 0.1) +
      yaw * (Eigen::Vector3d(0.05, 0, 0.3) + pitch * Eigen::Vector3d(0.15, 0, 0));
  EXPECT_TRUE(poses[arm.linkIndex("slider")].translation().isApprox(slider, 1e-12));
  EXPECT_TRUE(poses[arm.linkIndex("slider")].linear().isApprox(yaw * pitch, 1e-12));
  EXPECT_THROW(forwardKinematics(arm, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace pivot
