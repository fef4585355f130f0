#pragma once

#include <Eigen/Core>

#include "RenderContext.h"

namespace pivot::render {

/// What the renderer needs from a camera: the world-to-clip matrix, how many meters a pixel
/// spans where the camera looks (line widths follow it), and whether it looks straight down
/// (then drawing is in painter's order without a depth test, so later layers stay on top).
struct CameraView {
  Eigen::Matrix4f worldToClip = Eigen::Matrix4f::Identity();
  double metersPerPixel = 0.01;
  bool topDown = true;
  Size viewport;
};

}  // namespace pivot::render
