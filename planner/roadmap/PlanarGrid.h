#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pivot {

/// Buckets node indices by floor cell, so "nodes within r of (x, y)" looks at a few cells
/// instead of every node. Results come in a fixed order (cells row by row, then insertion; or
/// id order for queries wider than the occupied cells), so planning stays deterministic.
class PlanarGrid {
 public:
  explicit PlanarGrid(double cell = 1.0) : cell_(cell) {}

  void insert(int id, double x, double y) { cells_[key(cellOf(x), cellOf(y))].push_back(id); }

  /// Ids whose cell overlaps the square of half-side r around (x, y); callers filter by distance.
  void near(double x, double y, double r, std::vector<int>& out) const {
    out.clear();
    const std::int64_t x0 = cellOf(x - r), x1 = cellOf(x + r);
    const std::int64_t y0 = cellOf(y - r), y1 = cellOf(y + r);
    // A query wider than the occupied cells reads them all instead, in id order.
    const double span = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1);
    if (span > static_cast<double>(cells_.size())) {
      for (const auto& cell : cells_) out.insert(out.end(), cell.second.begin(), cell.second.end());
      std::sort(out.begin(), out.end());
      return;
    }
    for (std::int64_t cy = y0; cy <= y1; ++cy) {
      for (std::int64_t cx = x0; cx <= x1; ++cx) {
        auto it = cells_.find(key(cx, cy));
        if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
      }
    }
  }

 private:
  std::int64_t cellOf(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::uint64_t key(std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffu);
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace pivot
