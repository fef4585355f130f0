#include "KeyTaps.h"

#include <imgui.h>

namespace pivot::app {

namespace {

KeyTaps* active = nullptr;  // GLFW key callbacks are plain functions

// The back end sets the modifiers from KeysDown on every key event; so must we.
void refreshModifiers(ImGuiIO& io) {
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}

}  // namespace

KeyTaps::KeyTaps(GLFWwindow* window) : window_(window) {
  active = this;
  backend_ = glfwSetKeyCallback(window, &KeyTaps::onKey);
  backendChar_ = glfwSetCharCallback(window, &KeyTaps::onChar);
}

KeyTaps::~KeyTaps() {
  glfwSetKeyCallback(window_, backend_);
  glfwSetCharCallback(window_, backendChar_);
  active = nullptr;
}

bool KeyTaps::busy() const {
  for (const Key& k : keys_)
    if (k.tap || k.mustStayUp || k.pressNext || k.queued > 0) return true;
  return !heldChars_.empty();
}

void KeyTaps::onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (!active) return;
  if (active->backend_) active->backend_(window, key, scancode, action, mods);
  active->key(key, action);
}

void KeyTaps::onChar(GLFWwindow* window, unsigned int c) {
  if (!active) return;
  if (active->commandKeyHeldByTap() || !active->heldChars_.empty())
    active->heldChars_.push_back(c);  // kept in order behind those already held
  else if (active->backendChar_)
    active->backendChar_(window, c);
}

bool KeyTaps::commandKeyHeldByTap() const {
  for (const int key :
       {GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL, GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER})
    if (keys_[static_cast<std::size_t>(key)].tap) return true;
  return false;
}

void KeyTaps::key(int key, int action) {
  if (key < 0 || key >= kKeys) return;
  Key& k = keys_[static_cast<std::size_t>(key)];
  ImGuiIO& io = ImGui::GetIO();
  if (action == GLFW_PRESS) {
    if (k.mustStayUp || k.tap || k.releasedThisFrame) {
      // ImGui must see the key up between two presses: show this one next frame.
      io.KeysDown[key] = k.tap;
      k.pressNext = true;
    } else {
      k.pressedThisFrame = true;
    }
    anyPressThisFrame_ = true;
  } else if (action == GLFW_RELEASE) {
    if (k.pressNext) {
      k.pressNext = false;
      ++k.queued;
      io.KeysDown[key] = k.tap;
    } else if (k.pressedThisFrame) {
      io.KeysDown[key] = true;  // shown down for this frame, let go at the next
      k.tap = true;
    } else if (anyPressThisFrame_) {
      // Held since an earlier frame and let go just after another key went down: a chord
      // (Ctrl pressed a frame before S), so it is still down for this frame.
      io.KeysDown[key] = true;
      k.tap = true;
    } else {
      k.releasedThisFrame = true;  // down last frame: pressed again now, it must show up first
    }
  }
  refreshModifiers(io);
}

void KeyTaps::beginFrame() {
  ImGuiIO& io = ImGui::GetIO();
  anyPressThisFrame_ = false;
  for (int key = 0; key < kKeys; ++key) {
    Key& k = keys_[static_cast<std::size_t>(key)];
    const bool wasTap = k.tap;
    k.pressedThisFrame = k.tap = k.mustStayUp = k.releasedThisFrame = false;
    if (wasTap) {
      io.KeysDown[key] = false;
      k.mustStayUp = true;
    } else if (k.pressNext) {
      // Shown now; let go in this frame's events, it is shown down for this frame still.
      k.pressNext = false;
      k.pressedThisFrame = true;
      io.KeysDown[key] = true;
      anyPressThisFrame_ = true;
    } else if (k.queued > 0 && !io.KeysDown[key]) {
      --k.queued;
      io.KeysDown[key] = true;
      k.tap = true;
      anyPressThisFrame_ = true;
    }
  }
  refreshModifiers(io);
  if (!commandKeyHeldByTap() && backendChar_) {
    for (const unsigned int c : heldChars_) backendChar_(window_, c);
    heldChars_.clear();
  }
}

}  // namespace pivot::app
