#include "simulate/LimbTracking.h"

#include <algorithm>
#include <limits>

namespace pivot {

namespace {

constexpr int kIterations = 3;
/// Damping of the least squares, m: keeps a stretched limb's step finite.
constexpr double kDamping = 0.03;
/// A radian of an end link's orientation weighs like this many metres of its position.
constexpr double kOrientationWeightM = 0.3;

/// The links from `link` up to the root, `link` included.
std::vector<bool> ancestors(const RobotModel& model, int link) {
  std::vector<bool> is(model.links().size(), false);
  while (link >= 0) {
    is[static_cast<std::size_t>(link)] = true;
    const int joint = model.links()[static_cast<std::size_t>(link)].parentJoint;
    link = joint < 0 ? -1 : model.joints()[static_cast<std::size_t>(joint)].parentLink;
  }
  return is;
}

}  // namespace

LimbTracking::LimbTracking(const RobotModel& model, std::vector<int> ends)
    : model_(model), ends_(std::move(ends)), limbs_(ends_.size()) {
  lower_ = Eigen::VectorXd::Constant(model.dof(), -std::numeric_limits<double>::infinity());
  upper_ = Eigen::VectorXd::Constant(model.dof(), std::numeric_limits<double>::infinity());
  for (const RobotJoint& j : model.joints())
    if (j.qIndex >= 0 && j.upper > j.lower) {
      lower_[j.qIndex] = j.lower;
      upper_[j.qIndex] = j.upper;
    }
  for (std::size_t e = 0; e < ends_.size(); ++e) {
    std::vector<bool> others(model.links().size(), false);
    for (std::size_t o = 0; o < ends_.size(); ++o) {
      if (o == e) continue;
      const std::vector<bool> up = ancestors(model, ends_[o]);
      for (std::size_t l = 0; l < up.size(); ++l) others[l] = others[l] || up[l];
    }
    // Up from the end, the joints that move it and no other limb's end.
    int link = ends_[e];
    while (link >= 0 && !others[static_cast<std::size_t>(link)]) {
      const int joint = model.links()[static_cast<std::size_t>(link)].parentJoint;
      if (joint < 0) break;
      const RobotJoint& j = model.joints()[static_cast<std::size_t>(joint)];
      if (j.qIndex >= 0) limbs_[e].push_back(j.qIndex);
      link = j.parentLink;
    }
  }
}

double LimbTracking::reach(const Eigen::Isometry3d& base,
                           const std::vector<std::optional<Eigen::Isometry3d>>& targets,
                           Eigen::VectorXd& q) {
  double worst = 0.0;
  for (int iteration = 0; iteration <= kIterations; ++iteration) {
    forwardKinematics(model_, base, q, poses_);
    worst = 0.0;
    for (std::size_t e = 0; e < ends_.size() && e < targets.size(); ++e) {
      const std::vector<int>& limb = limbs_[e];
      if (!targets[e] || limb.empty()) continue;
      const Eigen::Isometry3d& now = poses_[static_cast<std::size_t>(ends_[e])];
      Eigen::Matrix<double, 6, 1> error;
      error.head<3>() = targets[e]->translation() - now.translation();
      const Eigen::AngleAxisd turn(targets[e]->linear() * now.linear().transpose());
      error.tail<3>() = kOrientationWeightM * turn.angle() * turn.axis();
      worst = std::max(worst, error.head<3>().norm());
      if (iteration == kIterations) continue;  // the last pass only measures
      frameJacobian(model_, poses_, ends_[e], Eigen::Vector3d::Zero(), jacobian_);
      Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, static_cast<Eigen::Index>(limb.size()));
      for (std::size_t k = 0; k < limb.size(); ++k)
        j.col(static_cast<Eigen::Index>(k)) = jacobian_.col(kBaseColumns + limb[k]);
      j.bottomRows<3>() *= kOrientationWeightM;
      const Eigen::Matrix<double, 6, 6> gram =
          j * j.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
      const Eigen::VectorXd step = j.transpose() * gram.ldlt().solve(error);
      for (std::size_t k = 0; k < limb.size(); ++k)
        q[limb[k]] = std::clamp(q[limb[k]] + step[static_cast<Eigen::Index>(k)], lower_[limb[k]],
                                upper_[limb[k]]);
    }
  }
  return worst;
}

}  // namespace pivot
