#include "motion/WholeBodyIk.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "error/InputError.h"
#include "robot/Standing.h"

namespace pivot {

namespace {

// Singular values below this (squared, of a level's projected Jacobian) carry no direction:
// the level is rank deficient there and keeps that part of the null space.
constexpr double kRankEpsilon2 = 1e-14;

Eigen::Vector3d rotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.angle() * aa.axis();
}

// The rotation vector turning unit vector `from` to within `cone` rad of unit vector `to`.
Eigen::Vector3d alignmentError(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               double cone) {
  const Eigen::Vector3d axis = from.cross(to);
  const double s = axis.norm();
  if (s < 1e-12) return Eigen::Vector3d::Zero();
  const double angle = std::atan2(s, from.dot(to));
  return std::max(0.0, angle - cone) * axis / s;
}

}  // namespace

WholeBodyIk::WholeBodyIk(const RobotModel& model, const Eigen::VectorXd& halfSitting,
                         std::vector<int> locked, const WholeBodyIkSettings& settings)
    : model_(model), halfSitting_(halfSitting), settings_(settings) {
  const RobotProfile& profile = profileOf(model);
  frames_ = {profile.soles[0], profile.soles[1], profile.hands[0], profile.hands[1]};
  palmNormals_ = {profile.palmNormal(0), profile.palmNormal(1)};
  if (halfSitting_.size() != model.dof())
    throw InputError("whole-body IK: the reference posture has " +
                     std::to_string(halfSitting_.size()) + " values for " +
                     std::to_string(model.dof()) + " joints");
  lockedMask_.assign(static_cast<std::size_t>(model.dof()), false);
  for (int j : locked)
    if (j >= 0 && j < model.dof()) lockedMask_[static_cast<std::size_t>(j)] = true;
  postureWeights_ = Eigen::VectorXd::Ones(model.dof());
  columnScale_ = Eigen::VectorXd::Ones(kBaseColumns + model.dof());
  lower_ = model.lowerLimits().array() + settings_.limit_margin;
  upper_ = model.upperLimits().array() - settings_.limit_margin;
  speed_ = Eigen::VectorXd::Constant(model.dof(), std::numeric_limits<double>::infinity());
  for (const RobotJoint& joint : model.joints())
    if (joint.qIndex >= 0 && joint.velocity > 0.0)
      speed_[joint.qIndex] = settings_.velocity_scale * joint.velocity;
  const int n = kBaseColumns + model.dof();
  projector_.resize(n, n);
  dq_.resize(n);
  rows_.resize(0, n);
}

void WholeBodyIk::addLevel(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                           const Eigen::Ref<const Eigen::VectorXd>& error, double damping) {
  const int m = static_cast<int>(jacobian.rows());
  if (m == 0) return;
  // The level's Jacobian in the weighted variables (x = W^1/2 dq), restricted to what the
  // levels above left free.
  scaled_ = jacobian * columnScale_.asDiagonal();
  reduced_.noalias() = scaled_ * projector_;
  const Eigen::VectorXd residual = error - jacobian * dq_;
  const Eigen::MatrixXd gram = reduced_ * reduced_.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd& s2 = eig.eigenvalues();
  const Eigen::MatrixXd& u = eig.eigenvectors();
  const double lambda2 = damping * damping;
  for (int i = 0; i < m; ++i) {
    if (!(s2[i] > kRankEpsilon2)) continue;
    const double s = std::sqrt(s2[i]);
    // Right singular vector of the reduced Jacobian.
    const Eigen::VectorXd v = reduced_.transpose() * u.col(i) / s;
    dq_ += columnScale_.cwiseProduct(v) * (s / (s2[i] + lambda2) * u.col(i).dot(residual));
    projector_.noalias() -= v * v.transpose();
  }
}

void WholeBodyIk::iterate(const WholeBodyTargets& t, Eigen::Isometry3d& base, Eigen::VectorXd& q,
                          bool exactOnly, WholeBodyIkReport& report) {
  const int dof = model_.dof();
  const int n = kBaseColumns + dof;
  forwardKinematics(model_, base, q, poses_);

  // Task rows and errors, level by level.
  struct Level {
    int first = 0, rows = 0;
    double damping = 0.0;
  };
  std::array<Level, 5> levels{};
  int total = 0;
  for (int foot = 0; foot < 2; ++foot)
    if (t.feet[static_cast<std::size_t>(foot)]) total += 6;
  total += 3 + 6 + 9 + static_cast<int>(t.clearances.size());
  if (rows_.rows() < total) rows_.resize(total, n);
  if (errors_.size() < total) errors_.resize(total);
  int row = 0;
  auto begin = [&](int level, double damping) {
    levels[static_cast<std::size_t>(level)] = {row, 0, damping};
  };
  auto end = [&](int level) {
    levels[static_cast<std::size_t>(level)].rows =
        row - levels[static_cast<std::size_t>(level)].first;
  };

  report.feet_error = 0.0;
  auto addFoot = [&](int foot) {
    const int link = frames_[static_cast<std::size_t>(foot)];
    const Eigen::Isometry3d& target = *t.feet[static_cast<std::size_t>(foot)];
    frameJacobian(model_, poses_, link, Eigen::Vector3d::Zero(), frameJ_);
    rows_.middleRows(row, 6) = frameJ_;
    errors_.segment<3>(row) = target.translation() - poses_[link].translation();
    errors_.segment<3>(row + 3) = rotationError(target.linear(), poses_[link].linear());
    report.feet_error = std::max(
        {report.feet_error, errors_.segment<3>(row).norm(), errors_.segment<3>(row + 3).norm()});
    row += 6;
  };
  begin(0, settings_.damping_exact);
  for (int foot = 0; foot < 2; ++foot)
    if (t.feet[static_cast<std::size_t>(foot)] && t.support[static_cast<std::size_t>(foot)])
      addFoot(foot);
  end(0);
  begin(1, settings_.damping_exact);
  for (int foot = 0; foot < 2; ++foot)
    if (t.feet[static_cast<std::size_t>(foot)] && !t.support[static_cast<std::size_t>(foot)])
      addFoot(foot);
  end(1);

  begin(2, settings_.damping_exact);
  comJacobian(model_, poses_, comJ_);
  rows_.middleRows(row, 3) = comJ_;
  errors_.segment<3>(row) = t.com - centerOfMass(model_, poses_);
  report.com_error = errors_.segment<3>(row).norm();
  row += 3;
  end(2);

  if (!exactOnly) {
    begin(3, settings_.damping_hands);
    for (int hand = 0; hand < 2; ++hand) {
      report.hand_error[static_cast<std::size_t>(hand)] = 0.0;
      if (!t.hands[static_cast<std::size_t>(hand)]) continue;
      const int link = frames_[static_cast<std::size_t>(2 + hand)];
      frameJacobian(model_, poses_, link, Eigen::Vector3d::Zero(), frameJ_);
      rows_.middleRows(row, 3) = frameJ_.topRows<3>();
      errors_.segment<3>(row) =
          *t.hands[static_cast<std::size_t>(hand)] - poses_[link].translation();
      report.hand_error[static_cast<std::size_t>(hand)] = errors_.segment<3>(row).norm();
      row += 3;
    }
    end(3);

    begin(4, settings_.damping_soft);
    rows_.middleRows(row, 3).setZero();
    rows_.block(row, 3, 3, 3).setIdentity();
    errors_.segment<3>(row) =
        settings_.orientation_gain *
        rotationError(Eigen::AngleAxisd(t.waist_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                      base.linear());
    row += 3;
    for (int hand = 0; hand < 2; ++hand) {
      if (!t.hands[static_cast<std::size_t>(hand)] ||
          !t.palm_normals[static_cast<std::size_t>(hand)])
        continue;
      const int link = frames_[static_cast<std::size_t>(2 + hand)];
      frameJacobian(model_, poses_, link, Eigen::Vector3d::Zero(), frameJ_);
      rows_.middleRows(row, 3) = frameJ_.bottomRows<3>();
      const Eigen::Vector3d normal = poses_[link].linear() * palmNormalInHand(hand);
      errors_.segment<3>(row) =
          settings_.orientation_gain *
          alignmentError(normal, t.palm_normals[static_cast<std::size_t>(hand)]->normalized(),
                         settings_.palm_cone);
      row += 3;
    }
    for (const LinkClearance& c : t.clearances) {
      const Eigen::Isometry3d reference = c.reference < 0
                                              ? Eigen::Isometry3d::Identity()
                                              : poses_[static_cast<std::size_t>(c.reference)];
      const Eigen::Vector3d local =
          reference.inverse() * poses_[static_cast<std::size_t>(c.link)].translation();
      const double shortfall = c.minimum - c.direction.dot(local - c.origin);
      if (shortfall <= 0.0) continue;
      // The point's velocity along the normal, relative to the point of `reference` it passes.
      const Eigen::RowVector3d normal = (reference.linear() * c.direction).transpose();
      frameJacobian(model_, poses_, c.link, Eigen::Vector3d::Zero(), frameJ_);
      rows_.row(row) = normal * frameJ_.topRows<3>();
      if (c.reference >= 0) {
        frameJacobian(model_, poses_, c.reference, local, frameJ_);
        rows_.row(row) -= normal * frameJ_.topRows<3>();
      }
      errors_[row] = settings_.clearance_gain * shortfall;
      ++row;
    }
    end(4);
  }

  const Eigen::VectorXd& posture = t.posture.size() == dof ? t.posture : halfSitting_;

  // Solve. The feet and the CoM come first: a joint their step would take out of its bounds is
  // held at the bound and they are solved again without it; then the same for the hands. The
  // orientations' and the posture's steps are scaled down to what the bounds leave.
  std::vector<bool>& held = held_;
  held.assign(static_cast<std::size_t>(dof), false);
  heldStep_.setZero(dof);
  auto isFixed = [&](int j) {
    return lockedMask_[static_cast<std::size_t>(j)] || held[static_cast<std::size_t>(j)];
  };
  auto outside = [&](int j, double step) {
    const double next = q[j] + step;
    return next > high_[j] + 1e-15 || next < low_[j] - 1e-15;
  };
  for (int pass = 0; pass <= dof; ++pass) {
    projector_.setIdentity();
    dq_.setZero();
    for (int j = 0; j < dof; ++j) {
      if (!isFixed(j)) continue;
      projector_(kBaseColumns + j, kBaseColumns + j) = 0.0;
      dq_[kBaseColumns + j] = held[static_cast<std::size_t>(j)] ? heldStep_[j] : 0.0;
    }
    for (int l = 0; l < 3; ++l) {
      const Level& level = levels[static_cast<std::size_t>(l)];
      addLevel(rows_.middleRows(level.first, level.rows), errors_.segment(level.first, level.rows),
               level.damping);
    }
    bool changed = false;
    for (int j = 0; j < dof; ++j) {
      if (isFixed(j) || !outside(j, dq_[kBaseColumns + j])) continue;
      held[static_cast<std::size_t>(j)] = true;
      heldStep_[j] = std::clamp(q[j] + dq_[kBaseColumns + j], low_[j], high_[j]) - q[j];
      changed = true;
    }
    if (changed) continue;
    if (exactOnly) break;

    // The softer levels one by one, each step kept apart so that it can be scaled alone.
    exactStep_ = dq_;
    for (int l = 3; l < 5; ++l) {
      const Level& level = levels[static_cast<std::size_t>(l)];
      addLevel(rows_.middleRows(level.first, level.rows), errors_.segment(level.first, level.rows),
               level.damping);
      softSteps_[static_cast<std::size_t>(l - 3)] = dq_;
    }
    // The posture by gradient projection: what is left of the desired joint change.
    wish_.setZero(n);
    wish_.tail(dof) =
        settings_.posture_gain * postureWeights_.cwiseProduct(posture - q) - dq_.tail(dof);
    wish_ = wish_.cwiseQuotient(columnScale_);
    dq_ += columnScale_.cwiseProduct(projector_ * wish_);
    softSteps_[2] = dq_;
    for (int l = 2; l > 0; --l)
      softSteps_[static_cast<std::size_t>(l)] -= softSteps_[static_cast<std::size_t>(l - 1)];
    softSteps_[0] -= exactStep_;
    // A joint the hands' step would take out of its bounds is held at the bound and everything
    // solved again: scaling the hands' step down instead would stop them.
    for (int j = 0; j < dof; ++j) {
      if (isFixed(j)) continue;
      const double step = exactStep_[kBaseColumns + j] + softSteps_[0][kBaseColumns + j];
      if (!outside(j, step)) continue;
      held[static_cast<std::size_t>(j)] = true;
      heldStep_[j] = std::clamp(q[j] + step, low_[j], high_[j]) - q[j];
      changed = true;
    }
    if (changed) continue;
    // Each softer step scaled to what the bounds leave after the ones above it.
    dq_ = exactStep_ + softSteps_[0];
    for (int level = 1; level < 3; ++level) {
      const Eigen::VectorXd& step = softSteps_[static_cast<std::size_t>(level)];
      double scale = 1.0;
      const double largest = step.tail(dof).cwiseAbs().maxCoeff();
      if (largest > settings_.max_step) scale = settings_.max_step / largest;
      for (int j = 0; j < dof; ++j) {
        if (isFixed(j)) continue;
        const double now = dq_[kBaseColumns + j];
        const double soft = step[kBaseColumns + j];
        if (soft > 0.0) scale = std::min(scale, (high_[j] - q[j] - now) / soft);
        if (soft < 0.0) scale = std::min(scale, (low_[j] - q[j] - now) / soft);
      }
      dq_ += std::max(0.0, scale) * step;
    }
    break;
  }
  report.saturated_joints = static_cast<int>(std::count(held.begin(), held.end(), true));

  // Integrate: the base turns by its angular step about the world axes.
  base.translation() += dq_.head<3>();
  const Eigen::Vector3d w = dq_.segment<3>(3);
  const double angle = w.norm();
  if (angle > 0.0)
    base.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() * base.linear();
  // Keep the rotation orthonormal over thousands of frames.
  base.linear() = Eigen::Quaterniond(base.linear()).normalized().toRotationMatrix();
  q += dq_.tail(dof);
  for (int j = 0; j < dof; ++j)
    if (!lockedMask_[static_cast<std::size_t>(j)]) q[j] = std::clamp(q[j], low_[j], high_[j]);
}

void WholeBodyIk::setJointCosts(const Eigen::VectorXd& costs) {
  if (costs.size() != model_.dof() || !(costs.array() > 0.0).all())
    throw InputError("whole-body IK: the joint costs must be " + std::to_string(model_.dof()) +
                     " positive values");
  columnScale_.tail(model_.dof()) = costs.cwiseSqrt().cwiseInverse();
}

void WholeBodyIk::setPostureWeights(const Eigen::VectorXd& weights) {
  if (weights.size() != model_.dof())
    throw InputError("whole-body IK: " + std::to_string(weights.size()) + " posture weights for " +
                     std::to_string(model_.dof()) + " joints");
  postureWeights_ = weights;
}

double WholeBodyIk::exactErrors(const WholeBodyTargets& targets) {
  feetError_ = 0.0;
  for (int foot = 0; foot < 2; ++foot) {
    const auto& target = targets.feet[static_cast<std::size_t>(foot)];
    if (!target) continue;
    const Eigen::Isometry3d& pose = poses_[frames_[static_cast<std::size_t>(foot)]];
    feetError_ = std::max({feetError_, (target->translation() - pose.translation()).norm(),
                           rotationError(target->linear(), pose.linear()).norm()});
  }
  comError_ = (targets.com - centerOfMass(model_, poses_)).norm();
  return std::max(feetError_, comError_);
}

WholeBodyIkReport WholeBodyIk::solve(const WholeBodyTargets& targets, Eigen::Isometry3d& base,
                                     Eigen::VectorXd& q, int maxIterations, double dt) {
  WholeBodyIkReport report;
  // This solve's joint bounds: the limits, and how far each joint may go in dt.
  low_ = lower_;
  high_ = upper_;
  if (dt > 0.0) {
    low_ = low_.cwiseMax(q - speed_ * dt);
    high_ = high_.cwiseMin(q + speed_ * dt);
    // A joint already outside its limits may come back at its speed.
    low_ = low_.cwiseMin(high_);
  }
  const int iterations = maxIterations > 0 ? maxIterations : settings_.max_iterations;
  for (int i = 0; i < iterations; ++i) {
    iterate(targets, base, q, false, report);
    ++report.iterations;
  }
  // Then the feet and the CoM alone until they are exact: the soft tasks' steps disturb them
  // at second order, and they need no more than what they got.
  for (int i = 0; i < settings_.polish_iterations; ++i) {
    forwardKinematics(model_, base, q, poses_);
    if (exactErrors(targets) < settings_.tolerance) break;
    iterate(targets, base, q, true, report);
    ++report.polish_iterations;
  }
  // Final measurements at the solution.
  forwardKinematics(model_, base, q, poses_);
  exactErrors(targets);
  report.feet_error = feetError_;
  report.com_error = comError_;
  for (int hand = 0; hand < 2; ++hand) {
    report.hand_error[static_cast<std::size_t>(hand)] =
        targets.hands[static_cast<std::size_t>(hand)]
            ? (*targets.hands[static_cast<std::size_t>(hand)] -
               poses_[frames_[static_cast<std::size_t>(2 + hand)]].translation())
                  .norm()
            : 0.0;
  }
  return report;
}

}  // namespace pivot
