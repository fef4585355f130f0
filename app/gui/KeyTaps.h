#pragma once

#include <GLFW/glfw3.h>

#include <array>
#include <vector>

namespace pivot::app {

/// Keeps short key taps. ImGui 1.86 reads keys as state once a frame (io.KeysDown), so a key
/// pressed and released between two frames never shows as down and its shortcut is lost. This
/// chains after the GLFW back end's key callback: a key released in the frame it was pressed
/// stays down for that frame and goes up at the start of the next; further taps of it in the
/// same frame are replayed one per two frames (down, then up), so each one counts. A key held
/// from an earlier frame and released after another went down in this frame (a fast chord
/// split across two frames, as when an event wakes the sleeping window) stays down for this
/// frame too. A key shown down last frame, released and pressed again in this frame's events, is
/// shown up now and down at the next, so that press counts as well. Characters typed while Ctrl
/// or Super is shown down only by such a tap (Ctrl+A, then the text at once) wait for the next
/// frame, when it shows up: ImGui's text fields drop characters while Ctrl looks held.
class KeyTaps {
 public:
  /// Installs the callback on `window`; call after ImGui_ImplGlfw_InitForOpenGL. One at a time.
  explicit KeyTaps(GLFWwindow* window);
  ~KeyTaps();
  KeyTaps(const KeyTaps&) = delete;
  KeyTaps& operator=(const KeyTaps&) = delete;

  /// Call before glfwPollEvents each frame: lets go of the taps shown last frame, presses the
  /// keys whose press had to wait a frame, and the next replayed tap of each key.
  void beginFrame();
  /// Taps still to be shown in coming frames: the window must not sleep yet.
  bool busy() const;

 private:
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onChar(GLFWwindow* window, unsigned int c);
  void key(int key, int action);
  /// Ctrl or Super is released but still shown down this frame.
  bool commandKeyHeldByTap() const;

  /// What ImGui is shown of one key this frame, besides the back end's KeysDown.
  struct Key {
    bool pressedThisFrame = false;   ///< went down during this frame's events
    bool tap = false;                ///< released already, but shown down this frame
    bool mustStayUp = false;         ///< let go at this frame's start: shown up this frame
    bool pressNext = false;          ///< pressed while it had to stay up: shown next frame
    bool releasedThisFrame = false;  ///< let go in this frame's events after showing down
    int queued = 0;                  ///< further taps, one shown per two frames
  };
  static constexpr int kKeys = 512;  ///< ImGuiIO::KeysDown's size in ImGui 1.86
  GLFWwindow* window_;
  GLFWkeyfun backend_ = nullptr;
  GLFWcharfun backendChar_ = nullptr;
  std::vector<unsigned int> heldChars_;  ///< typed while a command key was held by a tap
  std::array<Key, kKeys> keys_{};
  bool anyPressThisFrame_ = false;
};

}  // namespace pivot::app
