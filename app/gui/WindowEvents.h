#pragma once

#include <GLFW/glfw3.h>

#include <cstdint>

namespace pivot::app {

/// Counts a window's input and window events, chained after the callbacks already installed
/// (ImGui's back end, KeyTaps), so the frame loop can tell whether waiting for events ended
/// because of one or because its timeout passed. One at a time.
class WindowEvents {
 public:
  /// Installs the callbacks on `window`; call after the others are installed.
  explicit WindowEvents(GLFWwindow* window);
  ~WindowEvents();
  WindowEvents(const WindowEvents&) = delete;
  WindowEvents& operator=(const WindowEvents&) = delete;

  /// Events seen so far.
  std::uint64_t count() const { return count_; }

 private:
  struct Previous {
    GLFWkeyfun key = nullptr;
    GLFWcharfun character = nullptr;
    GLFWmousebuttonfun button = nullptr;
    GLFWcursorposfun cursor = nullptr;
    GLFWcursorenterfun enter = nullptr;
    GLFWscrollfun scroll = nullptr;
    GLFWwindowsizefun size = nullptr;
    GLFWwindowfocusfun focus = nullptr;
    GLFWwindowrefreshfun refresh = nullptr;
    GLFWwindowclosefun close = nullptr;
  };
  GLFWwindow* window_;
  Previous previous_;
  std::uint64_t count_ = 0;
};

}  // namespace pivot::app
