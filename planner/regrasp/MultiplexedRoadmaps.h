#pragma once

#include <optional>
#include <vector>

#include "collision/Assembly.h"
#include "collision/CollisionWorld.h"
#include "collision/MotionValidator.h"
#include "geometry/PlanarPath.h"
#include "regrasp/PlannerSettings.h"
#include "regrasp/TransferConnect.h"
#include "regrasp/WalkRoadmap.h"
#include "roadmap/PlanarGrid.h"
#include "roadmap/Roadmap.h"
#include "scene/Scene.h"
#include "steering/ReedsShepp.h"
#include "steering/WalkingSteering.h"
#include "trace/Trace.h"

namespace pivot {

/// A node of the multiplexed roadmaps: node `node` of grasp `grasp`'s manipulation roadmap.
struct GraspNode {
  int grasp = 0;
  int node = 0;
  friend bool operator==(const GraspNode&, const GraspNode&) = default;
};

/// A path through the multiplexed roadmaps: consecutive nodes are joined either by a
/// manipulation edge (same grasp) or by a regrasp link (same box pose, another grasp).
struct MultiplexedPath {
  std::vector<GraspNode> nodes;
  /// Seconds of robot motion, without the fixed time of the first transfer (metres travelled
  /// when the search does not weigh motion time).
  double cost = 0.0;
  int regrasps = 0;
};

/// One manipulation roadmap per grasp, for robot + arms + box moving together with the grasp's
/// supporting edge on a Reeds-Shepp curve, and the regrasp roadmap whose links are walks of the
/// robot alone from one grasp to another around the standing box (paper IV, Fig. 6 and 7).
class MultiplexedRoadmaps {
 public:
  MultiplexedRoadmaps(const Scene& scene, const CollisionWorld& world,
                      const MotionValidator& validator, const ReedsSheppSteering& steering,
                      const WalkingSteering& walking, const WalkRoadmap& walks,
                      const RegraspSettings& settings, Trace* trace);

  /// PlanWithObjectConfig without the search: for every grasp whose robot is free with the box
  /// at q, adds a node to that grasp's roadmap and links it to its neighbours, then links the
  /// free grasps at q through the regrasp roadmap. Returns the grasps that got a node.
  /// `objectId` names the object roadmap node q came from (or -1); the grasp nodes of its
  /// neighbours there, `objectNeighbours`, are tried as connections before the nearest ones.
  std::vector<int> addObjectConfig(const Pose2& q, NodeKind kind, int objectId = -1,
                                   const std::vector<int>& objectNeighbours = {});
  /// As addObjectConfig, and the new nodes join the start (or goal) set.
  void addStart(const Pose2& q, int objectId = -1);
  void addGoal(const Pose2& q, int objectId = -1);

  /// Adds a transfer found outside the roadmap (TransferConnect) to grasp g's roadmap, from node
  /// `from` to node `to` (at the chain's ends), its inner poses as new nodes. False if a link
  /// failed its check.
  bool addTransferChain(int g, int from, int to, const TransferConnect::Chain& chain);
  /// Regrasp links from n to every other grasp's node at n's box pose, the walking roadmap
  /// asked even where they are connected some other way; returns the nodes so linked.
  std::vector<GraspNode> linkEveryGraspAt(const GraspNode& n);
  /// Grasp g's nodes within `radius` (planar) of q, in id order.
  std::vector<int> nodesNear(int g, const Pose2& q, double radius) const;

  /// True when some start node and some goal node are in one connected component.
  bool connected();
  /// FindPath: the cheapest path from the start set to the goal set, if any.
  std::optional<MultiplexedPath> findPath() const;

  /// The grasp's supporting edge moving from a's box pose to b's: the transfer path, along the
  /// curve that was checked when the edge between them went in (in either direction).
  PlanarPath transferPath(int grasp, int a, int b) const;
  /// The robot's walk of a regrasp link between two nodes at one box pose.
  const PlanarPath* walkBetween(const GraspNode& a, const GraspNode& b) const;

  /// The grasp node a regrasp roadmap node stands for.
  const GraspNode& regraspOwner(int regraspNode) const {
    return regraspOwner_[static_cast<std::size_t>(regraspNode)];
  }
  /// Connected component of a node across all roadmaps (manipulation edges and regrasp links).
  int component(const GraspNode& n) const { return components_.find(globalId(n)); }
  /// True when the node is in the start set.
  bool isStart(const GraspNode& n) const;

  const Roadmap& graspRoadmap(int g) const { return grasp_[static_cast<std::size_t>(g)]; }
  const Roadmap& regraspRoadmap() const { return regrasp_; }
  int graspCount() const { return static_cast<int>(grasp_.size()); }
  int nodeCount() const;

 private:
  int globalId(const GraspNode& n) const;
  /// A regrasp link between two grasp nodes at box pose q; the walking roadmap is asked only
  /// when `always` or when they are not connected yet.
  bool linkRegrasp(const GraspNode& a, const GraspNode& b, const Pose2& q, const PrismPart& box,
                   bool always);
  /// A node of grasp g's roadmap at q, with its regrasp roadmap node; no connections.
  int addGraspNode(int g, const Pose2& q, NodeKind kind);
  void connectInGrasp(int g, int node, const std::vector<int>& preferred);
  bool tryEdge(int g, int node, int m);

  const Scene* scene_;
  const CollisionWorld* world_;
  const MotionValidator* validator_;
  const ReedsSheppSteering* steering_;
  const WalkingSteering* walking_;
  const WalkRoadmap* walks_;
  const RegraspSettings* settings_;
  Trace* trace_;

  std::vector<Assembly> heldInEdgeFrame_;  ///< robot + box for each grasp, in its edge frame
  std::vector<Assembly> robotHolding_;     ///< robot holding volume for each grasp, object frame
  std::vector<Roadmap> grasp_;             ///< nodes are box poses
  std::vector<PlanarGrid> grids_;
  Roadmap regrasp_;                                  ///< nodes are robot poses
  std::vector<std::vector<int>> regraspNode_;        ///< [grasp][node] -> regrasp roadmap node
  std::vector<GraspNode> regraspOwner_;              ///< regrasp node -> grasp node
  std::vector<std::vector<int>> graspNodeOfObject_;  ///< [grasp][object node] -> grasp node or -1
  std::vector<PlanarPath> walkOfLink_;               ///< regrasp edge -> walk from edge.a to edge.b
  std::vector<double> linkCost_;                     ///< regrasp edge -> walk + grasp changes, s
  std::vector<std::vector<double>> carryCost_;       ///< [grasp][edge] -> carrying time, s
  std::vector<std::vector<int>> global_;             ///< [grasp][node] -> global id
  std::vector<GraspNode> globalNodes_;
  mutable UnionFind components_;
  std::vector<int> starts_, goals_;  ///< global ids
};

}  // namespace pivot
