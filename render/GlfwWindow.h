#pragma once

#include <memory>
#include <string>

#include "Image.h"
#include "RenderContext.h"

struct GLFWwindow;

namespace pivot::render {

/// A desktop window with an OpenGL 3.3 core context (GLFW), 4x multisampled where the display
/// offers it. The only part of the renderer that touches GLFW: headless pictures never do.
class GlfwWindow final : public RenderContext {
 public:
  /// Opens the window; NoDisplay when GLFW cannot reach a display (no X server, no GL).
  static Status create(const std::string& title, Size size, std::unique_ptr<GlfwWindow>& out,
                       bool visible = true);

  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;
  ~GlfwWindow() override;

  Status makeCurrent() override;
  /// The framebuffer's size in pixels (larger than the window's on high-density screens).
  Size size() const override;

  /// Reads the back buffer (what was drawn since the last swap), row 0 at the top.
  Status readPixels(Image& out);
  void swapBuffers();
  bool shouldClose() const;
  GLFWwindow* handle() const { return window_; }

 private:
  GlfwWindow() = default;
  GLFWwindow* window_ = nullptr;
};

}  // namespace pivot::render
