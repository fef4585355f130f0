#include <gtest/gtest.h>

#include "roadmap/PlanarGrid.h"
#include "roadmap/Roadmap.h"

namespace pivot {
namespace {

TEST(Roadmap, ComponentsFollowEdges) {
  Roadmap r;
  for (int i = 0; i < 5; ++i) r.addNode({static_cast<double>(i), 0, 0}, NodeKind::Guard);
  EXPECT_FALSE(r.sameComponent(0, 1));
  r.addEdge(0, 1, 1.0, "S+");
  r.addEdge(3, 4, 1.0, "S+");
  EXPECT_TRUE(r.sameComponent(0, 1));
  EXPECT_FALSE(r.sameComponent(1, 3));
  r.addEdge(1, 4, 3.0, "S+");
  EXPECT_TRUE(r.sameComponent(0, 3));
  EXPECT_FALSE(r.sameComponent(0, 2));
  EXPECT_TRUE(r.connected(1, 4));
  EXPECT_FALSE(r.connected(0, 4));
  EXPECT_EQ(r.incident(1).size(), 2u);
  EXPECT_STREQ(nodeKindName(NodeKind::Critical), "critical");
}

TEST(PlanarGrid, FindsNodesNearAPointInAFixedOrder) {
  PlanarGrid grid(1.0);
  for (int i = 0; i < 100; ++i) grid.insert(i, (i % 10) * 0.7, (i / 10) * 0.7);
  std::vector<int> near;
  grid.near(3.0, 3.0, 0.5, near);
  EXPECT_FALSE(near.empty());
  for (int id : near) {
    EXPECT_LE(std::abs((id % 10) * 0.7 - 3.0), 2.0);
    EXPECT_LE(std::abs((id / 10) * 0.7 - 3.0), 2.0);
  }
  std::vector<int> again;
  grid.near(3.0, 3.0, 0.5, again);
  EXPECT_EQ(near, again);
}

// A radius far wider than the occupied floor must not walk billions of empty cells.
TEST(PlanarGrid, HugeRadiusReturnsEverythingInIdOrder) {
  PlanarGrid grid(1.0);
  grid.insert(7, 5.0, 5.0);
  grid.insert(2, -3.0, 1.0);
  grid.insert(4, 100.0, 0.0);
  std::vector<int> all;
  grid.near(0.0, 0.0, 1e9, all);
  EXPECT_EQ(all, (std::vector<int>{2, 4, 7}));
}

}  // namespace
}  // namespace pivot
