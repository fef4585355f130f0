#include "GuiRunners.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <ostream>
#include <thread>

#include "Command.h"
#include "FileBrowser.h"
#include "GuiApp.h"
#include "GuiKeys.h"
#include "GuiScript.h"
#include "KeyTaps.h"
#include "WindowEvents.h"
#include "render/EglContext.h"
#include "render/Gl.h"
#include "render/GlfwWindow.h"
#include "render/ImageCompare.h"
#include "render/Png.h"

namespace pivot::app {
namespace {

// One ImGui context for one GUI run; the GUI is the only user of ImGui's global context.
struct ImGuiSession {
  ImGuiSession() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini: the same layout every time
    ImGui::StyleColorsLight();
    ImGui::GetStyle().WindowRounding = 0.0f;
  }
  ~ImGuiSession() { ImGui::DestroyContext(); }
};

bool writeScreenshot(GuiState& state, const render::Image& image, std::ostream& err) {
  const std::filesystem::path file =
      state.screenshotFolder / ("pivot-screenshot-" + std::to_string(++state.screenshots) + ".png");
  const render::Status s = render::writePng(image, file);
  state.status = s.ok() ? "wrote " + file.string() : s.message;
  if (!s.ok()) err << "pivot gui: " << s.message << "\n";
  return s.ok();
}

}  // namespace

int runDesktopGui(const std::filesystem::path& scene, render::Size size, int frames,
                  double quitAfter_s, std::ostream& err) {
  std::unique_ptr<render::GlfwWindow> window;
  if (render::Status s = render::GlfwWindow::create("Pivot", size, window); !s.ok()) {
    err << "pivot gui: " << s.message
        << "; without a display, use --headless (EGL) or run under xvfb-run\n";
    return s.code == render::Status::Code::NoDisplay ? kNoDisplay : kBadInput;
  }
  ImGuiSession session;
  ImGui_ImplGlfw_InitForOpenGL(window->handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  int status = kOk;
  {
    KeyTaps taps(window->handle());
    const WindowEvents events(window->handle());
    std::unique_ptr<GuiApp> app;
    try {
      app = std::make_unique<GuiApp>(*window, scene);
    } catch (const InputError& e) {
      err << e.what() << "\n";
      status = kBadInput;
    }
    // The recent files of earlier runs, then this one's scene; written again whenever they
    // change, so a crash loses none.
    const std::optional<std::filesystem::path> recentFile = recentFilesPath();
    std::vector<std::filesystem::path> recentSaved;
    if (app && recentFile) {
      std::vector<std::filesystem::path> recent = loadRecentFiles(*recentFile);
      for (auto it = app->state().recent.rbegin(); it != app->state().recent.rend(); ++it)
        rememberFile(recent, *it);
      app->state().recent = recent;
    }
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    auto last = started;
    // Frames drawn after the last event: ImGui needs a few to settle (hover, a tap's release).
    constexpr int kSettleFrames = 3;
    int settle = kSettleFrames;
    int drawn = 0;
    bool slept = true;
    for (int frame = 0; app && !app->state().quit && (frames <= 0 || frame < frames); ++frame) {
      taps.beginFrame();
      const std::uint64_t seen = events.count();
      if (app->animating() || taps.busy() || settle > 0) {
        glfwPollEvents();
        slept = false;
      } else {
        // Nothing changes until an event comes: sleep (waking now and then only to check
        // --quit-after; a smoke test's --frames draws every frame).
        glfwWaitEventsTimeout(frames > 0 ? 0.02 : 0.25);
        slept = true;
      }
      settle = events.count() != seen ? kSettleFrames : std::max(0, settle - 1);
      if (window->shouldClose()) {
        glfwSetWindowShouldClose(window->handle(), GLFW_FALSE);
        app->state().quitRequested = true;
      }
      if (quitAfter_s > 0.0 &&
          std::chrono::duration<double>(Clock::now() - started).count() >= quitAfter_s)
        break;
      if (slept && events.count() == seen && frames <= 0) continue;  // woken by the timeout
      const auto now = Clock::now();
      const double elapsed = std::chrono::duration<double>(now - last).count();
      app->state().fps = slept ? 0.0 : 1.0 / std::max(1e-6, elapsed);
      // The first frame after a sleep is not a long frame: nothing moved while asleep.
      const double dt = slept ? std::min(0.1, elapsed) : elapsed;
      last = now;
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app->buildUi(dt);
      if (render::Status s = app->drawViewport(); !s.ok()) app->state().status = s.message;
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (app->state().screenshotRequested) {
        app->state().screenshotRequested = false;
        render::Image image;
        if (window->readPixels(image).ok()) writeScreenshot(app->state(), image, err);
      }
      window->swapBuffers();
      ++drawn;
      if (recentFile && app->state().recent != recentSaved) {
        recentSaved = app->state().recent;
        if (!saveRecentFiles(recentSaved, *recentFile))
          err << "pivot gui: cannot write the recent files to " << recentFile->string() << "\n";
      }
      app->state().frameMs = std::chrono::duration<double, std::milli>(Clock::now() - now).count();
    }
    if (app && quitAfter_s > 0.0)
      err << "pivot gui: drew " << drawn << " frames in "
          << std::chrono::duration<double>(Clock::now() - started).count() << " s\n";
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  return status;
}

std::vector<InputFrame> clickOn(const WidgetRect& widget) {
  InputFrame at;
  at.mouse = {(widget.x0 + widget.x1) / 2.0, (widget.y0 + widget.y1) / 2.0};
  InputFrame down = at;
  down.leftDown = true;
  return {at, down, at, at};
}

struct OffscreenGui::ImGuiSession {
  app::ImGuiSession context;
  bool backend = false;
  ~ImGuiSession() {
    if (backend) ImGui_ImplOpenGL3_Shutdown();
  }
};

render::Status OffscreenGui::create(const std::filesystem::path& scene, render::Size size,
                                    std::unique_ptr<OffscreenGui>& out) {
  std::unique_ptr<OffscreenGui> gui(new OffscreenGui());
  if (render::Status s = render::EglContext::create(size, gui->context_); !s.ok()) return s;
  gui->imgui_ = std::make_unique<ImGuiSession>();
  ImGuiIO& io = ImGui::GetIO();
  // As the GLFW back end says: ImGui resizes windows from their edges only then.
  io.BackendFlags |= ImGuiBackendFlags_HasMouseCursors;
  // The GLFW back end's key indices, so shortcuts read the same keys as in a window.
  io.KeyMap[ImGuiKey_Tab] = keys::kTab;
  io.KeyMap[ImGuiKey_LeftArrow] = keys::kLeft;
  io.KeyMap[ImGuiKey_RightArrow] = keys::kRight;
  io.KeyMap[ImGuiKey_UpArrow] = keys::kUp;
  io.KeyMap[ImGuiKey_DownArrow] = keys::kDown;
  io.KeyMap[ImGuiKey_PageUp] = keys::kPageUp;
  io.KeyMap[ImGuiKey_PageDown] = keys::kPageDown;
  io.KeyMap[ImGuiKey_Home] = keys::kHome;
  io.KeyMap[ImGuiKey_End] = keys::kEnd;
  io.KeyMap[ImGuiKey_Insert] = keys::kInsert;
  io.KeyMap[ImGuiKey_Delete] = keys::kDelete;
  io.KeyMap[ImGuiKey_Backspace] = keys::kBackspace;
  io.KeyMap[ImGuiKey_Space] = keys::kSpace;
  io.KeyMap[ImGuiKey_Enter] = keys::kEnter;
  io.KeyMap[ImGuiKey_Escape] = keys::kEscape;
  io.KeyMap[ImGuiKey_A] = keys::kA;
  io.KeyMap[ImGuiKey_C] = keys::kC;
  io.KeyMap[ImGuiKey_V] = keys::kV;
  io.KeyMap[ImGuiKey_X] = keys::kX;
  io.KeyMap[ImGuiKey_Y] = keys::kY;
  io.KeyMap[ImGuiKey_Z] = keys::kZ;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    return render::Status::failed("Dear ImGui's OpenGL 3 back end cannot start");
  gui->imgui_->backend = true;
  gui->app_ = std::make_unique<GuiApp>(*gui->context_, scene);
  out = std::move(gui);
  return render::Status::success();
}

OffscreenGui::~OffscreenGui() {
  app_.reset();    // its GL objects, while the context is there
  imgui_.reset();  // the back end's, and ImGui's context
  context_.reset();
}

render::Status OffscreenGui::frame(const InputFrame& input, double dt, render::Image* picture) {
  ImGuiIO& io = ImGui::GetIO();
  const render::Size size = context_->size();
  io.DisplaySize = ImVec2(static_cast<float>(size.width), static_cast<float>(size.height));
  io.DeltaTime = static_cast<float>(dt);
  io.MousePos = input.mouse.x() < 0 ? ImVec2(-FLT_MAX, -FLT_MAX)
                                    : ImVec2(static_cast<float>(input.mouse.x()),
                                             static_cast<float>(input.mouse.y()));
  io.MouseDown[0] = input.leftDown;
  for (bool& k : io.KeysDown) k = false;
  if (input.key != 0) io.KeysDown[input.key] = true;
  io.KeyCtrl = input.ctrl;
  io.KeyShift = input.shift;
  io.KeyAlt = input.alt;
  if (!input.text.empty()) io.AddInputCharactersUTF8(input.text.c_str());
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app_->buildUi(dt);
  render::Status s = app_->drawViewport();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (s.ok() && picture != nullptr) s = context_->readPixels(*picture);
  glFinish();  // the frame is drawn, not only queued: what a window waits for at its swap
  return s;
}

namespace {

class HeadlessRun {
 public:
  HeadlessRun(OffscreenGui& gui, const Script& script, std::filesystem::path out, std::ostream& log,
              std::ostream& err)
      : gui_(gui), app_(gui.app()), script_(script), out_(std::move(out)), log_(log), err_(err) {}

  int run();

 private:
  // Runs frames with these inputs, one each; false when a frame could not be drawn.
  bool frames(const std::vector<InputFrame>& inputs);
  bool frame(const InputFrame& input);
  int fail(const ScriptAction& a, const std::string& why) {
    err_ << script_.file.string() << ": " << a.where << ": " << why << "\n";
    return 1;
  }
  int expect(const ScriptAction& a);
  Eigen::Vector2d pixel(const Eigen::Vector2d& floor) const {
    return app_.pixelOf(floor.x(), floor.y());
  }

  OffscreenGui& gui_;
  GuiApp& app_;
  const Script& script_;
  std::filesystem::path out_;
  std::ostream& log_;
  std::ostream& err_;
  Eigen::Vector2d mouse_ = {-1, -1};
  render::Image lastPicture_;
};

bool HeadlessRun::frame(const InputFrame& input) {
  if (render::Status s = gui_.frame(input, 1.0 / 60.0, &lastPicture_); !s.ok()) {
    err_ << "pivot gui: " << s.message << "\n";
    return false;
  }
  if (app_.state().screenshotRequested) {
    app_.state().screenshotRequested = false;
    writeScreenshot(app_.state(), lastPicture_, err_);
  }
  return true;
}

bool HeadlessRun::frames(const std::vector<InputFrame>& inputs) {
  for (const InputFrame& f : inputs) {
    if (!frame(f)) return false;
    mouse_ = f.mouse;
  }
  return true;
}

int HeadlessRun::run() {
  if (!frames({InputFrame{}, InputFrame{}})) return 1;  // lay the widgets out once
  for (const ScriptAction& a : script_.actions) {
    InputFrame rest;
    rest.mouse = mouse_;
    switch (a.kind) {
      case ScriptAction::Kind::Open:
        if (!app_.open(a.text)) return fail(a, app_.state().status);
        if (!frames({rest, rest})) return 1;
        break;
      case ScriptAction::Kind::Save:
        if (!app_.save(a.text)) return fail(a, app_.state().status);
        break;
      case ScriptAction::Kind::Press: {
        const auto& widgets = app_.state().widgets;
        const auto it = widgets.find(a.text);
        if (it == widgets.end()) {
          std::string known;
          for (const auto& [label, rect] : widgets) known += (known.empty() ? "" : ", ") + label;
          return fail(a, "no button \"" + a.text + "\" on screen; there are: " + known);
        }
        if (!frames(clickOn(it->second))) return 1;
        break;
      }
      case ScriptAction::Kind::Drag:
      case ScriptAction::Kind::Click: {
        std::vector<InputFrame> inputs;
        const Eigen::Vector2d a0 = a.pixels ? a.from : pixel(a.from),
                              a1 = a.pixels ? a.to : pixel(a.to);
        InputFrame f;
        f.mouse = a0;
        inputs.push_back(f);
        f.leftDown = true;
        inputs.push_back(f);
        constexpr int kSteps = 12;
        if (a.kind == ScriptAction::Kind::Drag)
          for (int k = 1; k <= kSteps; ++k) {
            f.mouse = a0 + (a1 - a0) * (static_cast<double>(k) / kSteps);
            inputs.push_back(f);
          }
        f.leftDown = false;
        inputs.push_back(f);
        inputs.push_back(f);
        if (!frames(inputs)) return 1;
        break;
      }
      case ScriptAction::Kind::Set:
        app_.state().scriptedValues[a.text] = a.value;
        if (!frames({rest, rest})) return 1;
        break;
      case ScriptAction::Kind::Type: {
        InputFrame typed = rest;
        typed.text = a.text;
        if (!frames({typed, rest})) return 1;
        break;
      }
      case ScriptAction::Kind::Key: {
        const KeyChord chord = *parseKeyChord(a.text);
        InputFrame f = rest;
        f.ctrl = chord.ctrl;
        f.shift = chord.shift;
        f.alt = chord.alt;
        InputFrame down = f;
        down.key = chord.key;
        if (!frames({f, down, f, rest})) return 1;
        break;
      }
      case ScriptAction::Kind::Wait:
        for (int k = 0; k < static_cast<int>(a.value); ++k)
          if (!frame(rest)) return 1;
        break;
      case ScriptAction::Kind::WaitPlanner:
      case ScriptAction::Kind::WaitMotion:
      case ScriptAction::Kind::WaitSimulation:
      case ScriptAction::Kind::WaitVideo: {
        const auto start = std::chrono::steady_clock::now();
        auto busy = [&] {
          const GuiState& st = app_.state();
          switch (a.kind) {
            case ScriptAction::Kind::WaitPlanner:
              return st.job.running() || st.planMessage == "planning...";
            case ScriptAction::Kind::WaitMotion:
              return st.motionJob.valid();
            case ScriptAction::Kind::WaitSimulation:
              return st.simulationJob.valid();
            default:
              return st.video.has_value();
          }
        };
        const char* what = a.kind == ScriptAction::Kind::WaitPlanner      ? "the planner"
                           : a.kind == ScriptAction::Kind::WaitMotion     ? "the motion"
                           : a.kind == ScriptAction::Kind::WaitSimulation ? "the simulation"
                                                                          : "the video";
        while (busy()) {
          if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              a.value)
            return fail(
                a, std::string(what) + " is still running after " + std::to_string(a.value) + " s");
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          if (!frame(rest)) return 1;
        }
        if (!frames({rest, rest})) return 1;
        break;
      }
      case ScriptAction::Kind::Snapshot: {
        if (!frame(rest)) return 1;
        std::filesystem::create_directories(out_);
        const std::filesystem::path file = out_ / (a.text + ".png");
        if (render::Status s = render::writePng(lastPicture_, file); !s.ok())
          return fail(a, s.message);
        log_ << "snapshot " << file.string() << "\n";
        break;
      }
      case ScriptAction::Kind::Expect:
        if (int code = expect(a); code != 0) return code;
        break;
    }
  }
  return 0;
}

int HeadlessRun::expect(const ScriptAction& a) {
  const GuiState& s = app_.state();
  const JsonReader r(a.expect, script_.file.string(), a.where);
  if (auto name = r.find("obstacle")) {
    const std::string wanted = name->string();
    const Obstacle* found = nullptr;
    for (const Obstacle& o : s.scene.obstacles)
      if (o.name == wanted) found = &o;
    if (found == nullptr) return fail(a, "no obstacle named \"" + wanted + "\"");
    const double tolerance = r.find("tolerance") ? r.at("tolerance").positive() : 0.01;
    if (auto c = r.find("center")) {
      const double x = c->at(std::size_t{0}).number(), y = c->at(std::size_t{1}).number();
      double cx = 0, cy = 0;
      if (const auto* b = std::get_if<BoxObstacle>(&found->shape)) {
        cx = b->cx;
        cy = b->cy;
      } else {
        cx = std::get<MeshObstacle>(found->shape).pose.x;
        cy = std::get<MeshObstacle>(found->shape).pose.y;
      }
      if (std::hypot(cx - x, cy - y) > tolerance)
        return fail(a, "obstacle \"" + wanted + "\" is at (" + std::to_string(cx) + ", " +
                           std::to_string(cy) + "), expected (" + std::to_string(x) + ", " +
                           std::to_string(y) + ") within " + std::to_string(tolerance) + " m");
    }
  }
  if (auto d = r.find("dirty"))
    if (d->boolean() != s.dirty)
      return fail(a, std::string("the scene is ") + (s.dirty ? "" : "not ") + "marked changed");
  if (auto n = r.find("obstacles"))
    if (n->integer() != static_cast<std::int64_t>(s.scene.obstacles.size()))
      return fail(a, "the scene has " + std::to_string(s.scene.obstacles.size()) + " obstacles");
  if (auto p = r.find("plan")) {
    const std::string want = p->string();
    const std::string got = !s.plan ? "none" : s.plannedVersion != s.version ? "stale" : "solved";
    if (want != got) return fail(a, "the plan is " + got + ", expected " + want);
  }
  if (auto m = r.find("plan_message")) {
    const std::string want = m->string();
    if (want.empty() ? !s.planMessage.empty() : s.planMessage.find(want) == std::string::npos)
      return fail(a, "the Plan tab says \"" + s.planMessage + "\"");
  }
  if (auto t = r.find("time_limit_s")) {
    if (t->number() != s.scene.planner.time_limit_s)
      return fail(a, "the scene's time limit is " + std::to_string(s.scene.planner.time_limit_s));
  }
  if (auto f = r.find("save_as")) {
    if (f->string() != s.saveAs.data())
      return fail(a, "the Save As field holds \"" + std::string(s.saveAs.data()) + "\"");
  }
  if (auto m = r.find("motion")) {
    const bool made = s.motion.has_value();
    if (m->boolean() != made)
      return fail(a, made ? "a motion was made" : "there is no motion: " + s.motionMessage);
  }
  if (auto g = r.find("regrasps")) {
    if (!s.plan) return fail(a, "there is no plan");
    if (g->integer() != s.plan->regrasps())
      return fail(a, "the plan has " + std::to_string(s.plan->regrasps()) + " regrasps");
  }
  if (auto c = r.find("cancelled_within_s")) {
    const auto latency = s.job.cancelLatency();
    if (!latency) return fail(a, "the planner was not cancelled");
    if (*latency > c->positive())
      return fail(a, "the planner stopped " + std::to_string(*latency) + " s after Cancel");
    log_ << "cancel latency " << *latency * 1000.0 << " ms\n";
  }
  if (auto e = r.find("event")) {
    const TraceEvent* ev = s.cursor ? s.cursor->current() : nullptr;
    const std::string got = ev == nullptr                            ? "none"
                            : ev->type == TraceEvent::Type::Node     ? nodeKindName(ev->kind)
                            : ev->type == TraceEvent::Type::Regrasp  ? "regrasp"
                            : ev->type == TraceEvent::Type::Solution ? "solution"
                            : ev->type == TraceEvent::Type::Phase    ? "phase"
                                                                     : "edge";
    if (got != e->string()) return fail(a, "the current event is " + got);
  }
  if (auto h = r.find("help"))
    if (h->boolean() != s.showHelp)
      return fail(a, std::string("the shortcut list is ") + (s.showHelp ? "shown" : "hidden"));
  if (auto v = r.find("video_message")) {
    if (s.videoMessage.find(v->string()) == std::string::npos)
      return fail(a, "the video line says \"" + s.videoMessage + "\"");
  }
  if (auto v = r.find("motion_message")) {
    const std::string text = v->string();
    if (text.empty() ? !s.motionMessage.empty() : s.motionMessage.find(text) == std::string::npos)
      return fail(a, "the motion line says \"" + s.motionMessage + "\"");
  }
  if (auto v = r.find("simulation_message")) {
    const std::string text = v->string();
    if (text.empty() ? !s.simulationMessage.empty()
                     : s.simulationMessage.find(text) == std::string::npos)
      return fail(a, "the simulation line says \"" + s.simulationMessage + "\"");
  }
  if (auto v = r.find("simulation_shown")) {
    if (v->boolean() != (s.simulation.has_value() && s.showSimulation))
      return fail(a, std::string("the simulation is ") +
                         (s.simulation && s.showSimulation ? "shown" : "not shown"));
  }
  if (auto b = r.find("balance_chart")) {
    // The strip chart drawn around the playback time, with the CoM at the present at 0.
    const BalanceWindow& w = s.balance;
    const bool drawn =
        !w.t.empty() && std::abs(w.now_s - s.time) < 1e-9 && w.from_s <= s.time && s.time <= w.to_s;
    if (b->boolean() != drawn)
      return fail(a, drawn ? "the CoM and ZMP chart is drawn"
                           : "no CoM and ZMP chart around the playback time");
  }
  if (auto b = r.find("browser")) {
    // false: no file browser is open; a title: that one is.
    const bool open = s.browser.choosing();
    if (b->value().is_boolean() ? b->boolean() != open : !open || s.browser.title() != b->string())
      return fail(a, open ? "the file browser \"" + s.browser.title() + "\" is open"
                          : "no file browser is open");
  }
  if (auto n = r.find("recent")) {
    if (n->integer() != static_cast<std::int64_t>(s.recent.size()))
      return fail(a, "there are " + std::to_string(s.recent.size()) + " recent files");
  }
  if (auto f = r.find("file_exists")) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f->string(), ec) ||
        std::filesystem::file_size(f->string(), ec) == 0)
      return fail(a, "no file " + f->string() + " was written");
  }
  if (auto l = r.find("live_trace")) {
    // The events the planner streamed while it ran are the start of the trace it left.
    const auto& live = s.liveEvents;
    const bool prefix = !live.empty() && live.size() <= s.events.size() &&
                        live.back().type == s.events[live.size() - 1].type &&
                        live.back().id == s.events[live.size() - 1].id;
    if (l->boolean() != prefix)
      return fail(a, "the planner streamed " + std::to_string(live.size()) + " of " +
                         std::to_string(s.events.size()) + " trace events" +
                         (prefix ? "" : ", not the start of its trace"));
  }
  if (auto p = r.find("plan_drawn"))
    if (p->boolean() != s.planDrawn)
      return fail(a, std::string("the plan is ") + (s.planDrawn ? "" : "not ") + "drawn");
  if (auto w = r.find("walking_drawn"))
    if (w->boolean() != s.walkDrawn)
      return fail(a,
                  std::string("the walking roadmap is ") + (s.walkDrawn ? "" : "not ") + "drawn");
  if (auto t = r.find("timeline_shown")) {
    // How many events the timeline's bar spans, within [lo, hi].
    const double shown = static_cast<double>(s.timeline.to - s.timeline.from);
    if (shown < t->at(std::size_t{0}).number() || shown > t->at(std::size_t{1}).number())
      return fail(a, "the timeline shows " + std::to_string(s.timeline.to - s.timeline.from) +
                         " events (" + std::to_string(s.timeline.from) + " to " +
                         std::to_string(s.timeline.to) + ")");
  }
  if (auto t = r.find("step")) {
    const double count = s.cursor ? static_cast<double>(s.cursor->count()) : -1.0;
    if (count < t->at(std::size_t{0}).number() || count > t->at(std::size_t{1}).number())
      return fail(a, "the debugger is at event " + std::to_string(count));
  }
  if (auto w = r.find("panel_width")) {
    const double lo = w->at(std::size_t{0}).number(), hi = w->at(std::size_t{1}).number();
    if (s.panelWidth < lo || s.panelWidth > hi)
      return fail(a, "the left panel is " + std::to_string(s.panelWidth) + " px wide");
  }
  if (auto t = r.find("playback_time")) {
    const double lo = t->at(std::size_t{0}).number(), hi = t->at(std::size_t{1}).number();
    if (s.time < lo || s.time > hi)
      return fail(a, "the playback time is " + std::to_string(s.time) + " s");
  }
  if (auto g = r.find("golden")) {
    const std::string name = r.at("snapshot").string();
    render::Image expected, actual;
    if (!render::readPng(out_ / (name + ".png"), actual).ok())
      return fail(a, "no snapshot \"" + name + "\" was taken");
    // Goldens are named relative to the script, so a script and its pictures travel together.
    const std::filesystem::path golden = script_.file.parent_path() / g->string();
    if (std::getenv("PIVOT_UPDATE_GOLDENS") != nullptr) {
      render::writePng(actual, golden);
      log_ << "updated " << golden.string() << "\n";
    } else {
      if (render::Status st = render::readPng(golden, expected); !st.ok())
        return fail(a, st.message + " (write it with PIVOT_UPDATE_GOLDENS=1)");
      const render::ImageDifference d = render::compareImages(actual, expected, 5);
      if (!render::matchesGolden(d)) {
        render::writePng(d.diff, out_ / (name + ".diff.png"));
        return fail(a, "snapshot \"" + name + "\" differs from " + golden.string() + ": " +
                           std::to_string(d.failing) + " pixels off by more than 5/255, mean " +
                           std::to_string(d.meanChannel) + "/255; diff in " +
                           (out_ / (name + ".diff.png")).string());
      }
    }
  }
  return 0;
}

}  // namespace

int runHeadlessGui(const std::filesystem::path& scene, const std::filesystem::path& scriptFile,
                   const std::filesystem::path& out, render::Size size, std::ostream& log,
                   std::ostream& err) {
  Script script;
  try {
    script = loadScript(scriptFile);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kBadInput;
  }
  std::unique_ptr<OffscreenGui> gui;
  try {
    if (render::Status s = OffscreenGui::create(scene, size, gui); !s.ok()) {
      err << "pivot gui: " << s.message << "\n";
      return s.code == render::Status::Code::NoDisplay ? kNoDisplay : kBadInput;
    }
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kBadInput;
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);  // snapshots, screenshots and saves go there
  gui->app().state().screenshotFolder = out;
  return HeadlessRun(*gui, script, out, log, err).run();
}

}  // namespace pivot::app
