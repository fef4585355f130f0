#include "regrasp/Reachability.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "collision/Assembly.h"

namespace pivot {

ReachabilityResult checkBoxReachability(const Scene& scene, const CollisionWorld& world,
                                        const std::function<bool()>& stop, double cell) {
  const Bounds& b = scene.bounds;
  const double area = (b.xmax - b.xmin) * (b.ymax - b.ymin);
  cell = std::max(cell, std::sqrt(area / static_cast<double>(kMaxReachabilityCells)));
  const double cellsX = std::ceil((b.xmax - b.xmin) / cell);
  const double cellsY = std::ceil((b.ymax - b.ymin) / cell);
  // Rounding up may add a row and a column beyond the budget: still bounded.
  if (!(cellsX * cellsY <= 2.0 * static_cast<double>(kMaxReachabilityCells))) return {};
  const int nx = std::max(1, static_cast<int>(cellsX));
  const int ny = std::max(1, static_cast<int>(cellsY));
  // If the inscribed disc is free at some point of a cell, the disc shrunk by the cell's
  // half-diagonal is free at the cell's centre, and so is the square inscribed in that disc.
  const double inscribed = std::min(scene.object_sx, scene.object_sy) / 2.0;
  const double shrunk = inscribed - cell * std::sqrt(0.5);
  if (shrunk <= 0.0) return {};  // cells too coarse for a proof
  const double side = shrunk * std::sqrt(2.0);
  const Assembly probe = makeAssembly({{{0, 0, 0}, side, side, scene.object_sz}});
  auto index = [&](int i, int j) {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  };
  auto cellOf = [&](const Pose2& p, int& i, int& j) {
    i = std::clamp(static_cast<int>((p.x - b.xmin) / cell), 0, nx - 1);
    j = std::clamp(static_cast<int>((p.y - b.ymin) / cell), 0, ny - 1);
  };
  std::vector<signed char> state(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny),
                                 -1);  // -1 unknown, 0 blocked, 1 passable
  auto passable = [&](int i, int j) {
    signed char& s = state[index(i, j)];
    if (s < 0) {
      const Pose2 c{b.xmin + (i + 0.5) * cell, b.ymin + (j + 0.5) * cell, 0.0};
      s = world.collides(probe, c) ? 0 : 1;
    }
    return s == 1;
  };
  int si, sj, gi, gj;
  cellOf(scene.start, si, sj);
  cellOf(scene.goal, gi, gj);
  // Flood fill from the start's cell, testing cells only as the fill reaches them.
  std::vector<char> seen(state.size(), 0);
  std::deque<std::pair<int, int>> open{{si, sj}};
  seen[index(si, sj)] = 1;
  std::size_t popped = 0;
  while (!open.empty()) {
    // Asked every few thousand cells: a proof that comes too late is no help.
    if (++popped % 4096 == 0 && stop && stop()) return {};
    const auto [i, j] = open.front();
    open.pop_front();
    if (i == gi && j == gj) return {};
    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int u = i + di, v = j + dj;
      if (u < 0 || v < 0 || u >= nx || v >= ny || seen[index(u, v)]) continue;
      seen[index(u, v)] = 1;
      if (passable(u, v)) open.push_back({u, v});
    }
  }
  return {true,
          "unreachable: the box cannot get from start to goal (not even the disc inscribed in its "
          "footprint can pass between the obstacles)"};
}

}  // namespace pivot
