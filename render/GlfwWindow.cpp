#include "GlfwWindow.h"

#include "Gl.h"
// Our GL declarations come from Gl.h; GLFW must not include the legacy GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace pivot::render {
namespace {

// GLFW reports errors through a callback; the latest one explains a failed call.
thread_local std::string lastGlfwError;

void recordError(int, const char* description) {
  lastGlfwError = description ? description : "";
}

}  // namespace

Status GlfwWindow::create(const std::string& title, Size size, std::unique_ptr<GlfwWindow>& out,
                          bool visible) {
  out.reset();
  if (size.width <= 0 || size.height <= 0)
    return Status::failed("window size " + std::to_string(size.width) + "x" +
                          std::to_string(size.height) + " is empty");
  glfwSetErrorCallback(recordError);
  if (glfwInit() != GLFW_TRUE)
    return Status::noDisplay("GLFW cannot start: " +
                             (lastGlfwError.empty() ? std::string("no display") : lastGlfwError));
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    const std::string why = lastGlfwError.empty() ? "no OpenGL 3.3 core context" : lastGlfwError;
    glfwTerminate();
    return Status::noDisplay("cannot open a window: " + why);
  }
  std::unique_ptr<GlfwWindow> w(new GlfwWindow());
  w->window_ = window;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  out = std::move(w);
  return Status::success();
}

GlfwWindow::~GlfwWindow() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

Status GlfwWindow::makeCurrent() {
  glfwMakeContextCurrent(window_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return Status::success();
}

Size GlfwWindow::size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

Status GlfwWindow::readPixels(Image& out) {
  if (Status s = makeCurrent(); !s.ok()) return s;
  const Size s = size();
  out.width = s.width;
  out.height = s.height;
  out.rgba.assign(static_cast<std::size_t>(s.width) * s.height * 4, 0);
  std::vector<std::uint8_t> flipped(out.rgba.size());
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
  const std::size_t row = static_cast<std::size_t>(s.width) * 4;
  for (int y = 0; y < s.height; ++y)
    std::copy_n(flipped.data() + (s.height - 1 - y) * row, row, out.rgba.data() + y * row);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return Status::failed("OpenGL error " + std::to_string(e) + " reading the window");
  return Status::success();
}

void GlfwWindow::swapBuffers() {
  glfwSwapBuffers(window_);
}

bool GlfwWindow::shouldClose() const {
  return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

}  // namespace pivot::render
