#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/Pose2.h"

namespace pivot {

/// What a roadmap node stands for; the viewer draws each kind with its own marker.
enum class NodeKind : std::uint8_t {
  Guard,      ///< visibility PRM: saw no other guard
  Connector,  ///< visibility PRM: joined two components
  Critical,   ///< end of a stretch where the robot can hold the box: a candidate regrasp place
  Diffusion,  ///< grown by the diffusion phase
  Start,
  Goal,
  Seed,  ///< a grasp roadmap node made from an object roadmap node
  Walk,  ///< a node of the robot's walking roadmap
};

const char* nodeKindName(NodeKind kind);

struct RoadmapNode {
  Pose2 q;
  NodeKind kind = NodeKind::Guard;
};

struct RoadmapEdge {
  int a = 0;
  int b = 0;
  double length = 0.0;
  std::string word;  ///< steering word, e.g. "L+S+R-"
};

/// Disjoint sets with path halving and union by size.
class UnionFind {
 public:
  int add();
  int find(int i);
  /// Joins the sets of a and b; returns false when they were already one.
  bool unite(int a, int b);
  int size() const { return static_cast<int>(parent_.size()); }

 private:
  std::vector<int> parent_;
  std::vector<int> size_;
};

/// An undirected graph of planar configurations with its connected components. Nodes and edges
/// are indices into vectors and are never removed, so a trace can rebuild it event by event.
class Roadmap {
 public:
  int addNode(const Pose2& q, NodeKind kind);
  int addEdge(int a, int b, double length, std::string word);

  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  const RoadmapNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  const RoadmapEdge& edge(int i) const { return edges_[static_cast<std::size_t>(i)]; }
  const std::vector<RoadmapNode>& nodes() const { return nodes_; }
  const std::vector<RoadmapEdge>& edges() const { return edges_; }
  /// Edge indices at node i.
  const std::vector<int>& incident(int i) const { return incident_[static_cast<std::size_t>(i)]; }
  bool connected(int a, int b) const;

  int component(int i) const { return components_.find(i); }
  bool sameComponent(int a, int b) const { return component(a) == component(b); }

 private:
  std::vector<RoadmapNode> nodes_;
  std::vector<RoadmapEdge> edges_;
  std::vector<std::vector<int>> incident_;
  mutable UnionFind components_;
};

}  // namespace pivot
