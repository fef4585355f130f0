#pragma once

#include <filesystem>
#include <iosfwd>

#include "render/RenderContext.h"

namespace pivot::app {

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
