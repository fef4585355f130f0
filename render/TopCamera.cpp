#include "TopCamera.h"

#include <algorithm>

namespace pivot::render {

TopCamera TopCamera::frame(const Bounds& bounds, Size viewport, double margin, Insets insets) {
  TopCamera c;
  c.viewport = viewport;
  const double w = bounds.xmax - bounds.xmin, h = bounds.ymax - bounds.ymin;
  const double pad = margin * std::max(w, h);
  // Insets may take at most half of each direction.
  const int left = std::clamp(insets.left, 0, viewport.width / 2),
            right = std::clamp(insets.right, 0, viewport.width / 2 - left / 2),
            top = std::clamp(insets.top, 0, viewport.height / 2),
            bottom = std::clamp(insets.bottom, 0, viewport.height / 2 - top / 2);
  const double vw = std::max(viewport.width - left - right, 1),
               vh = std::max(viewport.height - top - bottom, 1);
  c.metersPerPixel = std::max((w + 2 * pad) / vw, (h + 2 * pad) / vh);
  if (!(c.metersPerPixel > 0.0)) c.metersPerPixel = 1.0;
  // The bounds' centre lands in the middle of the free part.
  c.centerX = (bounds.xmin + bounds.xmax) / 2.0 + (right - left) / 2.0 * c.metersPerPixel;
  // (Rows grow downwards: a taller bottom inset moves the bounds up the picture.)
  c.centerY = (bounds.ymin + bounds.ymax) / 2.0 + (top - bottom) / 2.0 * c.metersPerPixel;
  return c;
}

CameraView TopCamera::view() const {
  const double kx = 2.0 / (metersPerPixel * std::max(viewport.width, 1));
  const double ky = 2.0 / (metersPerPixel * std::max(viewport.height, 1));
  CameraView v;
  v.viewport = viewport;
  v.metersPerPixel = metersPerPixel;
  v.topDown = true;
  v.worldToClip.setIdentity();
  v.worldToClip(0, 0) = static_cast<float>(kx);
  v.worldToClip(1, 1) = static_cast<float>(ky);
  v.worldToClip(0, 3) = static_cast<float>(-centerX * kx);
  v.worldToClip(1, 3) = static_cast<float>(-centerY * ky);
  // Heights up to 50 m map into the clip range; no depth test runs in the top view anyway.
  v.worldToClip(2, 2) = -1.0f / 50.0f;
  return v;
}

}  // namespace pivot::render
