#pragma once

#include <array>

#include <Eigen/Geometry>

namespace pivot {

/// The box's corners this close to the floor rest on it, m.
inline constexpr double kBoxOnFloorM = 0.002;

/// The force the hands together must apply to the box to hold it still in `pose` (its centre;
/// `size` its edges), quasi-statically: the floor carries it on the corners that touch it, and
/// the hands, pressing at `hands` (their midpoint), supply the least force that balances the
/// moment of its weight about those corners. Zero when the box stands on a face; the whole
/// weight when nothing touches the floor.
Eigen::Vector3d holdingForce(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
                             double mass, const Eigen::Vector3d& hands, double gravity = 9.81);

/// The ZMP on the floor of a robot of `robotMass` whose cart-table ZMP (of its CoM alone) is
/// `cartZmp`, when each hand also presses the box at `hands[i]` with half of `forceOnBox` (the
/// box pushes back).
Eigen::Vector2d zmpWithHands(const Eigen::Vector2d& cartZmp, double robotMass,
                             const std::array<Eigen::Vector3d, 2>& hands,
                             const Eigen::Vector3d& forceOnBox, double gravity = 9.81);

/// The inverse: the cart-table ZMP that puts the whole robot's ZMP at `zmp`.
Eigen::Vector2d cartZmpFor(const Eigen::Vector2d& zmp, double robotMass,
                           const std::array<Eigen::Vector3d, 2>& hands,
                           const Eigen::Vector3d& forceOnBox, double gravity = 9.81);

}  // namespace pivot
