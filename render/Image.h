#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace pivot::render {

/// RGBA8 pixels, row 0 at the top, 4 bytes per pixel with no padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

}  // namespace pivot::render
