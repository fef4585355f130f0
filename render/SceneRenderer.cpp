#include "SceneRenderer.h"

#include <cstddef>
#include <string>

#include "Gl.h"
#include "Palette.h"
#include "Shaders.h"
#include "TopViewGeometry.h"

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

}  // namespace

Status SceneRenderer::create(std::unique_ptr<SceneRenderer>& out) {
  out.reset();
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  GLuint vs = 0, fs = 0;
  Status s = compile(GL_VERTEX_SHADER, shaders::kFlatVertex, vs);
  if (s.ok()) s = compile(GL_FRAGMENT_SHADER, shaders::kFlatFragment, fs);
  if (s.ok()) {
    r->program_ = glCreateProgram();
    glAttachShader(r->program_, vs);
    glAttachShader(r->program_, fs);
    glLinkProgram(r->program_);
    GLint ok = GL_FALSE;
    glGetProgramiv(r->program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[1024] = {};
      glGetProgramInfoLog(r->program_, sizeof log, nullptr, log);
      s = Status::failed(std::string("shaders do not link: ") + log);
    }
  }
  if (vs != 0) glDeleteShader(vs);
  if (fs != 0) glDeleteShader(fs);
  if (!s.ok()) return s;
  r->worldToClip_ = glGetUniformLocation(r->program_, "worldToClip");

  glGenVertexArrays(1, &r->vao_);
  glGenBuffers(1, &r->vbo_);
  glBindVertexArray(r->vao_);
  glBindBuffer(GL_ARRAY_BUFFER, r->vbo_);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex),
                        reinterpret_cast<void*>(offsetof(ColoredVertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex),
                        reinterpret_cast<void*>(offsetof(ColoredVertex, r)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " setting up the renderer");
  out = std::move(r);
  return Status::success();
}

SceneRenderer::~SceneRenderer() {
  if (vbo_ != 0) glDeleteBuffers(1, &vbo_);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (program_ != 0) glDeleteProgram(program_);
}

Status SceneRenderer::drawTopView(RenderContext& context, const Scene& scene, const Plan* plan) {
  if (Status s = context.makeCurrent(); !s.ok()) return s;
  const Size size = context.size();
  const TopCamera camera = TopCamera::frame(scene.bounds, size);
  TriangleList triangles;
  if (Status s = buildTopView(scene, plan, camera, triangles); !s.ok()) return s;

  glViewport(0, 0, size.width, size.height);
  const Rgba bg = palette::kBackground;
  glClearColor(bg.r, bg.g, bg.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Painter's order, no depth buffer. The picture's alpha stays opaque.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  glUseProgram(program_);
  float sx, sy, ox, oy;
  camera.clipTransform(sx, sy, ox, oy);
  glUniform4f(worldToClip_, sx, sy, ox, oy);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(triangles.vertices.size() * sizeof(ColoredVertex)),
               triangles.vertices.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.vertices.size()));
  glBindVertexArray(0);
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " while drawing");
  return Status::success();
}

}  // namespace pivot::render
