#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "CameraView.h"
#include "DrawList.h"
#include "GpuBatch.h"
#include "Layers.h"
#include "Legend.h"
#include "RenderContext.h"
#include "RoadmapGeometry.h"
#include "Status.h"
#include "TextAtlas.h"
#include "collision/Footprint.h"
#include "plan/Plan.h"
#include "plan/PlanPlayback.h"
#include "scene/Scene.h"
#include "trace/TraceReplay.h"

namespace pivot::render {

/// What one picture shows. Only `scene` is required. The versions tell the renderer when the
/// scene or the plan changed in place (the GUI's edits): bump them, and the cached geometry is
/// built again; otherwise it stays on the GPU from frame to frame.
struct Frame {
  const Scene* scene = nullptr;
  std::uint64_t sceneVersion = 0;
  const Plan* plan = nullptr;
  std::uint64_t planVersion = 0;
  /// A trace step: every roadmap as it stood then, and the trace's turning radius.
  const RoadmapState* roadmaps = nullptr;
  double turningRadius = 0.5;
  /// A playback time on the plan: the box (and the robot's footprint) drawn there.
  std::optional<double> time;
  /// The robot's body at its configuration (triangles), drawn instead of its footprint.
  const DrawList* robot = nullptr;
  /// Some of the robot's links are drawn in the contact colour (the legend says so).
  bool robotContacts = false;
  /// The physics replay's robot and box (see-through, in one colour) over the planned ones.
  const DrawList* simulated = nullptr;
  /// The box's full pose (a whole-body motion's frame, tilted while pivoting), drawn instead of
  /// the flat box at start or at the playback time.
  std::optional<Eigen::Isometry3d> box;
  /// Each obstacle's footprint, for the footprints layer (from the scene's collision world).
  const std::vector<Footprint>* footprints = nullptr;
  /// Lines and markers drawn over everything, e.g. the GUI's handles and selected node.
  const DrawList* highlight = nullptr;
  LayerSet layers = LayerSet::defaults();
  /// Pixels from the top of the picture to the legend (below a menu bar, say).
  int legendTop = 0;
  /// A line of text in the picture's top-left corner (contact sheets), or nothing.
  std::string caption;
};

/// The one renderer of the window and of headless pictures: OpenGL 3.3 core, drawing a Frame
/// from a camera into the current context's framebuffer. Geometry that only changes with the
/// scene, the plan or the trace step stays in GPU buffers between frames; roadmaps stepping
/// forward upload only their new nodes and edges. Its GL objects belong to the context that
/// was current at create(); destroy the renderer before that context.
class SceneRenderer {
 public:
  /// Compiles the shaders and makes the buffers; a context must be current.
  static Status create(std::unique_ptr<SceneRenderer>& out);

  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  ~SceneRenderer();

  /// Clears and draws `frame` into `context` as `camera` sees it.
  Status draw(RenderContext& context, const CameraView& camera, const Frame& frame);

  /// The legend's lines for `frame`: only what the picture shows.
  static std::vector<LegendEntry> legendFor(const Frame& frame);
  /// The legend's width in pixels with its margins (0 without a legend layer): a top camera
  /// keeps that much free on the right.
  int legendWidth(const Frame& frame) const;

 private:
  SceneRenderer() = default;
  Status prepareRoom(const CameraView& camera, const Frame& frame);
  void prepareRoadmaps(const Frame& frame);
  /// Brings the background (room and roadmap edges) up to the frame and copies it into the
  /// target framebuffer.
  Status drawBackground(const CameraView& camera, const Frame& frame, Size size);
  /// Line vertices to draw of each roadmap, in roadmaps_ order (0 for a hidden one).
  std::vector<std::size_t> edgeCounts(const Frame& frame) const;
  void useMesh(const CameraView& camera, bool lit);
  void useMarkers(const Eigen::Matrix4f& worldToClip);
  void drawText(const std::vector<TextVertex>& quads, Size viewport);

  struct Program {
    unsigned id = 0;
    int worldToClip = -1, lit = -1, viewport = -1, atlas = -1;
  };
  Program mesh_, marker_, text_;
  unsigned textVao_ = 0, textVbo_ = 0;
  std::unique_ptr<TextAtlas> atlas_;

  // The room and the plan's trails depend on the line widths, so on the camera's scale too.
  struct CacheKey {
    const void* source = nullptr;
    std::uint64_t version = 0;
    double metersPerPixel = 0.0;
    std::uint32_t layers = 0;
    bool operator==(const CacheKey&) const = default;
  };
  std::unique_ptr<GpuBatch> room_, trails_, perFrame_, overlay_;
  CacheKey roomKey_, trailsKey_;

  struct RoadmapDrawing {
    RoadmapGeometry geometry;
    std::unique_ptr<GpuBatch> batch, diffusion;
  };
  std::vector<RoadmapDrawing> roadmaps_;  ///< object, regrasp, walk, then grasps
  CacheKey roadmapKey_;

  // The room and the roadmaps' edges drawn once into an offscreen framebuffer of the target's
  // size and samples (colour and depth), copied into the target every frame. Tens of
  // thousands of curve segments cost llvmpipe hundreds of milliseconds; a copy costs a few.
  // A step forward draws only the new edges into it; anything else draws it again.
  struct Background {
    unsigned fbo = 0, color = 0, depth = 0;
    Size size;
    int samples = -1;
    bool valid = false;
    Eigen::Matrix4f worldToClip = Eigen::Matrix4f::Zero();
    CacheKey room;
    std::uint32_t layers = 0;
    std::uint64_t grasps = 0;
    std::vector<std::size_t> edges;  ///< line vertices drawn, per roadmap
  };
  Background background_;
  void releaseBackground();
};

}  // namespace pivot::render
