#include "simulate/BalanceStabilizer.h"

#include <algorithm>
#include <cmath>

#include "motion/FootstepPlanner.h"

namespace pivot {

namespace {

constexpr double kGravity = 9.81;
/// Below this share of the weight on the soles there is no push to steer: the robot is falling.
constexpr double kMinForceShare = 0.1;

}  // namespace

void BalanceStabilizer::update(const BalanceReading& in, double dt) {
  const double w = std::sqrt(kGravity / std::max(0.1, in.com_height));
  const Eigen::Vector2d dcm = in.com + in.com_velocity / w;
  const Eigen::Vector2d plannedDcm = in.planned_com + in.planned_com_velocity / w;
  desired_ = in.planned_zmp + gains_.dcm_gain * (dcm - plannedDcm);
  if (!in.support.empty() && polygonMargin(in.support, desired_) < gains_.zmp_margin_m) {
    // Back along the line to the polygon's centre, as far out as the margin allows (the margin
    // is concave along the line in a convex polygon).
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& v : in.support) centre += v;
    centre /= static_cast<double>(in.support.size());
    double inside = 0.0, outside = 1.0;
    for (int k = 0; k < 20; ++k) {
      const double mid = (inside + outside) / 2.0;
      (polygonMargin(in.support, centre + mid * (desired_ - centre)) >= gains_.zmp_margin_m
           ? inside
           : outside) = mid;
    }
    desired_ = centre + inside * (desired_ - centre);
  }

  const bool pushed = in.force > kMinForceShare * in.weight;
  // The moment of the floor's push about the desired ZMP (about the world's x and y).
  const Eigen::Vector2d off = in.zmp - desired_;
  const Eigen::Vector2d moment(off.y() * in.force, -off.x() * in.force);
  for (int f = 0; f < 2; ++f) {
    Eigen::Vector2d& turn = turns_[static_cast<std::size_t>(f)];
    Eigen::Vector2d rate = -turn / gains_.return_s;
    if (pushed && in.touching[static_cast<std::size_t>(f)]) {
      const double share = in.foot_force[static_cast<std::size_t>(f)] / in.force;
      const double c = std::cos(in.sole_yaw[static_cast<std::size_t>(f)]);
      const double s = std::sin(in.sole_yaw[static_cast<std::size_t>(f)]);
      const Eigen::Vector2d onSole(c * moment.x() + s * moment.y(),
                                   -s * moment.x() + c * moment.y());
      rate += share * onSole / gains_.foot_damping;
    }
    turn += dt * rate;
    turn = turn.cwiseMax(-gains_.max_turn_rad).cwiseMin(gains_.max_turn_rad);
  }
}

}  // namespace pivot
