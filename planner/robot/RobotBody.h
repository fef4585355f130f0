#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "collision/Solid.h"
#include "robot/RobotModel.h"

namespace pivot {

class CollisionWorld;

/// A contact found between the robot's links and something: which link, and what it touches
/// (an obstacle's name, "the box", or another link's name).
struct BodyContact {
  std::string link;
  std::string other;
};

/// The robot's collision shapes (box, cylinder and sphere; mesh shapes are counted in
/// skippedMeshes and not checked), placed at a configuration's link poses from forward
/// kinematics, and checked against the obstacles, another solid such as the box, and each other.
class RobotBody {
 public:
  /// Pairs of links at most two joints apart, or touching in the `reference` link poses (a
  /// standing posture), never count as self-contact: their shapes meet by design.
  RobotBody(const RobotModel& model, const std::vector<Eigen::Isometry3d>& reference);

  /// The first link touching an obstacle at `poses`, if any.
  std::optional<BodyContact> obstacleContact(const CollisionWorld& world,
                                             const std::vector<Eigen::Isometry3d>& poses) const;
  /// The first link touching `solid` at `poses`, if any; links in `ignored` are not checked.
  std::optional<BodyContact> solidContact(const Solid& solid, const std::string& name,
                                          const std::vector<Eigen::Isometry3d>& poses,
                                          const std::vector<bool>& ignored) const;
  /// The first pair of links touching each other at `poses` that do not touch by design.
  std::optional<BodyContact> selfContact(const std::vector<Eigen::Isometry3d>& poses) const;

  /// Marks in `touching` (a mask over the links, as large as the model's links) every link that
  /// touches an obstacle, `solid` (links in `ignored` left out) or another link.
  void markContacts(const CollisionWorld& world, const Solid& solid,
                    const std::vector<bool>& ignored, const std::vector<Eigen::Isometry3d>& poses,
                    std::vector<bool>& touching) const;

  /// `link` and every link below it in the tree, as a mask over the model's links.
  std::vector<bool> subtree(int link) const;

  std::size_t shapeCount() const { return parts_.size(); }
  std::size_t selfPairCount() const { return pairs_.size(); }
  int skippedMeshes() const { return skippedMeshes_; }

 private:
  struct Part {
    int link = -1;
    Solid local;  // in the link frame
  };
  Solid placed(const Part& p, const std::vector<Eigen::Isometry3d>& poses) const;

  std::vector<std::string> linkNames_;
  std::vector<int> parentLink_;  // -1 for the root
  std::vector<Part> parts_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;  // parts checked against each other
  int skippedMeshes_ = 0;
};

/// The links from the hands' wrists on: each hand frame's parent link and every link below it,
/// as a mask over the model's links (they hold the box).
std::vector<bool> wristsOn(const RobotModel& model, const RobotBody& body,
                           const std::vector<int>& handFrames);

}  // namespace pivot
