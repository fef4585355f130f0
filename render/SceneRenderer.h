#pragma once

#include <memory>

#include "RenderContext.h"
#include "Status.h"
#include "TopCamera.h"
#include "plan/Plan.h"
#include "scene/Scene.h"

namespace pivot::render {

/// Draws the top view of a scene (and a plan) with OpenGL 3.3 core into the current
/// context's framebuffer. Its GL objects belong to the context that was current at create();
/// destroy the renderer before that context.
class SceneRenderer {
 public:
  /// Compiles the shaders and makes the buffers; a context must be current.
  static Status create(std::unique_ptr<SceneRenderer>& out);

  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  ~SceneRenderer();

  /// Clears and draws into `context`, framed by TopCamera::frame(scene.bounds, context.size()).
  /// `plan` may be null.
  Status drawTopView(RenderContext& context, const Scene& scene, const Plan* plan);

 private:
  SceneRenderer() = default;

  unsigned program_ = 0;
  unsigned vao_ = 0, vbo_ = 0;
  int worldToClip_ = -1;
};

}  // namespace pivot::render
