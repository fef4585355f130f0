#pragma once

#include <filesystem>
#include <functional>

#include "render/OffscreenView.h"
#include "trace/TraceJson.h"

namespace pivot::app {

struct VideoOptions {
  int fps = 30;
  double speed = 10.0;     ///< playback seconds per second of video
  double growth_s = 20.0;  ///< a trace's video: its length
  /// Called after each frame with the frames done and their total; false stops the video
  /// (InputError "stopped", no file). Without it, progress goes to stderr when a terminal.
  std::function<bool(int, int)> progress;
};

struct VideoResult {
  render::Status status;  ///< drawing failed (NoDisplay: no EGL display)
  int frames = 0;
};

/// Draws `view` frame after frame into a video (VideoEncoder): with a motion or a plan, its
/// playback from start to end at options.speed times real time, the time in a caption; with
/// only `trace`, its roadmaps growing event by event over options.growth_s, the phase and the
/// event count in a caption. Progress on stderr when it is a terminal. Throws InputError when
/// ffmpeg is missing or fails.
VideoResult recordVideo(render::OffscreenView view, const TraceFile* trace,
                        const VideoOptions& options, const std::filesystem::path& file);

}  // namespace pivot::app
