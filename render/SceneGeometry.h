#pragma once

#include "CameraView.h"
#include "DrawList.h"
#include "Layers.h"
#include "Status.h"
#include "collision/Footprint.h"
#include "plan/Plan.h"
#include "plan/PlanPlayback.h"
#include "scene/Scene.h"

namespace pivot::render {

/// The room: floor, 1 m grid and bounds as flat markings; obstacles as solid, lit bodies of
/// their height (meshes as their triangles); with the footprints layer and `footprints` (one per
/// obstacle, as the collision world has them), their outlines and lines as bands just above the
/// tallest obstacle, so that the top view shows them. Line widths follow the camera's scale.
/// Fails only when a mesh cannot be read.
Status buildRoom(const Scene& scene, const CameraView& camera, const LayerSet& layers,
                 DrawList& out, const std::vector<Footprint>* footprints = nullptr);

/// The plan's trails (the box's centre while held, the robot's while it walks alone) and the
/// robot's footprints every 0.5 m, as floor markings.
void buildPlanTrails(const Scene& scene, const Plan& plan, const CameraView& camera, DrawList& out);

/// Markers where the plan's regrasps happen (where each transit begins).
void buildRegraspMarkers(const Plan& plan, DrawList& out);

/// The box at goal (a ghost with its outline) and the box itself: at start, or where `state`
/// has it, solid, with its supporting edge marked when it is held (or, at start and goal, when
/// `plan` says which grasp takes it there). With `boxPose` (the box's centre, tilted while
/// pivoting) the box is drawn there instead.
void buildBoxes(const Scene& scene, const Plan* plan, const PlanState* state,
                const CameraView& camera, DrawList& out,
                const Eigen::Isometry3d* boxPose = nullptr);

/// The robot's walking footprint at `robot`, for pictures without a robot model.
void buildRobotFootprint(const Scene& scene, const Pose2& robot, const CameraView& camera,
                         DrawList& out);

}  // namespace pivot::render
