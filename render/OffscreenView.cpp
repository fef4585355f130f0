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

Status OffscreenRenderer::create(Size size, std::unique_ptr<OffscreenRenderer>& out) {
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->size_ = size;
  if (Status s = EglContext::create(size, r->context_); !s.ok()) return s;
  if (Status s = SceneRenderer::create(r->renderer_); !s.ok()) return s;
  out = std::move(r);
  return Status::success();
}

OffscreenRenderer::~OffscreenRenderer() = default;

Status OffscreenRenderer::draw(const OffscreenView& view, Image& out) {
  if (view.size.width != size_.width || view.size.height != size_.height)
    return Status::failed("the view's size is not the renderer's");
  const Scene& scene = *view.scene;
  if (view.model && view.model != robotModel_) {
    robot_ = std::make_unique<RobotGeometry>(*view.model);
    robotModel_ = view.model;
  }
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
      robot_->build(*view.motion, frame, robotBody, &contacts);
      robotContacts = std::find(contacts.begin(), contacts.end(), true) != contacts.end();
    }
  } else if (view.time && view.plan && view.model && view.layers.has(Layer::Robot)) {
    const Eigen::VectorXd q = standingConfiguration(*view.model);
    const PlanState state = PlanPlayback(*view.plan).at(*view.time);
    robot_->build(standingBase(*view.model, q, state.robot), q, robotBody);
  }

  DrawList simulated;
  if (view.motion && view.simulated && !view.simulated->frames.empty() && view.model)
    buildSimulatedBody(*robot_, scene, *view.simulated,
                       frameAt(*view.simulated, view.time.value_or(0.0)), simulated);

  Frame frame;
  frame.scene = &scene;
  frame.robot = robotBody.empty() ? nullptr : &robotBody;
  frame.simulated = simulated.empty() ? nullptr : &simulated;
  frame.robotContacts = robotContacts;
  frame.plan = view.plan;
  frame.roadmaps = view.roadmaps;
  frame.turningRadius = view.turningRadius.value_or(scene.planner.turning_radius);
  frame.time = view.motion ? std::nullopt : view.time;
  frame.box = boxPose;
  frame.layers = view.layers;
  frame.footprints = &view.world->footprints();
  frame.caption = view.caption;
  const CameraView camera = view.perspective ? OrbitCamera::frame(scene.bounds, view.size).view()
                                             : TopCamera::frame(scene.bounds, view.size, 0.05,
                                                                {0, renderer_->legendWidth(frame)})
                                                   .view();
  if (Status s = renderer_->draw(*context_, camera, frame); !s.ok()) return s;
  return context_->readPixels(out);
}

Status renderOffscreen(const OffscreenView& view, Image& out) {
  std::unique_ptr<OffscreenRenderer> renderer;
  if (Status s = OffscreenRenderer::create(view.size, renderer); !s.ok()) return s;
  return renderer->draw(view, out);
}

}  // namespace pivot::render
