#pragma once

#include <cstddef>

#include "DrawList.h"

namespace pivot::render {

/// A DrawList held in GPU buffers. Lists that only grow (roadmaps stepping forward) upload just
/// their new tail; drawing a shorter prefix (stepping back) uploads nothing. GL objects belong
/// to the context current at construction; destroy the batch before it.
class GpuBatch {
 public:
  GpuBatch();
  GpuBatch(const GpuBatch&) = delete;
  GpuBatch& operator=(const GpuBatch&) = delete;
  ~GpuBatch();

  /// Makes the GPU copy equal to `list`. When `list` extends what was uploaded last time (the
  /// same vertices first, `appendOnly` set by the caller who knows), only the tail is sent.
  void upload(const DrawList& list, bool appendOnly = false);

  std::size_t triangleVertices() const { return triangles_.count; }
  std::size_t lineVertices() const { return lines_.count; }
  std::size_t markerVertices() const { return markers_.count; }

  // Draw calls; the matching program must be in use. `count` limits to a prefix.
  void drawTriangles(std::size_t count = static_cast<std::size_t>(-1)) const;
  void drawLines(std::size_t count = static_cast<std::size_t>(-1)) const;
  /// Line vertices [first, end) only: what was appended since `first` was drawn.
  void drawLines(std::size_t first, std::size_t end) const;
  void drawMarkers(std::size_t count = static_cast<std::size_t>(-1)) const;

 private:
  struct Buffer {
    unsigned vao = 0, vbo = 0;
    std::size_t count = 0;     ///< vertices uploaded
    std::size_t capacity = 0;  ///< vertices the buffer holds
  };
  static void send(Buffer& b, const void* data, std::size_t count, std::size_t stride,
                   bool appendOnly);

  Buffer triangles_, lines_, markers_;
};

}  // namespace pivot::render
