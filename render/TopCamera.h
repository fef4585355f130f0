#pragma once

#include "CameraView.h"
#include "RenderContext.h"
#include "scene/Scene.h"

namespace pivot::render {

/// Pixels at the picture's edges that something else covers (a legend, the GUI's panels).
struct Insets {
  int left = 0, right = 0, top = 0, bottom = 0;
};

/// An orthographic camera looking straight down at the floor: world x to the right, y up.
struct TopCamera {
  double centerX = 0.0, centerY = 0.0;
  double metersPerPixel = 1.0;
  Size viewport;

  /// Frames `bounds` with `margin` (a fraction of the larger side) all round, keeping the
  /// aspect ratio: the tighter direction decides the scale. The bounds are centred in what
  /// `insets` leave free.
  static TopCamera frame(const Bounds& bounds, Size viewport, double margin = 0.05,
                         Insets insets = {});

  /// Where a floor point lands in the picture: pixel coordinates, row 0 at the top.
  double pixelX(double x) const { return viewport.width / 2.0 + (x - centerX) / metersPerPixel; }
  double pixelY(double y) const { return viewport.height / 2.0 - (y - centerY) / metersPerPixel; }
  /// The floor point under a pixel (the inverse of pixelX, pixelY).
  double worldX(double px) const { return centerX + (px - viewport.width / 2.0) * metersPerPixel; }
  double worldY(double py) const { return centerY - (py - viewport.height / 2.0) * metersPerPixel; }

  CameraView view() const;
};

}  // namespace pivot::render
