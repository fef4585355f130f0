#pragma once

#include <memory>
#include <optional>
#include <string>

#include "collision/CollisionWorld.h"
#include "motion/Motion.h"
#include "plan/Plan.h"
#include "render/Image.h"
#include "render/Layers.h"
#include "render/RenderContext.h"
#include "render/Status.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"
#include "trace/TraceReplay.h"

namespace pivot::render {

/// One picture of a scene, drawn headless: what `pivot render` and the Python module draw.
struct OffscreenView {
  const Scene* scene = nullptr;           ///< required
  const CollisionWorld* world = nullptr;  ///< required: footprints, and link contacts
  const Plan* plan = nullptr;
  /// A trace step and the trace's turning radius (the scene's when there is no trace).
  const RoadmapState* roadmaps = nullptr;
  std::optional<double> turningRadius;
  /// With a motion: its frame at `time` (0 by default), the robot as the motion has it and
  /// the box tilted. Without one, `time` is a playback time on the plan, where the robot
  /// stands in its standing posture.
  const Motion* motion = nullptr;
  std::optional<double> time;
  /// With a motion: the physics replay of it (`pivot simulate --motion-out`), its robot and box
  /// at the same time drawn see-through over the planned ones, with its measured ZMP.
  const Motion* simulated = nullptr;
  /// The robot model to draw: the motion's, or the scene's for a plan at a time. Without one
  /// the robot is drawn as its footprint.
  const RobotModel* model = nullptr;
  LayerSet layers = LayerSet::defaults();
  bool perspective = false;  ///< the orbit camera; the top camera otherwise
  Size size{1280, 720};
  /// A line of text in the picture's top-left corner, or nothing.
  std::string caption;
};

class EglContext;
class RobotGeometry;
class SceneRenderer;

/// An EGL context and a renderer kept for many pictures of one size: a video's frames. The
/// scene's and the plan's geometry stay on the GPU between them; roadmaps stepping forward
/// upload only their new parts.
class OffscreenRenderer {
 public:
  /// Status NoDisplay when there is no EGL display; other failures say what failed.
  static Status create(Size size, std::unique_ptr<OffscreenRenderer>& out);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws the view (whose size must be the renderer's) and reads it back.
  Status draw(const OffscreenView& view, Image& out);

 private:
  OffscreenRenderer() = default;
  std::unique_ptr<EglContext> context_;
  std::unique_ptr<SceneRenderer> renderer_;  ///< destroyed before the context that owns it
  Size size_;
  /// The robot's meshes, read once for the model the views draw (a video's every frame).
  std::unique_ptr<RobotGeometry> robot_;
  const RobotModel* robotModel_ = nullptr;
};

/// Draws one view in an EGL context of its own (OffscreenRenderer for one picture).
Status renderOffscreen(const OffscreenView& view, Image& out);

}  // namespace pivot::render
