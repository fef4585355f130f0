#pragma once

#include "Status.h"

namespace pivot::render {

/// A size in pixels.
struct Size {
  int width = 0;
  int height = 0;
};

/// Somewhere OpenGL 3.3 core can draw: an EGL offscreen buffer now, a GLFW window later.
/// makeCurrent() binds the context and the framebuffer that drawing goes to.
class RenderContext {
 public:
  virtual ~RenderContext() = default;
  virtual Status makeCurrent() = 0;
  virtual Size size() const = 0;
};

}  // namespace pivot::render
