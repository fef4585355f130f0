#include "motion/MotionGenerator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "collision/CollisionWorld.h"
#include "motion/BoxHold.h"
#include "motion/Fixed.h"
#include "robot/Kinematics.h"
#include "robot/Standing.h"

namespace pivot {

namespace {

// Iterations of the first solve, from the standing posture at the waist's height.
constexpr int kInitialIterations = 400;
// The feet and the CoM must come out of every solve this exact, m.
constexpr double kExactTolerance = 1e-7;

std::string poseText(const Pose2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", p.x, p.y, p.yaw);
  return buf;
}

// "segment 2 (transfer)", or "plan" for what belongs to no segment.
std::string segmentLabel(const Plan& plan, int segment) {
  if (segment < 0 || segment >= static_cast<int>(plan.segments.size())) return "plan";
  return "segment " + std::to_string(segment) +
         (plan.segments[static_cast<std::size_t>(segment)].type == PlanSegment::Type::Transfer
              ? " (transfer)"
              : " (transit)");
}

enum class Hands { Free, Reach, Hold, Leave };

// Where the box is during an interval: standing at `fixed` (sequence < 0), or at phase `phase`
// of a pivoting sequence, moving through it (`moving`) or resting at fraction `u`.
struct BoxState {
  int sequence = -1;
  int phase = 0;
  bool moving = false;
  double u = 0.0;
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();
};

// A stretch of the motion with one action: standing (while the box pivots, the hands reach or
// leave) or one step.
struct Interval {
  double t0 = 0.0, t1 = 0.0;
  int segment = -1;
  MotionPhase phase = MotionPhase::Walk;
  Stance stance;  // the feet at t0
  std::optional<Footstep> step;
  BoxState box;
  Hands hands = Hands::Free;
  int contacts = -1;  // index of the sequence whose contact points the hands use
  Eigen::Vector2d zmp0 = Eigen::Vector2d::Zero();  // reference ZMP at t0
};

// The plan cut into intervals; every failure names the segment and why.
class Timeline {
 public:
  Timeline(const Scene& scene, const MotionSettings& settings, const FootprintFree& free)
      : scene_(scene), s_(settings), free_(free) {}

  bool build(const Plan& plan);

  const std::string& message() const { return message_; }
  int failedSegment() const { return failedSegment_; }
  std::vector<Interval> intervals;
  std::vector<PivotingSequence> sequences;
  std::vector<MotionEvent> events;
  int pivots = 0;
  int steps = 0;
  Stance start;

 private:
  bool fail(int segment, const std::string& why) {
    failedSegment_ = segment;
    message_ = segmentLabel(*plan_, segment) + ": " + why;
    return false;
  }
  // Appends the next interval, from now until `t1`, in the current stance.
  Interval& append(double t1, MotionPhase phase, Hands hands, const BoxState& box) {
    Interval& in = intervals.emplace_back();
    in.t0 = now_;
    in.t1 = t1;
    in.segment = segment_;
    in.phase = phase;
    in.stance = stance_;
    in.box = box;
    in.hands = hands;
    in.contacts = contacts_;
    return in;
  }
  void stand(double duration, MotionPhase phase, Hands hands, const BoxState& box) {
    now_ = append(now_ + duration, phase, hands, box).t1;
  }
  bool walk(const FootstepPlan& fp, MotionPhase phase, Hands hands, const BoxState& box,
            const std::string& what) {
    if (!fp.ok) return fail(segment_, what + ": " + fp.message);
    for (const Footstep& step : fp.steps) {
      Interval& in = append(now_ + s_.footsteps.double_support_s + s_.footsteps.single_support_s,
                            phase, hands, box);
      in.step = step;
      const double end = in.t1;
      // The event is the lift-off, after the ZMP has moved onto the stance foot.
      events.push_back({now_ + s_.footsteps.double_support_s, MotionEventType::Step,
                        "segment " + std::to_string(segment_) + ": " + footName(step.foot) +
                            " foot to " + poseText(step.to)});
      stance_.foot(step.foot) = step.to;
      now_ = end;
      ++steps;
    }
    return true;
  }
  bool walkTo(const Pose2& target, MotionPhase phase, Hands hands, const BoxState& box,
              const std::string& what) {
    return walk(stepsTo(stance_, target, s_.footsteps), phase, hands, box, what);
  }
  bool far(const Pose2& target) const {
    const Pose2 c = stanceCenter(stance_);
    return planarDistance(c, target) >= s_.step_trigger_m ||
           angleDistance(c, target) >= s_.step_trigger_rad;
  }
  Pose2 hold(const Pose2& robot) const { return compose(robot, {s_.hold_offset, 0.0, 0.0}); }
  Pose2 robotForEdge(const Pose2& edge) const {
    return compose(edge, inverse(edgeInRobotFrame(scene_.robot)));
  }
  bool transfer(const PlanSegment& planned);
  bool transit(const PlanSegment& planned);

  const Scene& scene_;
  const MotionSettings& s_;
  const FootprintFree& free_;
  std::string message_;
  int failedSegment_ = -1;
  const Plan* plan_ = nullptr;
  double now_ = 0.0;
  int segment_ = -1;
  int contacts_ = -1;
  Stance stance_;
  BoxState box_;  // where the box stands between transfers
  bool boxKnown_ = false;
};

bool Timeline::transfer(const PlanSegment& planned) {
  PlanSegment seg = planned;
  if (seg.samples.empty()) return fail(segment_, "no samples");
  if (boxKnown_) {
    // Pivot from where the last transfer really left the box (within its final tolerance of
    // the plan), so the box never jumps while nobody holds it.
    PlanSample& first = seg.samples.front();
    first.object = flatBoxPose(
        boxPoseAt(sequences[static_cast<std::size_t>(box_.sequence)], box_.phase, box_.u),
        scene_.object_sx, scene_.object_sy, scene_.object_sz);
    first.edge = edgePoseForGrasp(scene_, first.object, seg.grasp);
    first.robot = robotPoseForGrasp(scene_, first.object, seg.grasp);
  }
  PivotingSequence seq = planPivoting(scene_, seg, free_, s_.pivoting);
  if (!seq.ok) return fail(segment_, seq.message);
  sequences.push_back(std::move(seq));
  const int index = static_cast<int>(sequences.size()) - 1;
  const PivotingSequence& sq = sequences.back();
  const int n = sq.pivotCount();
  auto resting = [&](int phase, double u) {
    BoxState b;
    b.sequence = index;
    b.phase = phase;
    b.u = u;
    return b;
  };
  auto moving = [&](int phase) {
    BoxState b = resting(phase, 0.0);
    b.moving = true;
    return b;
  };

  // Step up to the box, grasp it, tilt it.
  contacts_ = -1;
  if (!walkTo(hold(seg.samples.front().robot), MotionPhase::Walk, Hands::Free, resting(0, 0.0),
              "stepping up to the box"))
    return false;
  contacts_ = index;
  events.push_back(
      {now_, MotionEventType::Grasp,
       "segment " + std::to_string(segment_) + ": grasp " + std::to_string(seg.grasp)});
  stand(s_.hands_time_s, MotionPhase::Grasp, Hands::Reach, resting(0, 0.0));
  stand(s_.tilt_time_s, MotionPhase::Pivot, Hands::Hold, moving(0));

  for (int i = 0; i < n; ++i) {
    const Pivot& p = sq.pivots[static_cast<std::size_t>(i)];
    const double duration =
        std::max(s_.min_pivot_time_s,
                 s_.pivot_time_s * std::abs(p.angle) / std::max(1e-9, s_.pivoting.max_angle));
    // Where the robot stands for the box halfway through the pivot: the edge's yaw there is the
    // path's heading, without the pivots' swing.
    const Pose2 target = hold(robotForEdge(interpolateLinear(p.edgeBefore, p.edgeAfter, 0.5)));
    // A box coming towards the robot (pulled) needs the step first, one going away after.
    const bool towards = relative(stanceCenter(stance_), target).x < 0.0;
    if (towards && far(target) &&
        !walkTo(target, MotionPhase::Step, Hands::Hold, resting(i, 1.0),
                "stepping back before pivot " + std::to_string(i + 1)))
      return false;
    events.push_back({now_, MotionEventType::Pivot,
                      "segment " + std::to_string(segment_) + ": pivot " + std::to_string(i + 1) +
                          " of " + std::to_string(n) + " about the " +
                          (p.vertex == 0 ? "left" : "right") + " vertex by " + fixed(p.angle, 3) +
                          " rad"});
    stand(duration, MotionPhase::Pivot, Hands::Hold, moving(i + 1));
    ++pivots;
    if (!towards && far(target) &&
        !walkTo(target, MotionPhase::Step, Hands::Hold, resting(i + 1, 1.0),
                "stepping after pivot " + std::to_string(i + 1)))
      return false;
  }
  stand(s_.tilt_time_s, MotionPhase::Pivot, Hands::Hold, moving(n + 1));
  const Pose2 last = hold(robotForEdge(sq.end_edge));
  if (far(last) && !walkTo(last, MotionPhase::Step, Hands::Hold, resting(n + 1, 1.0),
                           "stepping to the segment's end"))
    return false;
  events.push_back(
      {now_, MotionEventType::Release,
       "segment " + std::to_string(segment_) + ": release grasp " + std::to_string(seg.grasp)});
  stand(s_.hands_time_s, MotionPhase::Release, Hands::Leave, resting(n + 1, 1.0));
  contacts_ = -1;
  box_ = resting(n + 1, 1.0);
  boxKnown_ = true;
  return true;
}

bool Timeline::transit(const PlanSegment& seg) {
  if (seg.samples.empty()) return fail(segment_, "no samples");
  // From where the feet are to the walk's start, then the walk.
  std::vector<Pose2> path;
  const Pose2 from = stanceCenter(stance_);
  const Pose2& first = seg.samples.front().robot;
  const int lead = std::max(
      1, static_cast<int>(
             std::ceil(std::max(planarDistance(from, first), angleDistance(from, first)) / 0.01)));
  for (int i = 0; i < lead; ++i)
    path.push_back(interpolateLinear(from, first, static_cast<double>(i) / lead));
  for (const PlanSample& sample : seg.samples) path.push_back(sample.robot);
  return walk(stepsAlong(stance_, path, s_.footsteps), MotionPhase::Walk, Hands::Free, box_,
              "walking");
}

bool Timeline::build(const Plan& plan) {
  plan_ = &plan;
  if (plan.status != PlanStatus::Solved)
    return fail(-1, std::string("the plan is not solved (") + statusName(plan.status) + ")");
  if (plan.segments.empty() || plan.segments.front().samples.empty())
    return fail(-1, "the plan has no segments");
  const PlanSample& first = plan.segments.front().samples.front();
  stance_ = stanceAt(first.robot, s_.footsteps);
  start = stance_;
  box_.fixed = Eigen::Isometry3d::Identity();
  box_.fixed.translation() = Eigen::Vector3d(first.object.x, first.object.y, scene_.object_sz / 2);
  box_.fixed.linear() =
      Eigen::AngleAxisd(first.object.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  segment_ = 0;
  stand(s_.rest_time_s, MotionPhase::Walk, Hands::Free, box_);
  for (int i = 0; i < static_cast<int>(plan.segments.size()); ++i) {
    segment_ = i;
    const PlanSegment& seg = plan.segments[static_cast<std::size_t>(i)];
    const bool ok = seg.type == PlanSegment::Type::Transfer ? transfer(seg) : transit(seg);
    if (!ok) return false;
  }
  stand(s_.rest_time_s, MotionPhase::Release, Hands::Free, box_);
  return true;
}

// Sole centre of a foot, and the feet's midpoint.
Eigen::Vector2d xy(const Pose2& p) {
  return {p.x, p.y};
}

Eigen::Vector2d zmpAt(const Interval& in, double t, const FootstepSettings& fs) {
  const double tau = t - in.t0;
  if (in.step) {
    // On the stance sole, towards the swinging foot's side (its left for the right foot).
    const Foot standing = otherFoot(in.step->foot);
    const Pose2& sole = in.stance.foot(standing);
    const double side = standing == Foot::Right ? 1.0 : -1.0;
    const Eigen::Vector2d stance =
        xy(sole) + side * fs.zmp_inward * Eigen::Vector2d(-std::sin(sole.yaw), std::cos(sole.yaw));
    return in.zmp0 + smoothStep(tau / fs.double_support_s) * (stance - in.zmp0);
  }
  const Eigen::Vector2d mid = (xy(in.stance.left) + xy(in.stance.right)) / 2.0;
  return in.zmp0 + smoothStep(tau / fs.settle_s) * (mid - in.zmp0);
}

// The CoM's height: the walking one with the hands free, the holding one with the hands at the
// box, changing while the hands reach and leave (the robot stands then).
double comHeight(const Interval& in, double tau, const RobotProfile& robot) {
  const double walking = robot.walking_com_height, holding = robot.holding_com_height;
  const double u = smoothStep(std::clamp(tau / (in.t1 - in.t0), 0.0, 1.0));
  switch (in.hands) {
    case Hands::Free:
      return walking;
    case Hands::Reach:
      return walking + u * (holding - walking);
    case Hands::Hold:
      return holding;
    case Hands::Leave:
      return holding + u * (walking - holding);
  }
  return holding;
}

// The box's pose `tau` seconds into an interval.
Eigen::Isometry3d boxPoseIn(const Interval& in, double tau,
                            const std::vector<PivotingSequence>& sequences) {
  const BoxState& b = in.box;
  if (b.sequence < 0) return b.fixed;
  const double u = b.moving ? smoothStep(tau / (in.t1 - in.t0)) : b.u;
  return boxPoseAt(sequences[static_cast<std::size_t>(b.sequence)], b.phase, u);
}

// Where the hands press on the box and the force they apply to it (BoxHold), while they hold
// it in this interval.
struct HandPress {
  std::array<Eigen::Vector3d, 2> points{};
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

std::optional<HandPress> handPress(const Interval& in, const Eigen::Isometry3d& object,
                                   const std::array<Eigen::Vector3d, 2>& points, const Scene& scene,
                                   double gravity) {
  if (in.hands != Hands::Hold || scene.object_mass <= 0.0) return std::nullopt;
  const Eigen::Vector3d size(scene.object_sx, scene.object_sy, scene.object_sz);
  return HandPress{points, holdingForce(object, size, scene.object_mass,
                                        (points[0] + points[1]) / 2.0, gravity)};
}

// `settings` with the robot's figures the generator uses through them: the sole rectangle and
// step width of its gait, the holding CoM height of its cart-table model.
MotionSettings withRobotFigures(MotionSettings settings, const RobotProfile& robot) {
  settings.footsteps.sole_length = robot.sole_length;
  settings.footsteps.sole_width = robot.sole_width;
  settings.footsteps.step_width = robot.step_width;
  settings.zmp.com_height = robot.holding_com_height;
  return settings;
}

}  // namespace

HandContacts handContacts(const PivotingSequence& sequence, const MotionSettings& settings,
                          const RobotProfile& robot) {
  // In the edge frame the box spans x in [x0, x0 + depth] and y in [-width/2, width/2]; its side
  // faces are y = +-width/2.
  const double x0 = sequence.vertices[0].x();
  const double halfWidth = (sequence.vertices[0] - sequence.vertices[1]).norm() / 2.0;
  const double ys[2] = {sequence.vertices[0].y(), sequence.vertices[1].y()};
  const Eigen::Isometry3d box0 =
      boxPoseTilted({0.0, 0.0, 0.0}, sequence.object_in_edge, x0, sequence.object_height, 0.0);
  const Eigen::Isometry3d inEdge = box0.inverse();
  HandContacts c;
  for (int h = 0; h < 2; ++h) {
    const double side = ys[h] > 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d point(x0 + settings.contact_inset, side * halfWidth,
                                robot.contact_height);
    c.points[static_cast<std::size_t>(h)] = inEdge * point;
    c.normals[static_cast<std::size_t>(h)] = inEdge.linear() * Eigen::Vector3d(0.0, -side, 0.0);
  }
  c.face = inEdge * Eigen::Vector3d(x0, 0.0, sequence.object_height / 2.0);
  c.face_normal = inEdge.linear() * Eigen::Vector3d(-1.0, 0.0, 0.0);
  return c;
}

MotionResult generateMotion(const Scene& scene, const Plan& plan, const RobotModel& model,
                            const CollisionWorld& world, const MotionSettings& given,
                            const MotionProgress& progress) {
  const auto clockStart = std::chrono::steady_clock::now();
  MotionResult result;
  const RobotProfile& profile = profileOf(model);
  const MotionSettings settings = withRobotFigures(given, profile);
  const FootstepSettings& fs = settings.footsteps;
  auto failed = [&](int segment, std::string why) {
    result.ok = false;
    result.failed_segment = segment;
    result.message = std::move(why);
    return result;
  };
  if (!(settings.dt > 0.0)) return failed(-1, "the frame period must be > 0");

  // 1. Intervals: pivots, steps, grasps and releases, one after the other.
  const FootprintFree free = boxFootprintFree(world, scene);
  Timeline timeline(scene, settings, free);
  if (!timeline.build(plan)) return failed(timeline.failedSegment(), timeline.message());
  std::vector<Interval>& intervals = timeline.intervals;
  std::vector<HandContacts> contacts;
  for (const PivotingSequence& seq : timeline.sequences)
    contacts.push_back(handContacts(seq, settings, profile));

  // 2. The reference ZMP every control period, and the CoM that follows it.
  intervals.front().zmp0 = (xy(timeline.start.left) + xy(timeline.start.right)) / 2.0;
  for (std::size_t i = 1; i < intervals.size(); ++i)
    intervals[i].zmp0 = zmpAt(intervals[i - 1], intervals[i - 1].t1, fs);
  const double duration = intervals.back().t1;
  const double period = settings.zmp.period;
  const int periods = static_cast<int>(std::ceil(duration / period)) + 2;
  std::vector<Eigen::Vector2d> reference(static_cast<std::size_t>(periods));
  // The cart-table model of the walking height while the hands are free, of the holding one
  // while they are at the box: it changes where the robot stands, reaching or leaving.
  std::vector<int> heightModel(static_cast<std::size_t>(periods));
  // Progress: the reference and the CoM a tenth of the work, the frames most, the checks the
  // rest (as measured on two_passages).
  bool stopped = false;
  const auto share = [&](double from, double to) {
    return [&, from, to](double done) {
      stopped = stopped || (progress && !progress(from + (to - from) * done));
      return !stopped;
    };
  };
  const auto referenceShare = share(0.0, 0.04);
  {
    std::size_t k = 0;
    for (int i = 0; i < periods; ++i) {
      if (i % 4096 == 0 && !referenceShare(static_cast<double>(i) / periods)) break;
      const double t = i * period;
      while (k + 1 < intervals.size() && t >= intervals[k].t1) ++k;
      const double tk = std::min(t, intervals[k].t1);
      reference[static_cast<std::size_t>(i)] = zmpAt(intervals[k], tk, fs);
      // Holding the box, the hands' forces move the ZMP: the CoM's ZMP goes where the whole
      // robot's then stays on the reference.
      const Interval& in = intervals[k];
      if (in.hands == Hands::Hold && in.contacts >= 0) {
        const Eigen::Isometry3d object = boxPoseIn(in, tk - in.t0, timeline.sequences);
        const HandContacts& hc = contacts[static_cast<std::size_t>(in.contacts)];
        if (const auto press = handPress(in, object, {object * hc.points[0], object * hc.points[1]},
                                         scene, settings.zmp.gravity))
          reference[static_cast<std::size_t>(i)] =
              cartZmpFor(reference[static_cast<std::size_t>(i)], model.totalMass(), press->points,
                         press->force, settings.zmp.gravity);
      }
      heightModel[static_cast<std::size_t>(i)] = intervals[k].hands == Hands::Free ? 1 : 0;
    }
  }
  ZmpPreviewSettings walkingZmp = settings.zmp;
  walkingZmp.com_height = profile.walking_com_height;
  const ZmpPreviewController holdingPreview(settings.zmp), walkingPreview(walkingZmp);
  const ZmpTrack track =
      stopped ? ZmpTrack{}
              : trackWithHeights({&holdingPreview, &walkingPreview}, heightModel, reference,
                                 intervals.front().zmp0, share(0.04, 0.1));
  if (stopped) {
    result.stopped = true;
    return failed(-1, "stopped");
  }

  // 3. Every frame by the prioritized IK, warm-started from the frame before.
  // The profile's locked joints (a head that only looks, grippers closed on the box by force)
  // stay at their standing values.
  const Eigen::VectorXd& halfSitting = profile.standing;
  WholeBodyIk ik(model, halfSitting, profile.locked, settings.ik);
  // The feet, the CoM and the upright waist fix the legs; the posture is the upper body's.
  Eigen::VectorXd postureWeights = Eigen::VectorXd::Ones(model.dof());
  for (int j : profile.legs) postureWeights[j] = 0.0;
  ik.setPostureWeights(postureWeights);
  Eigen::VectorXd costs = Eigen::VectorXd::Ones(model.dof());
  if (profile.chest_yaw >= 0) costs[profile.chest_yaw] = settings.chest_yaw_cost;
  if (profile.chest_pitch >= 0) costs[profile.chest_pitch] = settings.chest_pitch_cost;
  ik.setJointCosts(costs);
  const std::array<int, 4>& links = ik.frameLinks();
  std::vector<std::optional<HandPress>> presses;  // per frame

  Motion& motion = result.motion;
  motion.robot = scene.robot.model;
  motion.profile = scene.robot.profile;
  const auto name = [&](int link) { return model.links()[static_cast<std::size_t>(link)].name; };
  motion.links = {name(profile.soles[0]), name(profile.soles[1]), name(profile.hands[0]),
                  name(profile.hands[1])};
  motion.dt = settings.dt;
  motion.box_mass_kg = scene.object_mass;
  motion.joint_names = model.jointNames();
  motion.events = timeline.events;
  const int frameCount = static_cast<int>(std::floor(duration / settings.dt + 1e-9)) + 1;
  motion.frames.reserve(static_cast<std::size_t>(frameCount));
  presses.reserve(static_cast<std::size_t>(frameCount));

  Eigen::Isometry3d base = solePose(stanceCenter(timeline.start));
  base.translation().z() = profile.waist_height;
  Eigen::VectorXd q = halfSitting;
  // Free hands hang below the shoulders, in the waist's frame: inside the walking footprint
  // (half-sitting's shoulder roll would hold the wrists out over its edge).
  std::array<Eigen::Vector3d, 2> restInWaist{};
  const std::array<int, 2>& shoulders = profile.shoulders;
  std::array<Eigen::Vector3d, 2> handStart{};  // where a reach or a leave began
  std::size_t cursor = 0;
  std::size_t startedInterval = static_cast<std::size_t>(-1);
  WholeBodyTargets targets;
  targets.posture = halfSitting;
  // Kept clear while the hands are at the box: the elbows of the chest, the knees and wrists of
  // the box.
  const int chest = profile.chest;
  const std::array<int, 2>& elbows = profile.elbows;
  const std::array<int, 2>& wrists = profile.wrists;
  const std::array<int, 2>& knees = profile.knees;
  for (int i = 0; i < frameCount; ++i) {
    if (i % 100 == 0 && !share(0.1, 0.78)(static_cast<double>(i) / frameCount)) {
      result.stopped = true;
      return failed(-1, "stopped");
    }
    const double t = i * settings.dt;
    while (cursor + 1 < intervals.size() && t >= intervals[cursor].t1) ++cursor;
    const Interval& in = intervals[cursor];
    const double tau = t - in.t0;

    // Feet.
    Stance feet = in.stance;
    targets.support = {true, true};
    Support support = Support::Double;
    if (in.step && tau >= fs.double_support_s) {
      const double u = (tau - fs.double_support_s) / fs.single_support_s;
      const Eigen::Isometry3d swing = swingFootPose(*in.step, u, fs);
      const int f = static_cast<int>(in.step->foot);
      targets.support[static_cast<std::size_t>(f)] = false;
      support = in.step->foot == Foot::Left ? Support::Right : Support::Left;
      targets.feet[static_cast<std::size_t>(f)] = swing;
      targets.feet[static_cast<std::size_t>(1 - f)] =
          solePose(in.stance.foot(otherFoot(in.step->foot)));
      feet.foot(in.step->foot) = floorPose(swing);
    } else {
      targets.feet = {solePose(in.stance.left), solePose(in.stance.right)};
    }
    targets.waist_yaw = stanceCenter(feet).yaw;

    // CoM: the cart-table state between control periods, integrated exactly (constant jerk).
    const std::size_t k =
        std::min(track.com.size() - 1, static_cast<std::size_t>(std::floor(t / period + 1e-9)));
    const double d = t - static_cast<double>(k) * period;
    const Eigen::Vector2d c = track.com[k].head<2>() + track.velocity[k] * d +
                              track.acceleration[k] * (d * d / 2.0) +
                              track.jerk[k] * (d * d * d / 6.0);
    targets.com = Eigen::Vector3d(c.x(), c.y(), comHeight(in, tau, profile));

    // Box and hands.
    const Eigen::Isometry3d object = boxPoseIn(in, tau, timeline.sequences);
    if (cursor != startedInterval) {
      startedInterval = cursor;
      for (int h = 0; h < 2; ++h)
        handStart[static_cast<std::size_t>(h)] =
            ik.linkPoses().empty() ? Eigen::Vector3d::Zero()
                                   : Eigen::Vector3d(ik.linkPoses()[links[2 + h]].translation());
    }
    targets.clearances.clear();
    for (int h = 0; h < 2; ++h) {
      auto& hand = targets.hands[static_cast<std::size_t>(h)];
      auto& normal = targets.palm_normals[static_cast<std::size_t>(h)];
      hand.reset();
      normal.reset();
      if (in.hands == Hands::Free || in.contacts < 0) {
        if (i > 0) hand = base * restInWaist[static_cast<std::size_t>(h)];
        continue;
      }
      // The elbow out from the chest's mid-plane (left: +y, right: -y).
      if (chest >= 0 && elbows[static_cast<std::size_t>(h)] >= 0)
        targets.clearances.push_back(
            LinkClearance{elbows[static_cast<std::size_t>(h)], chest, Eigen::Vector3d::Zero(),
                          Eigen::Vector3d(0.0, h == 0 ? 1.0 : -1.0, 0.0), profile.elbow_clearance});
      const HandContacts& hc = contacts[static_cast<std::size_t>(in.contacts)];
      const Eigen::Vector3d point = object * hc.points[static_cast<std::size_t>(h)];
      const Eigen::Vector3d inward = object.linear() * hc.normals[static_cast<std::size_t>(h)];
      const Eigen::Vector3d away = point - settings.hand_clearance * inward;
      // The knee out of the grasped face, the wrist outside the face the palm is on.
      if (knees[static_cast<std::size_t>(h)] >= 0)
        targets.clearances.push_back(
            LinkClearance{knees[static_cast<std::size_t>(h)], -1, object * hc.face,
                          object.linear() * hc.face_normal, profile.knee_clearance});
      if (wrists[static_cast<std::size_t>(h)] >= 0)
        targets.clearances.push_back(LinkClearance{wrists[static_cast<std::size_t>(h)], -1, point,
                                                   -inward, profile.wrist_clearance});
      const Eigen::Vector3d rest = base * restInWaist[static_cast<std::size_t>(h)];
      const double u = std::clamp(tau / (in.t1 - in.t0), 0.0, 1.0);
      if (in.hands == Hands::Hold) {
        hand = point;
        normal = inward;
      } else if (in.hands == Hands::Reach) {
        const Eigen::Vector3d& from = handStart[static_cast<std::size_t>(h)];
        hand = u < 0.5 ? Eigen::Vector3d(from + smoothStep(2.0 * u) * (away - from))
                       : Eigen::Vector3d(away + smoothStep(2.0 * u - 1.0) * (point - away));
        normal = inward;
      } else {
        const Eigen::Vector3d& from = handStart[static_cast<std::size_t>(h)];
        hand = u < 0.5 ? Eigen::Vector3d(from + smoothStep(2.0 * u) * (away - from))
                       : Eigen::Vector3d(away + smoothStep(2.0 * u - 1.0) * (rest - away));
        normal = inward;
      }
    }

    WholeBodyIkReport r =
        ik.solve(targets, base, q, i == 0 ? kInitialIterations : 0, i == 0 ? 0.0 : settings.dt);
    if (i == 0) {
      // The free hands' rest places, from the converged standing posture.
      const Eigen::Isometry3d toWaist = base.inverse();
      for (int h = 0; h < 2; ++h) {
        const int hand = links[2 + h];
        const int joint = model.links()[static_cast<std::size_t>(hand)].parentJoint;
        Eigen::Vector3d& rest = restInWaist[static_cast<std::size_t>(h)];
        rest = toWaist * ik.linkPoses()[hand].translation();
        if (joint < 0 || shoulders[static_cast<std::size_t>(h)] < 0) continue;
        const int wrist = model.joints()[static_cast<std::size_t>(joint)].parentLink;
        rest.y() -=
            (toWaist * ik.linkPoses()[wrist].translation()).y() -
            (toWaist * ik.linkPoses()[shoulders[static_cast<std::size_t>(h)]].translation()).y();
      }
      // The first frame already holds the free hands at their rest places: otherwise the arms
      // would swing there at full joint speed in the next frames, jerking the whole body.
      bool moved = false;
      for (int h = 0; h < 2; ++h)
        if (!targets.hands[static_cast<std::size_t>(h)] &&
            (in.hands == Hands::Free || in.contacts < 0)) {
          targets.hands[static_cast<std::size_t>(h)] =
              base * restInWaist[static_cast<std::size_t>(h)];
          moved = true;
        }
      if (moved) r = ik.solve(targets, base, q, kInitialIterations, 0.0);
    }
    // The IK's shortfalls, said as what the robot cannot do.
    const std::string where = segmentLabel(plan, in.segment) + ": t = " + fixed(t, 2) + " s: ";
    if (r.feet_error > kExactTolerance)
      return failed(in.segment, where + "the feet cannot be placed (" +
                                    fixed(r.feet_error * 1000.0, 2) + " mm off)");
    if (r.com_error > kExactTolerance)
      return failed(in.segment, where + "the centre of mass cannot follow its trajectory (" +
                                    fixed(r.com_error * 1000.0, 2) + " mm off)");
    if (in.hands == Hands::Hold) {
      const double worst = std::max(r.hand_error[0], r.hand_error[1]);
      if (worst > settings.checks.hand_tolerance_m)
        return failed(in.segment, where + "the " +
                                      (r.hand_error[0] >= r.hand_error[1] ? "left" : "right") +
                                      " hand cannot reach its contact point on the box (" +
                                      fixed(worst * 100.0, 1) + " cm away)");
    }

    // The box's forces in the frame's ZMP, where the hands are (as the checks see them).
    presses.push_back(
        handPress(in, object,
                  {ik.linkPoses()[links[2]].translation(), ik.linkPoses()[links[3]].translation()},
                  scene, settings.zmp.gravity));

    MotionFrame frame;
    frame.t = t;
    frame.base = base;
    frame.q = q;
    frame.object = object;
    frame.com = centerOfMass(model, ik.linkPoses());
    frame.support = support;
    frame.grasp = in.hands == Hands::Hold;
    frame.phase = in.phase;
    motion.frames.push_back(std::move(frame));
  }

  // 4. The ZMP the frames' CoM makes, then every check.
  std::vector<Eigen::Vector3d> coms;
  coms.reserve(motion.frames.size());
  for (const MotionFrame& f : motion.frames) coms.push_back(f.com);
  const std::vector<Eigen::Vector2d> zmp = cartTableZmp(coms, settings.dt, settings.zmp.gravity);
  for (std::size_t i = 0; i < zmp.size(); ++i)
    motion.frames[i].zmp = presses[i] ? zmpWithHands(zmp[i], model.totalMass(), presses[i]->points,
                                                     presses[i]->force, settings.zmp.gravity)
                                      : zmp[i];

  result.checks = checkMotion(scene, world, model, motion, settings.checks, share(0.78, 1.0));
  if (stopped) {
    result.stopped = true;
    return failed(-1, "stopped");
  }
  MotionSummary& summary = motion.summary;
  summary.duration_s = motion.frames.back().t;
  summary.pivots = timeline.pivots;
  summary.steps = timeline.steps;
  summary.max_hand_error_m = result.checks.max_hand_error_m;
  summary.min_zmp_margin_m = result.checks.min_zmp_margin_m;
  summary.joint_limit_violations = result.checks.joint_limit_violations;
  summary.link_obstacle_contact_frames = result.checks.obstacle_contacts.frames;
  summary.link_box_contact_frames = result.checks.box_contacts.frames;
  summary.self_contact_frames = result.checks.self_contacts.frames;
  summary.generation_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart).count();
  if (!result.checks.ok) {
    const int frame = std::max(0, result.checks.frame);
    std::size_t k = 0;
    const double t = motion.frames[static_cast<std::size_t>(frame)].t;
    while (k + 1 < intervals.size() && t >= intervals[k].t1) ++k;
    const int segment = intervals[k].segment;
    return failed(segment, segmentLabel(plan, segment) +
                               ": the motion fails its checks: " + result.checks.message);
  }
  result.ok = true;
  return result;
}

}  // namespace pivot
