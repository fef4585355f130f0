#include <iostream>
#include <memory>
#include <optional>
#include <regex>

#include "Command.h"
#include "SceneLoading.h"
#include "plan/PlanJson.h"
#include "render/EglContext.h"
#include "render/PngWriter.h"
#include "render/SceneRenderer.h"

namespace pivot::app {

namespace {

struct RenderArgs {
  std::string scene;
  std::string plan;
  std::string size = "1280x720";
  std::string out;
};

// Bigger pictures are a typo, not a wish; the renderer's own limit is checked later.
constexpr int kMaxSide = 16384;

std::optional<render::Size> parseSize(const std::string& text) {
  static const std::regex pattern("([0-9]{1,6})x([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) return std::nullopt;
  const render::Size s{std::stoi(m[1].str()), std::stoi(m[2].str())};
  if (s.width <= 0 || s.height <= 0 || s.width > kMaxSide || s.height > kMaxSide)
    return std::nullopt;
  return s;
}

int runRender(const RenderArgs& args) {
  const auto size = parseSize(args.size);
  if (!size) {
    std::cerr << "pivot render: --size: expected WxH, two integers from 1 to " << kMaxSide
              << ", got '" << args.size << "'\n";
    return kBadInput;
  }
  auto loaded = loadCheckedScene(args.scene, std::cerr, true);
  if (!loaded) return kBadInput;
  std::optional<Plan> plan;
  if (!args.plan.empty()) {
    try {
      plan = loadPlan(args.plan);
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      return kBadInput;
    }
  }

  std::unique_ptr<render::EglContext> context;
  if (render::Status s = render::EglContext::create(*size, context); !s.ok()) {
    if (s.code != render::Status::Code::NoDisplay) {
      std::cerr << "pivot render: " << s.message << "\n";
      return kBadInput;
    }
    std::cerr << "pivot render: cannot render headless: " << s.message
              << "; install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0"
              << "\n";
    return kNoDisplay;
  }
  // The renderer's GL objects go before the context that owns them.
  std::unique_ptr<render::SceneRenderer> renderer;
  render::Image image;
  render::Status s = render::SceneRenderer::create(renderer);
  if (s.ok()) s = renderer->drawTopView(*context, loaded->scene, plan ? &*plan : nullptr);
  if (s.ok()) s = context->readPixels(image);
  renderer.reset();
  if (!s.ok()) {
    std::cerr << "pivot render: " << s.message << "\n";
    return kBadInput;
  }
  if (s = render::writePng(image, args.out); !s.ok()) {
    std::cerr << "pivot render: " << s.message << "\n";
    return kBadInput;
  }
  std::cout << "wrote " << args.out << " (" << size->width << "x" << size->height << ")\n";
  return kOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub =
      app.add_subcommand("render",
                         "Draw the top view of a scene, and of a plan, to a PNG without a display "
                         "(exit 0 written, 2 bad input, 3 no EGL display)");
  sub->add_option("SCENE", args->scene, "pivot-scene/1 file")->required();
  sub->add_option("--plan", args->plan, "pivot-plan/1 file to draw over the scene");
  sub->add_option("--size", args->size, "picture size WxH in pixels")->capture_default_str();
  sub->add_option("--out", args->out, "PNG file to write")->required();
  sub->callback([&run, args] { run = [args] { return runRender(*args); }; });
}

}  // namespace pivot::app
