#pragma once

#include "CameraView.h"
#include "RenderContext.h"
#include "scene/Scene.h"

namespace pivot::render {

/// An orthographic camera looking straight down at the floor: world x to the right, y up.
struct TopCamera {
  double centerX = 0.0, centerY = 0.0;
  double metersPerPixel = 1.0;
  Size viewport;

  /// Frames `bounds` with `margin` (a fraction of the larger side) all round, keeping the
  /// aspect ratio: the tighter direction decides the scale. `insetRight` pixels on the right
  /// are kept free (for the legend).
  static TopCamera frame(const Bounds& bounds, Size viewport, double margin = 0.05,
                         int insetRight = 0);

  /// Where a floor point lands in the picture: pixel coordinates, row 0 at the top.
  double pixelX(double x) const { return viewport.width / 2.0 + (x - centerX) / metersPerPixel; }
  double pixelY(double y) const { return viewport.height / 2.0 - (y - centerY) / metersPerPixel; }
  /// The floor point under a pixel (the inverse of pixelX, pixelY).
  double worldX(double px) const { return centerX + (px - viewport.width / 2.0) * metersPerPixel; }
  double worldY(double py) const {
    return centerY - (py - viewport.height / 2.0) * metersPerPixel;
  }

  CameraView view() const;
};

}  // namespace pivot::render
