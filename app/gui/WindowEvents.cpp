#include "WindowEvents.h"

namespace pivot::app {

namespace {

WindowEvents* active = nullptr;  // GLFW callbacks are plain functions

}  // namespace

WindowEvents::WindowEvents(GLFWwindow* window) : window_(window) {
  active = this;
  // Each callback counts the event, then calls the one it replaced.
  previous_.key = glfwSetKeyCallback(window, [](GLFWwindow* w, int k, int s, int a, int m) {
    ++active->count_;
    if (active->previous_.key) active->previous_.key(w, k, s, a, m);
  });
  previous_.character = glfwSetCharCallback(window, [](GLFWwindow* w, unsigned c) {
    ++active->count_;
    if (active->previous_.character) active->previous_.character(w, c);
  });
  previous_.button = glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int b, int a, int m) {
    ++active->count_;
    if (active->previous_.button) active->previous_.button(w, b, a, m);
  });
  previous_.cursor = glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    ++active->count_;
    if (active->previous_.cursor) active->previous_.cursor(w, x, y);
  });
  previous_.enter = glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int e) {
    ++active->count_;
    if (active->previous_.enter) active->previous_.enter(w, e);
  });
  previous_.scroll = glfwSetScrollCallback(window, [](GLFWwindow* w, double x, double y) {
    ++active->count_;
    if (active->previous_.scroll) active->previous_.scroll(w, x, y);
  });
  previous_.size = glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int x, int y) {
    ++active->count_;
    if (active->previous_.size) active->previous_.size(w, x, y);
  });
  previous_.focus = glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int f) {
    ++active->count_;
    if (active->previous_.focus) active->previous_.focus(w, f);
  });
  previous_.refresh = glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) {
    ++active->count_;
    if (active->previous_.refresh) active->previous_.refresh(w);
  });
  previous_.close = glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
    ++active->count_;
    if (active->previous_.close) active->previous_.close(w);
  });
}

WindowEvents::~WindowEvents() {
  glfwSetKeyCallback(window_, previous_.key);
  glfwSetCharCallback(window_, previous_.character);
  glfwSetMouseButtonCallback(window_, previous_.button);
  glfwSetCursorPosCallback(window_, previous_.cursor);
  glfwSetCursorEnterCallback(window_, previous_.enter);
  glfwSetScrollCallback(window_, previous_.scroll);
  glfwSetWindowSizeCallback(window_, previous_.size);
  glfwSetWindowFocusCallback(window_, previous_.focus);
  glfwSetWindowRefreshCallback(window_, previous_.refresh);
  glfwSetWindowCloseCallback(window_, previous_.close);
  active = nullptr;
}

}  // namespace pivot::app
