#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "GuiApp.h"
#include "scene/Scene.h"

namespace pivot::app {

/// A mesh obstacle's footprint in its own frame (unscaled), for picking and outlines.
struct MeshExtent {
  double half = 0.3;  ///< half the larger side of its floor footprint
};
/// Extents of the meshes seen so far, by file: read once, on first use.
using MeshExtents = std::map<std::string, MeshExtent>;

/// The picked object's floor pose and footprint size (sx, sy).
Pose2 selectionPose(const Scene& scene, const Selection& s);
void setSelectionPose(Scene& scene, const Selection& s, const Pose2& pose);
Eigen::Vector2d selectionSize(const Scene& scene, const Selection& s, MeshExtents& meshes);
/// True when the object has the same size in both scenes.
bool sameSize(const Scene& a, const Scene& b, const Selection& s);

/// The object under a floor point: the start and goal boxes first, then obstacles, last drawn
/// first.
Selection pickAt(const Scene& scene, const Eigen::Vector2d& point, MeshExtents& meshes);

/// A handle of the selected object: its yaw handle, or a corner that resizes a box obstacle.
struct EditHandle {
  enum class Kind { None, Yaw, Corner };
  Kind kind = Kind::None;
  int corner = 0;  ///< 0..3 counter-clockwise from (-x, -y)
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};
/// Handles sit `handlePx` pixels beyond the object (yaw) and on its corners.
std::vector<EditHandle> handlesOf(const Scene& scene, const Selection& s, double metersPerPixel,
                                  double handlePx, MeshExtents& meshes);
/// The handle within `pickPx` of a floor point, if any.
EditHandle handleAt(const Scene& scene, const Selection& s, const Eigen::Vector2d& point,
                    double metersPerPixel, double handlePx, double pickPx, MeshExtents& meshes);
/// Moves one corner of a box obstacle to `point`, the opposite corner staying where it was.
void resizeSelection(Scene& scene, const Selection& s, int corner, const Eigen::Vector2d& point);

}  // namespace pivot::app
