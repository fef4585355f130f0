// The GUI's own frame, offscreen through EGL on llvmpipe at 1600x1000: ImGui's panels built and
// drawn over the viewport, the frame finished by the GL (what a window waits for at its swap).
//   Editor             two_passages in the Scene tab, the mouse moving over the viewport;
//   Debugger30k        the Debug tab at the end of a trace of 30,000 events or more
//                      (diffusion-only on two_passages for 4 s), nothing changing;
//   Debugger30kStep    the same, stepping one event forward each frame;
//   PlaybackPerspective HRP-2's whole-body motion of two_passages played in perspective.
// Each reports ms_per_frame and fps; docs/benchmarks.md records the figures and the targets
// (editor 30 fps, debugger and playback 20 fps).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "gui/GuiApp.h"
#include "gui/GuiRunners.h"

namespace {

using namespace pivot;
using namespace pivot::app;

constexpr render::Size kSize{1600, 1000};
constexpr double kDt = 1.0 / 30.0;

class Gui {
 public:
  Gui() {
    if (!OffscreenGui::create(PIVOT_SOURCE_DIR "/scenes/two_passages.json", kSize, gui_).ok())
      gui_.reset();
    frames(2);  // lay the widgets out once
  }
  bool ok() const { return gui_ != nullptr; }
  GuiState& state() { return gui_->app().state(); }
  bool frame(const InputFrame& input = {}) { return gui_ && gui_->frame(input, kDt).ok(); }
  bool frames(int n) {
    for (int k = 0; k < n; ++k)
      if (!frame(rest_)) return false;
    return true;
  }
  // Clicks the button or tab with this label, as the mouse would.
  bool press(const std::string& label) {
    const auto it = state().widgets.find(label);
    if (it == state().widgets.end()) return false;
    for (const InputFrame& f : clickOn(it->second))
      if (!frame(f)) return false;
    return true;
  }
  // Runs frames until `busy` is false (a worker's job), at most `seconds`.
  template <class Busy>
  bool waitWhile(Busy busy, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    while (busy()) {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
        return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!frame(rest_)) return false;
    }
    return frames(2);
  }

 private:
  std::unique_ptr<OffscreenGui> gui_;
  InputFrame rest_;
};

void report(benchmark::State& state, double seconds, int frames) {
  state.counters["ms_per_frame"] = 1000.0 * seconds / frames;
  state.counters["fps"] = frames / seconds;
}

template <class Step>
void measure(benchmark::State& state, Step step) {
  double seconds = 0.0;
  int frames = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!step(frames)) {
      state.SkipWithError("a frame could not be drawn");
      return;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++frames;
  }
  report(state, seconds, frames);
}

void BM_GuiFrameEditor(benchmark::State& state) {
  Gui gui;
  if (!gui.ok()) {
    state.SkipWithError("no EGL display");
    return;
  }
  measure(state, [&](int k) {
    InputFrame f;
    f.mouse = {700.0 + 200.0 * std::sin(0.1 * k), 500.0 + 150.0 * std::cos(0.1 * k)};
    return gui.frame(f);
  });
}
BENCHMARK(BM_GuiFrameEditor)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The Debug tab over a trace of at least 30,000 events, at its end.
bool debugBigTrace(benchmark::State& state, Gui& gui) {
  if (!gui.ok()) {
    state.SkipWithError("no EGL display");
    return false;
  }
  gui.state().settings.method = PlannerMethod::DiffusionOnly;
  gui.state().scene.planner.time_limit_s = 4.0;
  if (!gui.press("Plan") || !gui.press("Plan") ||
      !gui.waitWhile([&] { return gui.state().job.running(); }, 60.0)) {
    state.SkipWithError("the planner did not finish");
    return false;
  }
  if (gui.state().events.size() < 30000) {
    state.SkipWithError("the trace has fewer than 30,000 events");
    return false;
  }
  state.counters["events"] = static_cast<double>(gui.state().events.size());
  return gui.press("Debug") && gui.press(">|");
}

void BM_GuiFrameDebugger30k(benchmark::State& state) {
  Gui gui;
  if (!debugBigTrace(state, gui)) return;
  measure(state, [&](int) { return gui.frame(); });
}
BENCHMARK(BM_GuiFrameDebugger30k)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_GuiFrameDebugger30kStep(benchmark::State& state) {
  Gui gui;
  if (!debugBigTrace(state, gui)) return;
  // From 2,000 events before the end, one event forward a frame, as a held Right key steps.
  gui.state().cursor->seek(gui.state().events.size() - 2000);
  measure(state, [&](int) {
    gui.state().cursor->step();
    return gui.frame();
  });
}
BENCHMARK(BM_GuiFrameDebugger30kStep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_GuiFramePlaybackPerspective(benchmark::State& state) {
  Gui gui;
  if (!gui.ok()) {
    state.SkipWithError("no EGL display");
    return;
  }
  if (!gui.press("Plan") || !gui.press("Plan") ||
      !gui.waitWhile([&] { return gui.state().job.running(); }, 60.0) || !gui.state().plan ||
      !gui.press("Playback") || !gui.press("Make whole-body motion") ||
      !gui.waitWhile([&] { return gui.state().motionJob.valid(); }, 120.0) || !gui.state().motion) {
    state.SkipWithError("no motion was made");
    return;
  }
  if (!gui.press("Perspective") || !gui.press("Play")) {
    state.SkipWithError("no Perspective or Play button");
    return;
  }
  gui.state().loop = true;
  measure(state, [&](int) { return gui.frame(); });
}
BENCHMARK(BM_GuiFramePlaybackPerspective)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
