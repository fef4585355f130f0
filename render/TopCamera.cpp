#include "TopCamera.h"

#include <algorithm>

namespace pivot::render {

TopCamera TopCamera::frame(const Bounds& bounds, Size viewport, double margin) {
  TopCamera c;
  c.viewport = viewport;
  c.centerX = (bounds.xmin + bounds.xmax) / 2.0;
  c.centerY = (bounds.ymin + bounds.ymax) / 2.0;
  const double w = bounds.xmax - bounds.xmin, h = bounds.ymax - bounds.ymin;
  const double pad = margin * std::max(w, h);
  const double vw = std::max(viewport.width, 1), vh = std::max(viewport.height, 1);
  c.metersPerPixel = std::max((w + 2 * pad) / vw, (h + 2 * pad) / vh);
  if (!(c.metersPerPixel > 0.0)) c.metersPerPixel = 1.0;
  return c;
}

void TopCamera::clipTransform(float& sx, float& sy, float& ox, float& oy) const {
  const double kx = 2.0 / (metersPerPixel * std::max(viewport.width, 1));
  const double ky = 2.0 / (metersPerPixel * std::max(viewport.height, 1));
  sx = static_cast<float>(kx);
  sy = static_cast<float>(ky);
  ox = static_cast<float>(-centerX * kx);
  oy = static_cast<float>(-centerY * ky);
}

}  // namespace pivot::render
