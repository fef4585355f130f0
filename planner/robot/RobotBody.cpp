#include "robot/RobotBody.h"

#include <optional>

#include "collision/CollisionWorld.h"

namespace pivot {

RobotBody::RobotBody(const RobotModel& model, const std::vector<Eigen::Isometry3d>& reference) {
  const std::vector<RobotLink>& links = model.links();
  for (std::size_t l = 0; l < links.size(); ++l) {
    linkNames_.push_back(links[l].name);
    const int j = links[l].parentJoint;
    parentLink_.push_back(j < 0 ? -1 : model.joints()[static_cast<std::size_t>(j)].parentLink);
    for (const RobotVisual& c : links[l].collisions) {
      Solid s;
      s.pose = c.origin;
      if (c.shape == RobotVisual::Shape::Box) {
        s.shape = Solid::Shape::Box;
        s.size = c.size;
      } else if (c.shape == RobotVisual::Shape::Cylinder) {
        s.shape = Solid::Shape::Cylinder;
        s.size = {c.size.x(), c.size.y(), 0.0};
      } else if (c.shape == RobotVisual::Shape::Sphere) {
        s.shape = Solid::Shape::Sphere;
        s.size = {c.size.x(), 0.0, 0.0};
      } else {
        ++skippedMeshes_;
        continue;
      }
      parts_.push_back({static_cast<int>(l), s});
    }
  }

  // Links that touch by design: at most two joints apart (the links of a hip or a wrist, whose
  // axes meet, are one mechanism), or in contact in the reference posture.
  const std::size_t n = links.size();
  std::vector<std::vector<bool>> exempt(n, std::vector<bool>(n, false));
  std::vector<std::vector<std::size_t>> near(n);
  for (const RobotJoint& j : model.joints()) {
    near[static_cast<std::size_t>(j.parentLink)].push_back(static_cast<std::size_t>(j.childLink));
    near[static_cast<std::size_t>(j.childLink)].push_back(static_cast<std::size_t>(j.parentLink));
  }
  for (std::size_t a = 0; a < n; ++a)
    for (const std::size_t b : near[a]) {
      exempt[a][b] = true;
      for (const std::size_t c : near[b]) exempt[a][c] = true;
    }
  for (std::size_t a = 0; a < parts_.size(); ++a)
    for (std::size_t b = a + 1; b < parts_.size(); ++b) {
      const auto la = static_cast<std::size_t>(parts_[a].link);
      const auto lb = static_cast<std::size_t>(parts_[b].link);
      if (la == lb || exempt[la][lb]) continue;
      if (solidsTouch(placed(parts_[a], reference), placed(parts_[b], reference))) {
        exempt[la][lb] = exempt[lb][la] = true;
      }
    }
  for (std::size_t a = 0; a < parts_.size(); ++a)
    for (std::size_t b = a + 1; b < parts_.size(); ++b) {
      const auto la = static_cast<std::size_t>(parts_[a].link);
      const auto lb = static_cast<std::size_t>(parts_[b].link);
      if (la != lb && !exempt[la][lb]) pairs_.emplace_back(a, b);
    }
}

Solid RobotBody::placed(const Part& p, const std::vector<Eigen::Isometry3d>& poses) const {
  Solid s = p.local;
  s.pose = poses[static_cast<std::size_t>(p.link)] * p.local.pose;
  return s;
}

std::optional<BodyContact> RobotBody::obstacleContact(
    const CollisionWorld& world, const std::vector<Eigen::Isometry3d>& poses) const {
  for (const Part& p : parts_) {
    std::string hit = world.obstacleTouching(placed(p, poses));
    if (!hit.empty())
      return BodyContact{linkNames_[static_cast<std::size_t>(p.link)], std::move(hit)};
  }
  return std::nullopt;
}

std::optional<BodyContact> RobotBody::solidContact(const Solid& solid, const std::string& name,
                                                   const std::vector<Eigen::Isometry3d>& poses,
                                                   const std::vector<bool>& ignored) const {
  for (const Part& p : parts_) {
    if (ignored[static_cast<std::size_t>(p.link)]) continue;
    if (solidsTouch(placed(p, poses), solid))
      return BodyContact{linkNames_[static_cast<std::size_t>(p.link)], name};
  }
  return std::nullopt;
}

std::optional<BodyContact> RobotBody::selfContact(
    const std::vector<Eigen::Isometry3d>& poses) const {
  for (const auto& [a, b] : pairs_) {
    if (solidsTouch(placed(parts_[a], poses), placed(parts_[b], poses)))
      return BodyContact{linkNames_[static_cast<std::size_t>(parts_[a].link)],
                         linkNames_[static_cast<std::size_t>(parts_[b].link)]};
  }
  return std::nullopt;
}

void RobotBody::markContacts(const CollisionWorld& world, const Solid& solid,
                             const std::vector<bool>& ignored,
                             const std::vector<Eigen::Isometry3d>& poses,
                             std::vector<bool>& touching) const {
  for (const Part& p : parts_) {
    const auto l = static_cast<std::size_t>(p.link);
    const Solid s = placed(p, poses);
    if (!world.obstacleTouching(s).empty() || (!ignored[l] && solidsTouch(s, solid)))
      touching[l] = true;
  }
  for (const auto& [a, b] : pairs_)
    if (solidsTouch(placed(parts_[a], poses), placed(parts_[b], poses)))
      touching[static_cast<std::size_t>(parts_[a].link)] =
          touching[static_cast<std::size_t>(parts_[b].link)] = true;
}

std::vector<bool> wristsOn(const RobotModel& model, const RobotBody& body,
                           const std::vector<int>& handFrames) {
  std::vector<bool> mask(model.links().size(), false);
  for (const int hand : handFrames) {
    const int joint = model.links()[static_cast<std::size_t>(hand)].parentJoint;
    if (joint < 0) continue;  // a hand frame at the root holds nothing apart
    const std::vector<bool> wrist =
        body.subtree(model.joints()[static_cast<std::size_t>(joint)].parentLink);
    for (std::size_t l = 0; l < mask.size(); ++l) mask[l] = mask[l] || wrist[l];
  }
  return mask;
}

std::vector<bool> RobotBody::subtree(int link) const {
  std::vector<bool> in(linkNames_.size(), false);
  if (link < 0) return in;
  in[static_cast<std::size_t>(link)] = true;
  // Depth-first order: a parent comes before its children.
  for (std::size_t l = 1; l < in.size(); ++l)
    if (parentLink_[l] >= 0 && in[static_cast<std::size_t>(parentLink_[l])]) in[l] = true;
  return in;
}

}  // namespace pivot
