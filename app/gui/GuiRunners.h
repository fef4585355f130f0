#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "render/Image.h"
#include "render/RenderContext.h"
#include "render/Status.h"

namespace pivot::render {
class EglContext;
}

namespace pivot::app {

class GuiApp;

/// Synthetic input for one frame of an offscreen GUI.
struct InputFrame {
  Eigen::Vector2d mouse = {-1, -1};  ///< pixels; negative: outside the window
  bool leftDown = false;
  int key = 0;       ///< an index into ImGuiIO::KeysDown (GuiKeys.h), 0 for none
  std::string text;  ///< characters typed in this frame (UTF-8)
  bool ctrl = false, shift = false, alt = false;
};

struct WidgetRect;
/// The frames of a mouse click in the middle of a widget: over it, down, up, and one more for
/// ImGui to act on it.
std::vector<InputFrame> clickOn(const WidgetRect& widget);

/// The GUI drawn offscreen through EGL one frame at a time, for scripts and benchmarks: the
/// context, Dear ImGui with its OpenGL 3 back end, and the app. One at a time (ImGui's context
/// is global).
class OffscreenGui {
 public:
  /// Throws InputError for a scene that cannot be read; a status for a context that cannot be
  /// made (NoDisplay without EGL).
  static render::Status create(const std::filesystem::path& scene, render::Size size,
                               std::unique_ptr<OffscreenGui>& out);
  ~OffscreenGui();
  OffscreenGui(const OffscreenGui&) = delete;
  OffscreenGui& operator=(const OffscreenGui&) = delete;

  GuiApp& app() { return *app_; }
  /// Builds and draws one frame with this input, `dt` seconds after the last, and waits until
  /// the GL has finished it; `picture` (when given) gets the window's pixels.
  render::Status frame(const InputFrame& input, double dt, render::Image* picture = nullptr);

 private:
  OffscreenGui() = default;
  struct ImGuiSession;
  std::unique_ptr<render::EglContext> context_;
  std::unique_ptr<ImGuiSession> imgui_;
  std::unique_ptr<GuiApp> app_;
};

/// The GUI in a desktop window until the user quits, or for `frames` frames when that is > 0
/// (smoke tests), or for `quitAfter_s` seconds when that is > 0 (then it says on `err` how many
/// frames it drew). The window sleeps while nothing animates and no input comes. Returns an
/// exit code; `err` gets what went wrong.
int runDesktopGui(const std::filesystem::path& scene, render::Size size, int frames,
                  double quitAfter_s, std::ostream& err);

/// The same GUI offscreen through EGL, driven by a pivot-gui-script/1 file; snapshots go to
/// `out`. Exit 0 when every action ran and every expectation held, 1 when one did not, 2 for a
/// bad script or scene, 3 without an EGL display.
int runHeadlessGui(const std::filesystem::path& scene, const std::filesystem::path& script,
                   const std::filesystem::path& out, render::Size size, std::ostream& log,
                   std::ostream& err);

}  // namespace pivot::app
