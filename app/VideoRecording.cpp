#include "VideoRecording.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "VideoEncoder.h"
#include "error/InputError.h"
#include "plan/PlanPlayback.h"
#include "trace/TraceReplay.h"

namespace pivot::app {

VideoResult recordVideo(render::OffscreenView view, const TraceFile* trace,
                        const VideoOptions& options, const std::filesystem::path& file) {
  VideoResult result;
  const bool growth = !view.motion && !view.plan;
  const double duration = view.motion ? view.motion->frames.back().t
                          : view.plan ? PlanPlayback(*view.plan).duration()
                                      : 0.0;
  const double seconds = growth ? options.growth_s : duration / options.speed;
  const int frames = std::max(2, static_cast<int>(std::ceil(seconds * options.fps)) + 1);
  std::unique_ptr<render::OffscreenRenderer> renderer;
  if (result.status = render::OffscreenRenderer::create(view.size, renderer); !result.status.ok())
    return result;
  std::optional<TraceCursor> cursor;
  if (trace && growth) cursor.emplace(trace->events, trace->header.grasps);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  VideoEncoder video(file, view.size.width, view.size.height, options.fps);
  render::Image image;
  char caption[96];
  for (int i = 0; i < frames; ++i) {
    const double u = static_cast<double>(i) / (frames - 1);
    if (cursor) {
      const std::size_t count =
          static_cast<std::size_t>(std::llround(u * static_cast<double>(trace->events.size())));
      view.roadmaps = &cursor->seek(count);
      std::snprintf(caption, sizeof caption, "%s: %zu of %zu events",
                    phaseName(cursor->state().phase), count, trace->events.size());
    } else {
      view.time = u * duration;
      std::snprintf(caption, sizeof caption, "t = %.1f s of %.1f s", *view.time, duration);
    }
    view.caption = caption;
    if (result.status = renderer->draw(view, image); !result.status.ok()) return result;
    video.write(image);
    if (options.progress) {
      if (!options.progress(i + 1, frames)) throw InputError(file.string() + ": stopped");
    } else if (tty) {
      std::fprintf(stderr, "\r  video frame %d/%d ", i + 1, frames);
    }
  }
  if (tty && !options.progress) std::fprintf(stderr, "\r%40s\r", "");
  video.finish();
  result.frames = frames;
  return result;
}

}  // namespace pivot::app
