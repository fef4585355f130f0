// The window context: the same renderer drawing into a GLFW window (run under Xvfb in ctest)
// gives the picture the headless EGL context gives.
#include <gtest/gtest.h>

#include <memory>

#include "../unit/TestFiles.h"
#include "render/EglContext.h"
#include "render/GlfwWindow.h"
#include "render/ImageCompare.h"
#include "render/Palette.h"
#include "render/Png.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "scene/SceneJson.h"

namespace pivot::render {
namespace {

constexpr Size kSize{320, 240};

Image draw(RenderContext& context, const Scene& scene) {
  std::unique_ptr<SceneRenderer> renderer;
  EXPECT_TRUE(SceneRenderer::create(renderer).ok());
  Frame f;
  f.scene = &scene;
  f.layers.set(Layer::Legend, false);
  EXPECT_TRUE(renderer->draw(context, TopCamera::frame(scene.bounds, kSize).view(), f).ok());
  Image image;
  if (auto* window = dynamic_cast<GlfwWindow*>(&context))
    EXPECT_TRUE(window->readPixels(image).ok());
  else
    EXPECT_TRUE(dynamic_cast<EglContext&>(context).readPixels(image).ok());
  return image;
}

TEST(GlfwWindow, DrawsWhatTheHeadlessContextDraws) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  // One thread may not hold an EGL and a GLX context at once (libglvnd): EGL first, closed.
  Image offScreen;
  {
    std::unique_ptr<EglContext> headless;
    ASSERT_TRUE(EglContext::create(kSize, headless).ok());
    offScreen = draw(*headless, scene);
  }
  std::unique_ptr<GlfwWindow> window;
  const Status opened = GlfwWindow::create("pivot test", kSize, window, false);
  ASSERT_TRUE(opened.ok()) << opened.message << " (run under xvfb-run)";
  ASSERT_EQ(window->size().width, kSize.width);
  const Image onScreen = draw(*window, scene);
  window->swapBuffers();

  const TopCamera cam = TopCamera::frame(scene.bounds, kSize);
  const auto wall = onScreen.pixel(int(cam.pixelX(4.0)), int(cam.pixelY(4.8875)));
  const auto want = palette::kObstacle.bytes();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(wall[c], want[c], 6);
  // Xvfb's visuals have no multisampling, so the 1-pixel grid lines and every edge differ in
  // their antialiasing; away from edges the pictures agree.
  const ImageDifference d = compareImages(onScreen, offScreen, 5);
  ASSERT_TRUE(d.sameSize);
  EXPECT_LT(d.failingFraction, 0.15);
  EXPECT_LT(d.meanChannel, 2.0);
  const auto start = onScreen.pixel(int(cam.pixelX(scene.start.x)), int(cam.pixelY(scene.start.y)));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(start[c], palette::kStartBox.bytes()[c], 6);
}

TEST(GlfwWindow, RefusesAnEmptySize) {
  std::unique_ptr<GlfwWindow> window;
  EXPECT_FALSE(GlfwWindow::create("pivot test", {0, 10}, window, false).ok());
  EXPECT_EQ(window, nullptr);
}

}  // namespace
}  // namespace pivot::render
