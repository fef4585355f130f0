#include "render/OffscreenView.h"

#include <algorithm>
#include <memory>

#include "motion/MotionCheck.h"
#include "plan/PlanPlayback.h"
#include "render/EglContext.h"
#include "render/OrbitCamera.h"
#include "render/RobotGeometry.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"

namespace pivot::render {

Status renderOffscreen(const OffscreenView& view, Image& out) {
  const Scene& scene = *view.scene;
  std::unique_ptr<EglContext> context;
  if (Status s = EglContext::create(view.size, context); !s.ok()) return s;

  DrawList robotBody;
  std::optional<Eigen::Isometry3d> boxPose;
  bool robotContacts = false;
  if (view.motion && !view.motion->frames.empty()) {
    const MotionFrame& frame = frameAt(*view.motion, view.time.value_or(0.0));
    boxPose = frame.object;
    if (view.model && view.layers.has(Layer::Robot)) {
      std::vector<bool> contacts;
      if (view.layers.has(Layer::Contacts))
        contacts = linksInContact(scene, *view.world, *view.model, *view.motion, frame);
      RobotGeometry(*view.model).build(*view.motion, frame, robotBody, &contacts);
      robotContacts = std::find(contacts.begin(), contacts.end(), true) != contacts.end();
    }
  } else if (view.time && view.plan && view.model && view.layers.has(Layer::Robot)) {
    const RobotGeometry body(*view.model);
    const Eigen::VectorXd q = standingConfiguration(*view.model);
    const PlanState state = PlanPlayback(*view.plan).at(*view.time);
    body.build(standingBase(*view.model, q, state.robot), q, robotBody);
  }

  Frame frame;
  frame.scene = &scene;
  frame.robot = robotBody.empty() ? nullptr : &robotBody;
  frame.robotContacts = robotContacts;
  frame.plan = view.plan;
  frame.roadmaps = view.roadmaps;
  frame.turningRadius = view.turningRadius.value_or(scene.planner.turning_radius);
  frame.time = view.motion ? std::nullopt : view.time;
  frame.box = boxPose;
  frame.layers = view.layers;
  frame.footprints = &view.world->footprints();
  // The renderer's GL objects go before the context that owns them.
  std::unique_ptr<SceneRenderer> renderer;
  Status s = SceneRenderer::create(renderer);
  if (s.ok()) {
    const CameraView camera = view.perspective ? OrbitCamera::frame(scene.bounds, view.size).view()
                                               : TopCamera::frame(scene.bounds, view.size, 0.05,
                                                                  {0, renderer->legendWidth(frame)})
                                                     .view();
    s = renderer->draw(*context, camera, frame);
  }
  if (s.ok()) s = context->readPixels(out);
  return s;
}

}  // namespace pivot::render
