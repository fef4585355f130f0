#include "roadmap/Roadmap.h"

#include <algorithm>

namespace pivot {

const char* nodeKindName(NodeKind kind) {
  switch (kind) {
    case NodeKind::Guard:
      return "guard";
    case NodeKind::Connector:
      return "connector";
    case NodeKind::Critical:
      return "critical";
    case NodeKind::Diffusion:
      return "diffusion";
    case NodeKind::Start:
      return "start";
    case NodeKind::Goal:
      return "goal";
    case NodeKind::Seed:
      return "seed";
    case NodeKind::Walk:
      return "walk";
  }
  return "guard";
}

int UnionFind::add() {
  parent_.push_back(static_cast<int>(parent_.size()));
  size_.push_back(1);
  return static_cast<int>(parent_.size()) - 1;
}

int UnionFind::find(int i) {
  while (parent_[static_cast<std::size_t>(i)] != i) {
    int& p = parent_[static_cast<std::size_t>(i)];
    p = parent_[static_cast<std::size_t>(p)];
    i = p;
  }
  return i;
}

bool UnionFind::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (size_[static_cast<std::size_t>(a)] < size_[static_cast<std::size_t>(b)]) std::swap(a, b);
  parent_[static_cast<std::size_t>(b)] = a;
  size_[static_cast<std::size_t>(a)] += size_[static_cast<std::size_t>(b)];
  return true;
}

int Roadmap::addNode(const Pose2& q, NodeKind kind) {
  nodes_.push_back({q, kind});
  incident_.emplace_back();
  components_.add();
  return static_cast<int>(nodes_.size()) - 1;
}

int Roadmap::addEdge(int a, int b, double length, std::string word) {
  edges_.push_back({a, b, length, std::move(word)});
  const int e = static_cast<int>(edges_.size()) - 1;
  incident_[static_cast<std::size_t>(a)].push_back(e);
  incident_[static_cast<std::size_t>(b)].push_back(e);
  components_.unite(a, b);
  return e;
}

bool Roadmap::connected(int a, int b) const {
  for (int e : incident(a)) {
    const RoadmapEdge& edge = edges_[static_cast<std::size_t>(e)];
    if (edge.a == b || edge.b == b) return true;
  }
  return false;
}

}  // namespace pivot
