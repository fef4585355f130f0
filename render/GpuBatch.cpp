#include "GpuBatch.h"

#include <algorithm>
#include <cstddef>

#include "Gl.h"

namespace pivot::render {
namespace {

void vertexLayout() {
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, nx)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, r)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
}

void markerLayout() {
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex),
                        reinterpret_cast<void*>(offsetof(MarkerVertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex),
                        reinterpret_cast<void*>(offsetof(MarkerVertex, r)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex),
                        reinterpret_cast<void*>(offsetof(MarkerVertex, size)));
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(MarkerVertex),
                        reinterpret_cast<void*>(offsetof(MarkerVertex, shape)));
  for (GLuint i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
}

}  // namespace

GpuBatch::GpuBatch() {
  for (Buffer* b : {&triangles_, &lines_, &markers_}) {
    glGenVertexArrays(1, &b->vao);
    glGenBuffers(1, &b->vbo);
    glBindVertexArray(b->vao);
    glBindBuffer(GL_ARRAY_BUFFER, b->vbo);
    if (b == &markers_)
      markerLayout();
    else
      vertexLayout();
  }
  glBindVertexArray(0);
}

GpuBatch::~GpuBatch() {
  for (Buffer* b : {&triangles_, &lines_, &markers_}) {
    glDeleteBuffers(1, &b->vbo);
    glDeleteVertexArrays(1, &b->vao);
  }
}

void GpuBatch::send(Buffer& b, const void* data, std::size_t count, std::size_t stride,
                    bool appendOnly) {
  glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (count > b.capacity) {
    // Room to grow, so a roadmap stepping forward does not reallocate at every event.
    b.capacity = std::max<std::size_t>(count, b.capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(b.capacity * stride), nullptr,
                 GL_DYNAMIC_DRAW);
    b.count = 0;
  }
  const std::size_t from = appendOnly ? std::min(b.count, count) : 0;
  if (count > from)
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(from * stride),
                    static_cast<GLsizeiptr>((count - from) * stride), bytes + from * stride);
  b.count = count;
}

void GpuBatch::upload(const DrawList& list, bool appendOnly) {
  send(triangles_, list.triangles.data(), list.triangles.size(), sizeof(Vertex), appendOnly);
  send(lines_, list.lines.data(), list.lines.size(), sizeof(Vertex), appendOnly);
  send(markers_, list.markers.data(), list.markers.size(), sizeof(MarkerVertex), appendOnly);
}

void GpuBatch::drawTriangles(std::size_t count) const {
  const std::size_t n = std::min(count, triangles_.count);
  if (n == 0) return;
  glBindVertexArray(triangles_.vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(n));
}

void GpuBatch::drawLines(std::size_t count) const {
  const std::size_t n = std::min(count, lines_.count);
  if (n == 0) return;
  glBindVertexArray(lines_.vao);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(n));
}

void GpuBatch::drawLines(std::size_t first, std::size_t end) const {
  const std::size_t e = std::min(end, lines_.count);
  if (e <= first) return;
  glBindVertexArray(lines_.vao);
  glDrawArrays(GL_LINES, static_cast<GLint>(first), static_cast<GLsizei>(e - first));
}

void GpuBatch::drawMarkers(std::size_t count) const {
  const std::size_t n = std::min(count, markers_.count);
  if (n == 0) return;
  glBindVertexArray(markers_.vao);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
}

}  // namespace pivot::render
