#include "motion/BoxHold.h"

#include <vector>

namespace pivot {

Eigen::Vector3d holdingForce(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
                             double mass, const Eigen::Vector3d& hands, double gravity) {
  const Eigen::Vector3d weight(0.0, 0.0, -mass * gravity);
  std::vector<Eigen::Vector3d> down;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                                 (i & 4 ? 0.5 : -0.5) * size.z());
    const Eigen::Vector3d p = pose * corner;
    if (p.z() < kBoxOnFloorM) down.push_back(p);
  }
  if (down.empty()) return -weight;
  // The floor can take any moment about a horizontal axis when three corners that are not in a
  // line touch it (the box is on a face).
  if (down.size() >= 3) {
    const Eigen::Vector3d a = down[1] - down[0];
    for (std::size_t k = 2; k < down.size(); ++k)
      if (a.cross(down[k] - down[0]).norm() > 1e-6) return Eigen::Vector3d::Zero();
  }
  // Moments about the floor contact: the hands' must cancel the weight's about the axes the
  // floor cannot resist (the edge's direction, or both horizontal axes at a single corner).
  const Eigen::Vector3d origin = down.front();
  const Eigen::Vector3d lever = hands - origin;
  const Eigen::Vector3d weightMoment = (pose.translation() - origin).cross(weight);
  Eigen::Matrix3d cross;  // cross * F = lever x F
  cross << 0, -lever.z(), lever.y(), lever.z(), 0, -lever.x(), -lever.y(), lever.x(), 0;
  Eigen::MatrixXd axes;
  if (down.size() == 1) {
    axes = Eigen::MatrixXd(3, 2);
    axes.col(0) = Eigen::Vector3d::UnitX();
    axes.col(1) = Eigen::Vector3d::UnitY();
  } else {
    axes = (down.back() - origin).normalized();
  }
  // The least F with axes^T (lever x F + weightMoment) = 0.
  const Eigen::MatrixXd a = axes.transpose() * cross;
  const Eigen::VectorXd b = -axes.transpose() * weightMoment;
  const Eigen::MatrixXd gram = a * a.transpose();
  if (gram.determinant() < 1e-12) return Eigen::Vector3d::Zero();
  return a.transpose() * gram.ldlt().solve(b);
}

namespace {

// Sum over the hands of their forces on the robot: the vertical force, and the moment terms
// h_z f_xy - h_xy f_z of the ZMP equation.
struct HandTerms {
  double fz = 0.0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
};

HandTerms handTerms(const std::array<Eigen::Vector3d, 2>& hands, const Eigen::Vector3d& onBox) {
  HandTerms t;
  const Eigen::Vector3d f = -onBox / 2.0;  // on the robot, from each hand
  for (const Eigen::Vector3d& h : hands) {
    t.fz += f.z();
    t.moment += h.z() * f.head<2>() - h.head<2>() * f.z();
  }
  return t;
}

}  // namespace

Eigen::Vector2d zmpWithHands(const Eigen::Vector2d& cartZmp, double robotMass,
                             const std::array<Eigen::Vector3d, 2>& hands,
                             const Eigen::Vector3d& forceOnBox, double gravity) {
  const HandTerms t = handTerms(hands, forceOnBox);
  const double mg = robotMass * gravity;
  return (mg * cartZmp + t.moment) / (mg - t.fz);
}

Eigen::Vector2d cartZmpFor(const Eigen::Vector2d& zmp, double robotMass,
                           const std::array<Eigen::Vector3d, 2>& hands,
                           const Eigen::Vector3d& forceOnBox, double gravity) {
  const HandTerms t = handTerms(hands, forceOnBox);
  const double mg = robotMass * gravity;
  return (zmp * (mg - t.fz) - t.moment) / mg;
}

}  // namespace pivot
