#include "simulate/PhysicsReplay.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include <mujoco/mujoco.h>

#include "error/InputError.h"
#include "motion/FootstepPlanner.h"
#include "robot/Kinematics.h"
#include "simulate/BalanceStabilizer.h"
#include "simulate/LimbTracking.h"
#include "simulate/MujocoScene.h"

namespace pivot {

namespace {

constexpr double kDegrees = 180.0 / M_PI;
/// A sole touches the floor when the floor pushes it with more than this, N.
constexpr double kContactForceN = 1.0;
/// A sole tipped less than this stands flat, degrees; a root link tilted less than this is
/// upright; a sole that carries this share of the robot's weight stands on the floor.
constexpr double kFlatFootDeg = 5.0;
/// The closed loop measures a sole's place only while it is tipped less than this, degrees.
constexpr double kStillFootDeg = 1.0;
constexpr double kUprightDeg = 10.0;
constexpr double kStanceShare = 0.1;
/// A box corner is on the floor within this height, m; the plan pivots about it when it moves
/// less than this from one frame to the next, m.
constexpr double kVertexOnFloorM = 0.002;
constexpr double kVertexStillM = 1e-4;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

std::unique_ptr<mjModel, ModelDeleter> loadModel(const std::string& mjcf) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "pivot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw InputError("MuJoCo: cannot hold the model text");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::copy(mjcf.begin(), mjcf.end(), static_cast<char*>(vfs->filedata[file]));
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  if (!m) throw InputError(std::string("MuJoCo refuses the model: ") + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

Eigen::Isometry3d bodyPose(const mjData* d, int body) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() =
      Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = d->xmat[9 * body + 3 * r + c];
  return t;
}

/// Linear velocity of a point fixed to a body, world frame.
Eigen::Vector3d pointVelocity(const mjModel* m, const mjData* d, int body,
                              const Eigen::Vector3d& point) {
  mjtNum v[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body, v, 0);
  const Eigen::Vector3d w(v[0], v[1], v[2]), lin(v[3], v[4], v[5]);
  const Eigen::Vector3d origin(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  return lin + w.cross(point - origin);
}

void setFreePose(mjtNum* qpos, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  qpos[0] = pose.translation().x();
  qpos[1] = pose.translation().y();
  qpos[2] = pose.translation().z();
  qpos[3] = q.w();
  qpos[4] = q.x();
  qpos[5] = q.y();
  qpos[6] = q.z();
}

/// How far `real` is from `planned` over the floor: its position's offset and its heading's.
Pose2 offsetOver(const Pose2& real, const Pose2& planned) {
  return {real.x - planned.x, real.y - planned.y, wrapAngle(real.yaw - planned.yaw)};
}

/// `pose` moved by `offset` over the floor: shifted, and turned about its own vertical.
Eigen::Isometry3d offsetBy(const Pose2& offset, const Eigen::Isometry3d& pose) {
  Eigen::Isometry3d t = pose;
  t.translation() += Eigen::Vector3d(offset.x, offset.y, 0.0);
  t.linear() =
      Eigen::AngleAxisd(offset.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
  return t;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

bool plannedSupport(Support support, int foot) {
  return support == Support::Double ||
         (foot == 0 ? support == Support::Left : support == Support::Right);
}

/// The eight corners of the box in its frame.
std::array<Eigen::Vector3d, 8> boxCorners(const Scene& scene) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * scene.object_sx,
                           (i & 2 ? 0.5 : -0.5) * scene.object_sy,
                           (i & 4 ? 0.5 : -0.5) * scene.object_sz);
  return c;
}

/// The corner of the box the plan turns it about between two frames: of the corners on the
/// floor in both, the one that moves least, if it moves less than kVertexStillM; else -1.
int pivotVertex(const Eigen::Isometry3d& before, const Eigen::Isometry3d& after,
                const std::array<Eigen::Vector3d, 8>& corners) {
  int best = -1;
  double least = kVertexStillM;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d a = before * corners[i], b = after * corners[i];
    if (a.z() > kVertexOnFloorM || b.z() > kVertexOnFloorM) continue;
    const double moved = (b - a).head<2>().norm();
    if (moved < least) {
      least = moved;
      best = i;
    }
  }
  return best;
}

/// The link carrying the sole frame `sole` (the sole frame itself when it has shapes).
int soleBodyLink(const RobotModel& model, int sole) {
  while (sole > 0 && model.links()[sole].collisions.empty())
    sole = model.joints()[model.links()[sole].parentJoint].parentLink;
  return sole;
}

std::string timeText(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %.2f s: ", t);
  return buf;
}

struct Servo {
  int qIndex, qposAdr, dofAdr, actuator;
  double kp, kd, effort;
  std::string name;
};

/// What a frame's physics steps asked of the joints and the grasp: the worst over the steps.
struct StepLoads {
  std::array<double, 2> hand_force{0.0, 0.0}, hand_torque{0.0, 0.0};
  double torque_ratio = 0.0;
  std::string torque_joint;
  bool torque_over = false;
};

/// The floor's vertical push on the soles and its moment, and whether another link touches.
struct SoleContacts {
  double fz = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  std::array<double, 2> per_foot{0.0, 0.0};
  bool other = false;
};

std::string worse(const char* format, double value, double bound) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, value, bound);
  return buf;
}

/// One replay: the MuJoCo model and data, what it reads and drives, and the running figures.
class Replay {
 public:
  Replay(const RobotModel& model, const Scene& scene, const Motion& motion,
         const PhysicsSettings& settings);
  SimulationResult run(const std::function<bool(double)>& progress);

 private:
  /// The hands' hold on the box at this frame of the plan (its link poses in plannedFrom_):
  /// each palm's point on the box, fixed
  /// when the grasp `begins`, and its orientation on the box, as the plan has it now (the plan
  /// turns the palm on the face within a cone).
  void holdAsPlanned(const MotionFrame& plan, bool begins);
  /// Closed loop: the joints' corrections at frame i + 1, from the stance at frame i.
  void correct(std::size_t i);
  /// Closed loop: how far each sole (and the body, their mean) stands from the plan at frame i;
  /// a swinging sole lands nearer its planned place.
  void trackStance(std::size_t i);
  /// Closed loop: the balance stabilizer's reading at frame i, and its update.
  void stabilize(std::size_t i);
  void driveJoints(const MotionFrame& from, const MotionFrame& to, double u, StepLoads& loads);
  /// The grasp's forces on the hands and the box; `hold` in [0, 1] scales them while the hands
  /// let go.
  void holdBox(StepLoads& loads, double hold);
  SoleContacts soleContacts() const;
  SimulationSample measure(const MotionFrame& from, const MotionFrame& to, const StepLoads& loads,
                           Support& touching);
  MotionFrame simulatedFrame(const MotionFrame& to, const SimulationSample& s,
                             Support touching) const;
  void count(const SimulationSample& s, const StepLoads& loads, bool grasped);
  std::string failureOf(const SimulationSample& s) const;
  void finish();
  void fail(double t, const std::string& why) {
    result_.ok = false;
    result_.failure = timeText(t) + why;
    result_.failure_t = t;
  }

  const RobotModel& model_;
  const Motion& motion_;
  const PhysicsSettings& settings_;
  SimulationResult result_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;

  // MuJoCo's numbering of what the replay reads and drives.
  int rootBody_ = -1, boxBody_ = -1, floorGeom_ = -1;
  std::array<int, 2> handLinks_{}, soleLinks_{}, soleBodies_{}, soleFootBodies_{}, handBodies_{};
  std::vector<Servo> servos_;
  std::array<Eigen::Vector3d, 8> corners_;

  // The grasp: each hand's point on the box (box frame), set when it begins, and its
  // orientation on the box, every frame.
  std::array<Eigen::Vector3d, 2> handOnBox_{};
  std::array<Eigen::Matrix3d, 2> handTurnOnBox_{};
  bool grasping_ = false;
  double letGo_ = 0.0;   // s left of the hands' letting go
  double weight_ = 0.0;  // the robot's, N
  // The planned link poses of the frames the replay is between, from and to: one forward
  // kinematics per frame, shared by the grasp, the feedback and the measurements.
  std::vector<Eigen::Isometry3d> plannedFrom_, plannedTo_;
  // Closed loop: the legs' reach; each sole's offset over the floor from where the plan puts it
  // (and, while it swings, its offset when it was lifted and when it lands) and the body's,
  // their mean; the joints' corrections at the start and the end of the frame being simulated.
  std::optional<LimbTracking> legs_;
  std::optional<BalanceStabilizer> balance_;
  std::vector<std::optional<Eigen::Isometry3d>> soleTargets_;
  std::array<Pose2, 2> footDrift_{}, liftDrift_{}, landDrift_{};
  std::array<std::size_t, 2> swingStart_{0, 0}, swingEnd_{0, 0};
  Pose2 bodyDrift_{};
  Eigen::VectorXd correctionFrom_, correctionTo_;
  // Foot slip: where each planned support sole was when its stance began.
  std::array<Eigen::Vector2d, 2> stanceStart_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<bool, 2> inStance_{false, false};
  // Vertex slip: the pivot corner and where it was, simulated and planned, when it went down.
  int vertex_ = -1;
  Eigen::Vector2d vertexSimStart_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d vertexPlanStart_ = Eigen::Vector2d::Zero();
  // Counts for the fractions.
  int zmpFrames_ = 0, zmpOutside_ = 0, graspFrames_ = 0, handSaturated_ = 0;
  int torqueSaturated_ = 0;
};

Replay::Replay(const RobotModel& model, const Scene& scene, const Motion& motion,
               const PhysicsSettings& settings)
    : model_(model), motion_(motion), settings_(settings), corners_(boxCorners(scene)) {
  if (motion.frames.size() < 2) throw InputError("the motion has fewer than 2 frames");
  if (model.jointNames() != motion.joint_names)
    throw InputError("the robot model's joints are not the motion's joint_names");
  const std::array<std::string, 2> soleNames{motion.links.left_sole, motion.links.right_sole};
  const std::array<std::string, 2> handNames{motion.links.left_hand, motion.links.right_hand};
  std::array<int, 2>& soleLinks = soleLinks_;
  for (int i = 0; i < 2; ++i) {
    soleLinks[i] = model.linkIndex(soleNames[i]);
    handLinks_[i] = model.linkIndex(handNames[i]);
    if (soleLinks[i] < 0)
      throw InputError("the robot model has no sole link '" + soleNames[i] + "'");
    if (handLinks_[i] < 0)
      throw InputError("the robot model has no hand link '" + handNames[i] + "'");
  }
  for (std::size_t i = 0; i < motion.frames.size(); ++i)
    if (motion.frames[i].q.size() != model.dof())
      throw InputError("frame " + std::to_string(i) + " has " +
                       std::to_string(motion.frames[i].q.size()) + " joint values for " +
                       std::to_string(model.dof()) + " joints");

  const MujocoScene description = buildMujocoScene(model, scene, settings);
  result_.left_out = description.left_out;
  m_ = loadModel(description.mjcf);
  d_.reset(mj_makeData(m_.get()));
  const mjModel* m = m_.get();
  rootBody_ = mj_name2id(m, mjOBJ_BODY, model.rootLink().name.c_str());
  boxBody_ = mj_name2id(m, mjOBJ_BODY, kMujocoBox);
  floorGeom_ = mj_name2id(m, mjOBJ_GEOM, kMujocoFloor);
  for (int i = 0; i < 2; ++i) {
    soleBodies_[i] = mj_name2id(m, mjOBJ_BODY, soleNames[i].c_str());
    soleFootBodies_[i] =
        mj_name2id(m, mjOBJ_BODY, model.links()[soleBodyLink(model, soleLinks[i])].name.c_str());
    handBodies_[i] = mj_name2id(m, mjOBJ_BODY, handNames[i].c_str());
  }
  const std::vector<ServoGains> gains = servoGains(model, motion.links, settings);
  for (const RobotJoint& joint : model.joints()) {
    if (joint.qIndex < 0) continue;
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.name.c_str());
    const ServoGains& g = gains[static_cast<std::size_t>(joint.qIndex)];
    servos_.push_back({joint.qIndex, m->jnt_qposadr[id], m->jnt_dofadr[id],
                       mj_name2id(m, mjOBJ_ACTUATOR, joint.name.c_str()), g.kp, g.kd, joint.effort,
                       joint.name});
  }

  weight_ = model.totalMass() * 9.81;
  correctionFrom_ = correctionTo_ = Eigen::VectorXd::Zero(model.dof());
  if (settings.closed_loop) {
    legs_.emplace(model, std::vector<int>{soleLinks[0], soleLinks[1]});
    if (settings.stabilize) balance_.emplace(settings.balance);
    soleTargets_.resize(2);
  }

  // At rest in the first frame.
  const MotionFrame& first = motion.frames.front();
  setFreePose(d_->qpos + m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root")], first.base);
  setFreePose(d_->qpos + m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "box_root")], first.object);
  for (const Servo& s : servos_) d_->qpos[s.qposAdr] = first.q[s.qIndex];
  mj_forward(m, d_.get());

  result_.duration_s = motion.frames.back().t - first.t;
  result_.simulated = motion;
  result_.simulated.frames.clear();
  result_.simulated.events.clear();
  result_.simulated.summary = MotionSummary{};
  result_.simulated.box_mass_kg = 0.0;  // its ZMP is the measured one
  result_.min_zmp_margin_m = std::numeric_limits<double>::infinity();
}

void Replay::holdAsPlanned(const MotionFrame& plan, bool begins) {
  for (int hand = 0; hand < 2; ++hand) {
    const Eigen::Isometry3d& h = plannedFrom_[static_cast<std::size_t>(handLinks_[hand])];
    if (begins) handOnBox_[hand] = plan.object.inverse() * h.translation();
    handTurnOnBox_[hand] = plan.object.linear().transpose() * h.linear();
  }
}

void Replay::trackStance(std::size_t i) {
  const MotionFrame& now = motion_.frames[i];
  for (int f = 0; f < 2; ++f) {
    const std::size_t k = static_cast<std::size_t>(f);
    if (plannedSupport(now.support, f)) {
      // Where the sole really stands against where the plan put it; a sole that rocks onto an
      // edge has not moved over the floor, so only a flat one is measured.
      const Eigen::Isometry3d sole = bodyPose(d_.get(), soleBodies_[f]);
      if (std::acos(std::clamp(sole.linear()(2, 2), -1.0, 1.0)) * kDegrees < kStillFootDeg) {
        const Pose2 planned = floorPose(plannedFrom_[static_cast<std::size_t>(soleLinks_[f])]);
        footDrift_[k] = offsetOver(floorPose(sole), planned);
      }
      swingEnd_[k] = 0;
      continue;
    }
    if (swingEnd_[k] <= i) {
      // Lifted: this step takes back up to max_step_correction_m (and _rad) of the drift.
      swingStart_[k] = i;
      swingEnd_[k] = i + 1;
      while (swingEnd_[k] + 1 < motion_.frames.size() &&
             !plannedSupport(motion_.frames[swingEnd_[k]].support, f))
        ++swingEnd_[k];
      liftDrift_[k] = footDrift_[k];
      const double far = std::hypot(liftDrift_[k].x, liftDrift_[k].y);
      const double taken = far > 0.0 ? std::min(1.0, settings_.max_step_correction_m / far) : 1.0;
      const double turned =
          std::abs(liftDrift_[k].yaw) > 0.0
              ? std::min(1.0, settings_.max_step_correction_rad / std::abs(liftDrift_[k].yaw))
              : 1.0;
      landDrift_[k] = {liftDrift_[k].x * (1.0 - taken), liftDrift_[k].y * (1.0 - taken),
                       liftDrift_[k].yaw * (1.0 - turned)};
    }
    const double u = smoothStep(static_cast<double>(i - swingStart_[k]) /
                                static_cast<double>(swingEnd_[k] - swingStart_[k]));
    const Pose2& a = liftDrift_[k];
    const Pose2& b = landDrift_[k];
    footDrift_[k] = {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.yaw + u * (b.yaw - a.yaw)};
  }
  bodyDrift_ = {(footDrift_[0].x + footDrift_[1].x) / 2.0,
                (footDrift_[0].y + footDrift_[1].y) / 2.0,
                (footDrift_[0].yaw + footDrift_[1].yaw) / 2.0};
}

void Replay::correct(std::size_t i) {
  const MotionFrame& to = motion_.frames[i + 1];
  correctionFrom_ = correctionTo_;
  trackStance(i);
  // The legs reach from the plan's body carried along with the stance: each sole where the
  // stance puts it, a swinging one landing nearer its planned place. The rest of the body (the
  // hands with the box) moves with the stance as planned.
  if (balance_) stabilize(i);
  for (std::size_t f = 0; f < 2; ++f) {
    Eigen::Isometry3d sole =
        offsetBy(footDrift_[f], plannedTo_[static_cast<std::size_t>(soleLinks_[f])]);
    if (balance_) {
      const Eigen::Vector2d& turn = balance_->soleTurns()[f];
      sole.linear() = sole.linear() * (Eigen::AngleAxisd(turn.x(), Eigen::Vector3d::UnitX()) *
                                       Eigen::AngleAxisd(turn.y(), Eigen::Vector3d::UnitY()))
                                          .toRotationMatrix();
    }
    soleTargets_[f] = sole;
  }
  Eigen::VectorXd q = to.q;
  legs_->reach(offsetBy(bodyDrift_, to.base), soleTargets_, q);
  correctionTo_ = q - to.q;
}

void Replay::stabilize(std::size_t i) {
  const MotionFrame& before = motion_.frames[i > 0 ? i - 1 : i];
  const MotionFrame& now = motion_.frames[i];
  const MotionFrame& next = motion_.frames[i + 1];
  // The plan carried along with the stance, as the legs follow it.
  const Eigen::Rotation2Dd turn(bodyDrift_.yaw);
  const Eigen::Vector2d shift(bodyDrift_.x, bodyDrift_.y);
  auto carried = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return turn * p + shift; };

  const SoleContacts c = soleContacts();
  BalanceReading in;
  in.weight = weight_;
  in.force = c.fz;
  if (c.fz > 0.0) in.zmp = c.moment / c.fz;
  const Stance soles{floorPose(bodyPose(d_.get(), soleBodies_[0])),
                     floorPose(bodyPose(d_.get(), soleBodies_[1]))};
  for (int f = 0; f < 2; ++f) {
    in.foot_force[f] = c.per_foot[f];
    in.touching[f] = c.per_foot[f] > kContactForceN;
    in.sole_yaw[f] = (f == 0 ? soles.left : soles.right).yaw;
  }
  if (in.touching[0] || in.touching[1])
    in.support = supportPolygon(soles, in.touching[0], in.touching[1], {});
  mj_subtreeVel(m_.get(), d_.get());
  const mjtNum* com = d_->subtree_com + 3 * rootBody_;
  const mjtNum* velocity = d_->subtree_linvel + 3 * rootBody_;
  in.com = Eigen::Vector2d(com[0], com[1]);
  in.com_velocity = Eigen::Vector2d(velocity[0], velocity[1]);
  in.planned_zmp = carried(now.zmp);
  in.planned_com = carried(now.com.head<2>());
  in.planned_com_velocity =
      turn * (next.com.head<2>() - before.com.head<2>()) / std::max(1e-9, next.t - before.t);
  in.com_height = now.com.z();
  balance_->update(in, next.t - now.t);
}

void Replay::driveJoints(const MotionFrame& from, const MotionFrame& to, double u,
                         StepLoads& loads) {
  const double span = std::max(to.t - from.t, 1e-9);
  for (const Servo& s : servos_) {
    const double q0 = from.q[s.qIndex] + correctionFrom_[s.qIndex];
    const double q1 = to.q[s.qIndex] + correctionTo_[s.qIndex];
    const double reference = q0 + u * (q1 - q0);
    const double rate = (q1 - q0) / span;
    // The whole law is the motor's, so the effort limit bounds its damping too.
    const double torque =
        s.kp * (reference - d_->qpos[s.qposAdr]) + s.kd * (rate - d_->qvel[s.dofAdr]);
    if (s.effort > 0) {
      const double ratio = std::abs(torque) / s.effort;
      if (ratio > loads.torque_ratio) {
        loads.torque_ratio = ratio;
        loads.torque_joint = s.name;
      }
      loads.torque_over = loads.torque_over || ratio > 1.0;
    }
    d_->ctrl[s.actuator] = s.effort > 0 ? std::clamp(torque, -s.effort, s.effort) : torque;
  }
}

void Replay::holdBox(StepLoads& loads, double hold) {
  const mjModel* m = m_.get();
  mjData* d = d_.get();
  const Eigen::Isometry3d box = bodyPose(d, boxBody_);
  mjtNum boxVelocity[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, boxBody_, boxVelocity, 0);
  for (int hand = 0; hand < 2; ++hand) {
    const int body = handBodies_[hand];
    const Eigen::Isometry3d onHand = bodyPose(d, body);
    const Eigen::Vector3d onBox = box * handOnBox_[hand];
    mjtNum handVelocity[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, body, handVelocity, 0);
    const Eigen::Vector3d relative =
        pointVelocity(m, d, body, onHand.translation()) - pointVelocity(m, d, boxBody_, onBox);
    Eigen::Vector3d force = settings_.grasp_stiffness * (onHand.translation() - onBox) +
                            settings_.grasp_damping * relative;
    const double asked = force.norm();
    loads.hand_force[hand] = std::max(loads.hand_force[hand], asked);
    if (asked > settings_.grasp_max_force_n) force *= settings_.grasp_max_force_n / asked;
    force *= hold;
    // The turn that brings the box's frame to where the hand holds it.
    const Eigen::AngleAxisd error(onHand.linear() *
                                  (box.linear() * handTurnOnBox_[hand]).transpose());
    const Eigen::Vector3d spin =
        Eigen::Vector3d(handVelocity[0], handVelocity[1], handVelocity[2]) -
        Eigen::Vector3d(boxVelocity[0], boxVelocity[1], boxVelocity[2]);
    Eigen::Vector3d torque = settings_.grasp_rotational_stiffness * error.angle() * error.axis() +
                             settings_.grasp_rotational_damping * spin;
    const double twist = torque.norm();
    loads.hand_torque[hand] = std::max(loads.hand_torque[hand], twist);
    if (twist > settings_.grasp_max_torque_nm) torque *= settings_.grasp_max_torque_nm / twist;
    torque *= hold;
    // Equal and opposite on box and hand.
    const Eigen::Vector3d pull = -force, untwist = -torque;
    mj_applyFT(m, d, force.data(), torque.data(), onBox.data(), boxBody_, d->qfrc_applied);
    mj_applyFT(m, d, pull.data(), untwist.data(), onHand.translation().data(), body,
               d->qfrc_applied);
  }
}

SoleContacts Replay::soleContacts() const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  SoleContacts c;
  for (int k = 0; k < d->ncon; ++k) {
    const mjContact& contact = d->contact[k];
    const int b1 = m->geom_bodyid[contact.geom1], b2 = m->geom_bodyid[contact.geom2];
    if (b1 != 0 && b2 != 0) continue;  // not against the world (body 0)
    const int other = b1 != 0 ? b1 : b2;
    if (other == boxBody_) continue;
    const bool floor = contact.geom1 == floorGeom_ || contact.geom2 == floorGeom_;
    int foot = -1;
    for (int f = 0; f < 2; ++f)
      if (other == soleFootBodies_[f]) foot = f;
    if (foot < 0 || !floor) {
      c.other = true;
      continue;
    }
    mjtNum local[6];
    mj_contactForce(m, d, k, local);
    // The contact frame's rows are its axes, the normal first: the world force is frame^T local.
    double z = 0.0;
    for (int r = 0; r < 3; ++r) z += contact.frame[3 * r + 2] * local[r];
    z = std::abs(z);
    c.per_foot[foot] += z;
    c.fz += z;
    c.moment += z * Eigen::Vector2d(contact.pos[0], contact.pos[1]);
  }
  return c;
}

SimulationSample Replay::measure(const MotionFrame& from, const MotionFrame& to,
                                 const StepLoads& loads, Support& touching) {
  const mjData* d = d_.get();
  SimulationSample s;
  s.t = to.t;
  const Eigen::Isometry3d base = bodyPose(d, rootBody_);
  const Eigen::Isometry3d box = bodyPose(d, boxBody_);
  s.base_height_m = base.translation().z();
  s.planned_base_height_m = to.base.translation().z();
  s.tilt_deg = std::acos(std::clamp(base.linear()(2, 2), -1.0, 1.0)) * kDegrees;
  s.box_position_error_m = (box.translation() - to.object.translation()).norm();
  s.box_angle_error_deg = angleBetween(box.linear(), to.object.linear()) * kDegrees;

  const SoleContacts c = soleContacts();
  if (c.other) ++result_.other_contact_frames;
  s.sole_force_n = c.fz;
  const std::array<Eigen::Isometry3d, 2> soles{bodyPose(d, soleBodies_[0]),
                                               bodyPose(d, soleBodies_[1])};
  const Stance stance{floorPose(soles[0]), floorPose(soles[1])};
  const bool left = c.per_foot[0] > kContactForceN, right = c.per_foot[1] > kContactForceN;
  touching = left && right ? Support::Double
             : left        ? Support::Left
             : right       ? Support::Right
                           : to.support;
  if (left || right) {
    s.has_zmp = true;
    s.zmp = c.moment / c.fz;
    s.zmp_margin_m = polygonMargin(supportPolygon(stance, left, right, {}), s.zmp);
  }

  for (int f = 0; f < 2; ++f) {
    if (!plannedSupport(to.support, f)) {
      inStance_[f] = false;
      continue;
    }
    s.foot_tilt_deg[f] = std::acos(std::clamp(soles[f].linear()(2, 2), -1.0, 1.0)) * kDegrees;
    // The stance's drift from the plan, over the soles that stand flat on the floor and carry
    // the upright robot.
    if (s.tilt_deg < kUprightDeg && s.foot_tilt_deg[f] < kFlatFootDeg &&
        c.per_foot[f] > kStanceShare * weight_) {
      const Pose2 d = offsetOver(floorPose(soles[f]),
                                 floorPose(plannedTo_[static_cast<std::size_t>(soleLinks_[f])]));
      result_.max_stance_drift_m = std::max(result_.max_stance_drift_m, std::hypot(d.x, d.y));
      result_.max_stance_turn_deg =
          std::max(result_.max_stance_turn_deg, std::abs(d.yaw) * kDegrees);
    }
    const Pose2& sole = f == 0 ? stance.left : stance.right;
    const Eigen::Vector2d xy(sole.x, sole.y);
    if (!inStance_[f]) {
      inStance_[f] = true;
      stanceStart_[f] = xy;
    }
    s.foot_slip_m[f] = (xy - stanceStart_[f]).norm();
  }

  const int down =
      to.phase == MotionPhase::Pivot ? pivotVertex(from.object, to.object, corners_) : -1;
  if (down != vertex_) {
    vertex_ = down;
    if (vertex_ >= 0) {
      vertexSimStart_ = (box * corners_[vertex_]).head<2>();
      vertexPlanStart_ = (to.object * corners_[vertex_]).head<2>();
    }
  }
  if (vertex_ >= 0)
    s.vertex_slip_m = (((box * corners_[vertex_]).head<2>() - vertexSimStart_) -
                       ((to.object * corners_[vertex_]).head<2>() - vertexPlanStart_))
                          .norm();

  for (int hand = 0; hand < 2; ++hand) {
    s.hand_force_n[hand] = grasping_ ? loads.hand_force[hand] : 0.0;
    s.hand_torque_nm[hand] = grasping_ ? loads.hand_torque[hand] : 0.0;
  }
  s.torque_ratio = loads.torque_ratio;
  return s;
}

MotionFrame Replay::simulatedFrame(const MotionFrame& to, const SimulationSample& s,
                                   Support touching) const {
  const mjData* d = d_.get();
  MotionFrame out;
  out.t = to.t;
  out.base = bodyPose(d, rootBody_);
  out.q.resize(model_.dof());
  for (const Servo& servo : servos_) out.q[servo.qIndex] = d->qpos[servo.qposAdr];
  out.object = bodyPose(d, boxBody_);
  out.com = Eigen::Vector3d(d->subtree_com[3 * rootBody_], d->subtree_com[3 * rootBody_ + 1],
                            d->subtree_com[3 * rootBody_ + 2]);
  out.zmp = s.has_zmp ? s.zmp : out.com.head<2>();
  out.support = touching;
  out.grasp = to.grasp;
  out.phase = to.phase;
  return out;
}

void Replay::count(const SimulationSample& s, const StepLoads& loads, bool grasped) {
  SimulationResult& r = result_;
  if (s.has_zmp) {
    ++zmpFrames_;
    if (s.zmp_margin_m < 0) ++zmpOutside_;
    r.min_zmp_margin_m = std::min(r.min_zmp_margin_m, s.zmp_margin_m);
  }
  if (grasped) {
    ++graspFrames_;
    if (std::max(loads.hand_force[0], loads.hand_force[1]) > settings_.grasp_max_force_n ||
        std::max(loads.hand_torque[0], loads.hand_torque[1]) > settings_.grasp_max_torque_nm)
      ++handSaturated_;
  }
  if (loads.torque_over) ++torqueSaturated_;
  if (loads.torque_ratio > r.max_torque_ratio) {
    r.max_torque_ratio = loads.torque_ratio;
    r.max_torque_joint = loads.torque_joint;
  }
  r.max_tilt_deg = std::max(r.max_tilt_deg, s.tilt_deg);
  r.max_base_drop_m = std::max(r.max_base_drop_m, s.planned_base_height_m - s.base_height_m);
  r.max_box_position_error_m = std::max(r.max_box_position_error_m, s.box_position_error_m);
  r.max_box_angle_error_deg = std::max(r.max_box_angle_error_deg, s.box_angle_error_deg);
  r.max_foot_slip_m = std::max({r.max_foot_slip_m, s.foot_slip_m[0], s.foot_slip_m[1]});
  r.max_foot_tilt_deg = std::max({r.max_foot_tilt_deg, s.foot_tilt_deg[0], s.foot_tilt_deg[1]});
  r.max_vertex_slip_m = std::max(r.max_vertex_slip_m, s.vertex_slip_m);
  r.max_hand_force_n = std::max({r.max_hand_force_n, s.hand_force_n[0], s.hand_force_n[1]});
  r.max_hand_torque_nm = std::max({r.max_hand_torque_nm, s.hand_torque_nm[0], s.hand_torque_nm[1]});
  r.final_box_position_error_m = s.box_position_error_m;
  r.final_box_angle_error_deg = s.box_angle_error_deg;
}

std::string Replay::failureOf(const SimulationSample& s) const {
  if (s.tilt_deg > settings_.max_tilt_deg)
    return worse("fell: the root link tilts %.1f deg (at most %.1f)", s.tilt_deg,
                 settings_.max_tilt_deg);
  if (s.planned_base_height_m - s.base_height_m > settings_.max_base_drop_m)
    return worse("fell: the root link is %.2f m below its plan (at most %.2f)",
                 s.planned_base_height_m - s.base_height_m, settings_.max_base_drop_m);
  if (s.box_position_error_m > settings_.box_lost_m)
    return worse("the box is lost: %.2f m from its plan (at most %.2f)", s.box_position_error_m,
                 settings_.box_lost_m);
  return {};
}

void Replay::finish() {
  SimulationResult& r = result_;
  if (zmpFrames_ == 0) r.min_zmp_margin_m = 0.0;
  auto fraction = [](int part, int whole) {
    return whole > 0 ? static_cast<double>(part) / whole : 0.0;
  };
  r.zmp_outside_fraction = fraction(zmpOutside_, zmpFrames_);
  r.hand_saturated_fraction = fraction(handSaturated_, graspFrames_);
  r.torque_saturated_fraction = fraction(torqueSaturated_, static_cast<int>(r.samples.size()));
  if (!r.failure.empty()) return;
  r.ok = true;
  if (r.final_box_position_error_m > settings_.goal_position_tol_m ||
      r.final_box_angle_error_deg > settings_.goal_angle_tol_deg) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "the box ends %.3f m and %.1f deg from its goal (at most %.3f m and %.1f deg)",
                  r.final_box_position_error_m, r.final_box_angle_error_deg,
                  settings_.goal_position_tol_m, settings_.goal_angle_tol_deg);
    fail(r.samples.empty() ? motion_.frames.back().t : r.samples.back().t, why);
  }
}

SimulationResult Replay::run(const std::function<bool(double)>& progress) {
  const std::vector<MotionFrame>& frames = motion_.frames;
  const double h = m_->opt.timestep;
  const auto start = std::chrono::steady_clock::now();
  forwardKinematics(model_, frames.front().base, frames.front().q, plannedTo_);
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    const MotionFrame& from = frames[i];
    const MotionFrame& to = frames[i + 1];
    std::swap(plannedFrom_, plannedTo_);
    forwardKinematics(model_, to.base, to.q, plannedTo_);
    if (from.grasp) holdAsPlanned(from, !grasping_);
    // Hands that let go open over grasp_release_s, not at once.
    if (grasping_ && !from.grasp) letGo_ = settings_.grasp_release_s;
    grasping_ = from.grasp;
    if (legs_) correct(i);

    // The frame's physics steps; the sample's loads are the worst over them.
    const double span = to.t - from.t;
    const int steps = std::max(1, static_cast<int>(std::lround(span / h)));
    StepLoads loads;
    for (int step = 0; step < steps; ++step) {
      mju_zero(d_->qfrc_applied, m_->nv);
      driveJoints(from, to, static_cast<double>(step) / steps, loads);
      if (grasping_) {
        holdBox(loads, 1.0);
      } else if (letGo_ > 0.0) {
        holdBox(loads, letGo_ / settings_.grasp_release_s);
        letGo_ -= h;
      }
      mj_step(m_.get(), d_.get());
      if (d_->warning[mjWARN_BADQACC].number > 0 || d_->warning[mjWARN_BADQPOS].number > 0 ||
          d_->warning[mjWARN_BADQVEL].number > 0) {
        fail(from.t + (step + 1) * h, "the physics diverged (MuJoCo reset the state)");
        break;
      }
    }
    if (!result_.failure.empty()) break;

    Support touching = to.support;
    const SimulationSample s = measure(from, to, loads, touching);
    count(s, loads, grasping_);
    result_.samples.push_back(s);
    result_.simulated.frames.push_back(simulatedFrame(to, s, touching));
    result_.simulated_s = to.t - frames.front().t;
    if (const std::string why = failureOf(s); !why.empty()) {
      fail(s.t, why);
      break;
    }
    if (progress && i % 100 == 0 &&
        !progress(static_cast<double>(i) / static_cast<double>(frames.size()))) {
      result_.stopped = true;
      fail(to.t, "stopped");
      break;
    }
  }
  result_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  finish();
  if (progress) progress(1.0);
  return std::move(result_);
}

}  // namespace

std::string mujocoVersion() {
  return mj_versionString();
}

void setMujocoMessageHandlers(void (*warning)(const char*), void (*error)(const char*)) {
  mju_user_warning = warning;
  mju_user_error = error;
}

SimulationResult simulateMotion(const RobotModel& model, const Scene& scene, const Motion& motion,
                                const PhysicsSettings& settings,
                                const std::function<bool(double)>& progress) {
  return Replay(model, scene, motion, settings).run(progress);
}

}  // namespace pivot
