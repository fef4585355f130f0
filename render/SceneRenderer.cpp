#include "SceneRenderer.h"

#include <cmath>
#include <string>

#include "Gl.h"
#include "Legend.h"
#include "Palette.h"
#include "SceneGeometry.h"
#include "Shaders.h"

namespace pivot::render {
namespace {

Status compile(GLenum type, const char* source, GLuint& shader) {
  shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return Status::success();
  char log[1024] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  return Status::failed(std::string("shader does not compile: ") + log);
}

Status link(const char* vertex, const char* fragment, unsigned& program) {
  GLuint vs = 0, fs = 0;
  Status s = compile(GL_VERTEX_SHADER, vertex, vs);
  if (s.ok()) s = compile(GL_FRAGMENT_SHADER, fragment, fs);
  if (s.ok()) {
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[1024] = {};
      glGetProgramInfoLog(program, sizeof log, nullptr, log);
      s = Status::failed(std::string("shaders do not link: ") + log);
    }
  }
  if (vs != 0) glDeleteShader(vs);
  if (fs != 0) glDeleteShader(fs);
  return s;
}

// Pixel coordinates (row 0 at the top) to clip space, for the legend's markers.
Eigen::Matrix4f pixelsToClip(Size viewport) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / static_cast<float>(std::max(viewport.width, 1));
  m(1, 1) = -2.0f / static_cast<float>(std::max(viewport.height, 1));
  m(0, 3) = -1.0f;
  m(1, 3) = 1.0f;
  return m;
}

bool graspsDrawn(const Frame& f) {
  if (f.roadmaps == nullptr || !f.layers.has(Layer::Grasps)) return false;
  for (std::size_t g = 0; g < f.roadmaps->grasps.size(); ++g)
    if (f.layers.showsGrasp(static_cast<int>(g)) && f.roadmaps->grasps[g].nodeCount() > 0)
      return true;
  return false;
}

}  // namespace

Status SceneRenderer::create(std::unique_ptr<SceneRenderer>& out) {
  out.reset();
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  Status s = link(shaders::kMeshVertex, shaders::kMeshFragment, r->mesh_.id);
  if (s.ok()) s = link(shaders::kMarkerVertex, shaders::kMarkerFragment, r->marker_.id);
  if (s.ok()) s = link(shaders::kTextVertex, shaders::kTextFragment, r->text_.id);
  if (s.ok()) s = TextAtlas::create(r->atlas_);
  if (!s.ok()) return s;
  r->mesh_.worldToClip = glGetUniformLocation(r->mesh_.id, "worldToClip");
  r->mesh_.lit = glGetUniformLocation(r->mesh_.id, "lit");
  r->marker_.worldToClip = glGetUniformLocation(r->marker_.id, "worldToClip");
  r->text_.viewport = glGetUniformLocation(r->text_.id, "viewport");
  r->text_.atlas = glGetUniformLocation(r->text_.id, "atlas");

  glGenVertexArrays(1, &r->textVao_);
  glGenBuffers(1, &r->textVbo_);
  glBindVertexArray(r->textVao_);
  glBindBuffer(GL_ARRAY_BUFFER, r->textVbo_);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                        reinterpret_cast<void*>(offsetof(TextVertex, x)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                        reinterpret_cast<void*>(offsetof(TextVertex, u)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(TextVertex),
                        reinterpret_cast<void*>(offsetof(TextVertex, r)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  glBindVertexArray(0);

  r->room_ = std::make_unique<GpuBatch>();
  r->trails_ = std::make_unique<GpuBatch>();
  r->perFrame_ = std::make_unique<GpuBatch>();
  r->overlay_ = std::make_unique<GpuBatch>();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " setting up the renderer");
  out = std::move(r);
  return Status::success();
}

SceneRenderer::~SceneRenderer() {
  releaseBackground();
  roadmaps_.clear();
  room_.reset();
  trails_.reset();
  perFrame_.reset();
  overlay_.reset();
  atlas_.reset();
  if (textVbo_ != 0) glDeleteBuffers(1, &textVbo_);
  if (textVao_ != 0) glDeleteVertexArrays(1, &textVao_);
  for (const Program* p : {&mesh_, &marker_, &text_})
    if (p->id != 0) glDeleteProgram(p->id);
}

std::vector<LegendEntry> SceneRenderer::legendFor(const Frame& f) {
  using S = LegendEntry::Swatch;
  std::vector<LegendEntry> out;
  const LayerSet& l = f.layers;
  if (l.has(Layer::Boxes)) {
    out.push_back({S::Box, {}, palette::kStartBox, f.time ? "box" : "box at start"});
    out.push_back({S::Box, {}, palette::kGoalBox, "box at goal"});
  }
  if (l.has(Layer::Obstacles) && !f.scene->obstacles.empty())
    out.push_back({S::Box, {}, palette::kObstacle, "obstacle"});
  if (l.has(Layer::Footprints) && f.footprints != nullptr && !f.scene->obstacles.empty())
    out.push_back({S::Band, {}, palette::kFootprintOutline, "footprint (planning)"});
  const RoadmapState* r = f.roadmaps;
  if (r != nullptr && l.has(Layer::Object) && r->object.nodeCount() > 0) {
    out.push_back({S::Marker, MarkerShape::Square, palette::kGuard, "guard"});
    out.push_back({S::Marker, MarkerShape::Diamond, palette::kConnector, "connector"});
    out.push_back({S::Marker, MarkerShape::Triangle, palette::kCritical, "critical"});
    out.push_back({S::Band, {}, palette::kObjectEdge, "object roadmap"});
  }
  if (graspsDrawn(f))
    for (std::size_t g = 0; g < r->grasps.size(); ++g)
      if (l.showsGrasp(static_cast<int>(g)) && r->grasps[g].nodeCount() > 0)
        out.push_back({S::Marker, MarkerShape::Disc, palette::graspColour(static_cast<int>(g)),
                       "grasp " + std::to_string(g) + " roadmap"});
  if (r != nullptr && l.has(Layer::Diffusion) && l.has(Layer::Grasps)) {
    bool any = false;
    for (const Roadmap& g : r->grasps)
      for (const RoadmapNode& n : g.nodes()) any = any || n.kind == NodeKind::Diffusion;
    if (any) out.push_back({S::Marker, MarkerShape::Ring, palette::kDiffusion, "diffusion node"});
  }
  if (r != nullptr && l.has(Layer::Regrasp) && r->regrasp.nodeCount() > 0)
    out.push_back({S::Marker, MarkerShape::Disc, palette::kRegraspNode, "regrasp roadmap"});
  if (r != nullptr && l.has(Layer::Walk) && r->walk.nodeCount() > 0)
    out.push_back({S::Band, {}, palette::kWalkEdge, "walking roadmap"});
  if (f.plan != nullptr && l.has(Layer::Plan)) {
    out.push_back({S::Band, {}, palette::kTransferTrail, "box carried (its centre)"});
    out.push_back({S::Band, {}, palette::kTransitTrail, "robot walking"});
    out.push_back({S::Band, {}, palette::kFootprint, "robot's footprint, every 0.5 m"});
    out.push_back({S::Band, {}, palette::kSupportEdge, "supporting edge (pivots on it)"});
    if (f.plan->regrasps() > 0)
      out.push_back({S::Marker, MarkerShape::Disc, palette::kRegrasp, "regrasp"});
  }
  if (f.robot != nullptr && f.robotContacts && l.has(Layer::Robot) && l.has(Layer::Contacts))
    out.push_back({S::Box, {}, palette::kContact, "link touching"});
  if (f.simulated != nullptr && l.has(Layer::Robot))
    out.push_back({S::Box, {}, palette::kSimulated, "simulated (MuJoCo)"});
  return out;
}

int SceneRenderer::legendWidth(const Frame& f) const {
  if (f.scene == nullptr || !f.layers.has(Layer::Legend)) return 0;
  const std::vector<LegendEntry> entries = legendFor(f);
  return entries.empty() ? 0 : static_cast<int>(std::ceil(legendPanelWidth(entries, *atlas_))) + 16;
}

Status SceneRenderer::prepareRoom(const CameraView& camera, const Frame& f) {
  const std::uint32_t footprints =
      f.footprints != nullptr ? static_cast<std::uint32_t>(Layer::Footprints) : 0u;
  const CacheKey room{f.scene, f.sceneVersion, camera.metersPerPixel,
                      f.layers.bits & (static_cast<std::uint32_t>(Layer::Grid) |
                                       static_cast<std::uint32_t>(Layer::Obstacles) | footprints)};
  if (!(room == roomKey_)) {
    DrawList list;
    if (Status s = buildRoom(*f.scene, camera, f.layers, list, f.footprints); !s.ok()) return s;
    room_->upload(list);
    roomKey_ = room;
  }
  const CacheKey trails{f.plan, f.planVersion, camera.metersPerPixel, 0};
  if (!(trails == trailsKey_)) {
    DrawList list;
    if (f.plan != nullptr) buildPlanTrails(*f.scene, *f.plan, camera, list);
    trails_->upload(list);
    trailsKey_ = trails;
  }
  return Status::success();
}

void SceneRenderer::prepareRoadmaps(const Frame& f) {
  const RoadmapState* r = f.roadmaps;
  if (r == nullptr) return;
  const CacheKey key{f.scene, f.sceneVersion, f.turningRadius, 0};
  const std::size_t wanted = 3 + r->grasps.size();
  if (!(key == roadmapKey_) || roadmaps_.size() != wanted) {
    roadmaps_.clear();
    std::vector<RoadmapRef> refs = {
        {RoadmapRef::Kind::Object, 0}, {RoadmapRef::Kind::Regrasp, 0}, {RoadmapRef::Kind::Walk, 0}};
    for (std::size_t g = 0; g < r->grasps.size(); ++g)
      refs.push_back({RoadmapRef::Kind::Grasp, static_cast<int>(g)});
    for (const RoadmapRef& ref : refs)
      roadmaps_.push_back({RoadmapGeometry(*f.scene, ref, f.turningRadius),
                           std::make_unique<GpuBatch>(), std::make_unique<GpuBatch>()});
    roadmapKey_ = key;
  }
  for (RoadmapDrawing& d : roadmaps_) {
    const Roadmap& roadmap = r->roadmap(d.geometry.ref());
    const std::size_t lines = d.geometry.drawing().lines.size(),
                      markers = d.geometry.drawing().markers.size(),
                      diffusion = d.geometry.diffusion().markers.size();
    const bool isRegrasp = d.geometry.ref().kind == RoadmapRef::Kind::Regrasp;
    d.geometry.sync(roadmap, isRegrasp ? std::span<const PlanarPath>(r->regraspWalks)
                                       : std::span<const PlanarPath>());
    const bool grew = d.geometry.drawing().lines.size() != lines ||
                      d.geometry.drawing().markers.size() != markers ||
                      d.geometry.diffusion().markers.size() != diffusion;
    if (grew || !d.geometry.appendedOnly()) {
      d.batch->upload(d.geometry.drawing(), d.geometry.appendedOnly());
      d.diffusion->upload(d.geometry.diffusion(), d.geometry.appendedOnly());
    }
  }
}

void SceneRenderer::useMesh(const CameraView& camera, bool lit) {
  glUseProgram(mesh_.id);
  glUniformMatrix4fv(mesh_.worldToClip, 1, GL_FALSE, camera.worldToClip.data());
  glUniform1i(mesh_.lit, lit ? 1 : 0);
}

void SceneRenderer::useMarkers(const Eigen::Matrix4f& worldToClip) {
  glUseProgram(marker_.id);
  glUniformMatrix4fv(marker_.worldToClip, 1, GL_FALSE, worldToClip.data());
}

std::vector<std::size_t> SceneRenderer::edgeCounts(const Frame& f) const {
  std::vector<std::size_t> counts(roadmaps_.size(), 0);
  if (f.roadmaps == nullptr) return counts;
  for (std::size_t i = 0; i < roadmaps_.size(); ++i) {
    const RoadmapGeometry& g = roadmaps_[i].geometry;
    if (!f.layers.showsRoadmap(g.ref())) continue;
    const Roadmap& roadmap = f.roadmaps->roadmap(g.ref());
    counts[i] = g.counts(roadmap.nodeCount(), roadmap.edgeCount()).lines;
  }
  return counts;
}

void SceneRenderer::releaseBackground() {
  if (background_.fbo != 0) glDeleteFramebuffers(1, &background_.fbo);
  if (background_.color != 0) glDeleteRenderbuffers(1, &background_.color);
  if (background_.depth != 0) glDeleteRenderbuffers(1, &background_.depth);
  background_ = Background{};
}

Status SceneRenderer::drawBackground(const CameraView& camera, const Frame& f, Size size) {
  GLint target = 0, samples = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glGetIntegerv(GL_SAMPLES, &samples);
  Background& bg = background_;
  if (bg.fbo == 0 || bg.size.width != size.width || bg.size.height != size.height ||
      bg.samples != samples) {
    releaseBackground();
    glGenFramebuffers(1, &bg.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, bg.fbo);
    auto storage = [&](unsigned& buffer, GLenum format, GLenum attachment) {
      glGenRenderbuffers(1, &buffer);
      glBindRenderbuffer(GL_RENDERBUFFER, buffer);
      if (samples > 1)
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, size.width, size.height);
      else
        glRenderbufferStorage(GL_RENDERBUFFER, format, size.width, size.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    };
    storage(bg.color, GL_RGBA8, GL_COLOR_ATTACHMENT0);
    storage(bg.depth, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
      releaseBackground();
      return Status::failed("the renderer's background framebuffer is incomplete");
    }
    bg.size = size;
    bg.samples = samples;
  }

  const std::vector<std::size_t> edges = edgeCounts(f);
  bool again = !bg.valid || bg.worldToClip != camera.worldToClip || !(bg.room == roomKey_) ||
               bg.layers != f.layers.bits || bg.grasps != f.layers.grasps ||
               bg.edges.size() != edges.size();
  for (std::size_t i = 0; !again && i < edges.size(); ++i) again = edges[i] < bg.edges[i];
  bool more = again;
  for (std::size_t i = 0; !more && i < edges.size(); ++i) more = edges[i] > bg.edges[i];

  glBindFramebuffer(GL_FRAMEBUFFER, bg.fbo);
  glViewport(0, 0, size.width, size.height);
  const bool lit = !camera.topDown;
  if (again) {
    const Rgba c = palette::kBackground;
    glClearColor(c.r, c.g, c.b, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    useMesh(camera, lit);
    room_->drawTriangles();
    bg.edges.assign(edges.size(), 0);
  }
  if (more) {
    // Edges from the bottom up: walking roadmap, object roadmap, grasps, regrasp links.
    useMesh(camera, lit);
    std::vector<std::size_t> order = {2, 0};
    for (std::size_t i = 3; i < roadmaps_.size(); ++i) order.push_back(i);
    if (roadmaps_.size() > 1) order.push_back(1);
    for (std::size_t i : order)
      if (i < roadmaps_.size()) roadmaps_[i].batch->drawLines(bg.edges[i], edges[i]);
  }
  bg.valid = true;
  bg.worldToClip = camera.worldToClip;
  bg.room = roomKey_;
  bg.layers = f.layers.bits;
  bg.grasps = f.layers.grasps;
  bg.edges = edges;

  glBindFramebuffer(GL_READ_FRAMEBUFFER, bg.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  glBlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  return Status::success();
}

void SceneRenderer::drawText(const std::vector<TextVertex>& quads, Size viewport) {
  if (quads.empty()) return;
  glUseProgram(text_.id);
  glUniform2f(text_.viewport, static_cast<float>(viewport.width),
              static_cast<float>(viewport.height));
  glUniform1i(text_.atlas, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, atlas_->texture());
  glBindVertexArray(textVao_);
  glBindBuffer(GL_ARRAY_BUFFER, textVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quads.size() * sizeof(TextVertex)),
               quads.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads.size()));
}

Status SceneRenderer::draw(RenderContext& context, const CameraView& camera, const Frame& f) {
  if (f.scene == nullptr) return Status::failed("nothing to draw: the frame has no scene");
  if (Status s = context.makeCurrent(); !s.ok()) return s;
  const Size size = context.size();
  if (Status s = prepareRoom(camera, f); !s.ok()) return s;
  prepareRoadmaps(f);

  // What moves with the playback time: rebuilt every frame, it is small.
  std::optional<PlanState> state;
  if (f.plan != nullptr && f.time) state = PlanPlayback(*f.plan).at(*f.time);
  DrawList perFrame;
  if (f.layers.has(Layer::Boxes))
    buildBoxes(*f.scene, f.plan, state ? &*state : nullptr, camera, perFrame,
               f.box ? &*f.box : nullptr);
  if (f.layers.has(Layer::Robot)) {
    if (f.robot != nullptr)
      perFrame.triangles.insert(perFrame.triangles.end(), f.robot->triangles.begin(),
                                f.robot->triangles.end());
    else if (state && state->segment >= 0)
      buildRobotFootprint(*f.scene, state->robot, camera, perFrame);
  }
  if (f.plan != nullptr && f.layers.has(Layer::Plan)) buildRegraspMarkers(*f.plan, perFrame);
  // See-through, so after every solid.
  if (f.simulated != nullptr && f.layers.has(Layer::Robot)) {
    const DrawList& sim = *f.simulated;
    perFrame.triangles.insert(perFrame.triangles.end(), sim.triangles.begin(), sim.triangles.end());
    perFrame.lines.insert(perFrame.lines.end(), sim.lines.begin(), sim.lines.end());
    perFrame.markers.insert(perFrame.markers.end(), sim.markers.begin(), sim.markers.end());
  }
  if (f.highlight != nullptr) {
    perFrame.lines.insert(perFrame.lines.end(), f.highlight->lines.begin(),
                          f.highlight->lines.end());
    perFrame.markers.insert(perFrame.markers.end(), f.highlight->markers.begin(),
                            f.highlight->markers.end());
  }
  perFrame_->upload(perFrame);

  glEnable(GL_BLEND);
  // The picture's alpha stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PROGRAM_POINT_SIZE);
  // Straight down: painter's order, later layers on top. In perspective: a depth test, with
  // floor markings a few millimetres apart in height.
  if (camera.topDown)
    glDisable(GL_DEPTH_TEST);
  else
    glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  const bool lit = !camera.topDown;

  if (Status s = drawBackground(camera, f, size); !s.ok()) return s;
  glViewport(0, 0, size.width, size.height);
  useMesh(camera, lit);
  if (f.plan != nullptr && f.layers.has(Layer::Plan)) trails_->drawTriangles();
  if (f.roadmaps != nullptr) {
    useMarkers(camera.worldToClip);
    for (const RoadmapDrawing& d : roadmaps_) {
      const RoadmapRef& ref = d.geometry.ref();
      const Roadmap& roadmap = f.roadmaps->roadmap(ref);
      const auto counts = d.geometry.counts(roadmap.nodeCount(), roadmap.edgeCount());
      if (f.layers.showsRoadmap(ref)) d.batch->drawMarkers(counts.markers);
      if (ref.kind == RoadmapRef::Kind::Grasp && f.layers.has(Layer::Diffusion) &&
          f.layers.showsGrasp(ref.grasp))
        d.diffusion->drawMarkers(counts.diffusionMarkers);
    }
  }
  useMesh(camera, lit);
  perFrame_->drawTriangles();
  perFrame_->drawLines();
  useMarkers(camera.worldToClip);
  perFrame_->drawMarkers();

  if (!f.caption.empty()) {
    std::vector<TextVertex> text;
    const double w = atlas_->width(f.caption) + 12.0, h = atlas_->lineHeight() + 8.0;
    atlas_->rect(text, 8.0, 8.0 + f.legendTop, 8.0 + w, 8.0 + f.legendTop + h,
                 palette::kLegendPanel);
    atlas_->text(text, 14.0, 12.0 + f.legendTop, f.caption, palette::kLegendText);
    drawText(text, size);
  }
  if (f.layers.has(Layer::Legend)) {
    std::vector<TextVertex> text;
    DrawList swatches;
    buildLegend(legendFor(f), *atlas_, size.width, f.legendTop, text, swatches);
    drawText(text, size);
    overlay_->upload(swatches);
    useMarkers(pixelsToClip(size));
    overlay_->drawMarkers();
  }
  glBindVertexArray(0);
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " while drawing");
  return Status::success();
}

}  // namespace pivot::render
