// The headless renderer: an EGL context on whatever Mesa offers (llvmpipe without a GPU), the
// top view probed pixel by pixel for the palette's colours, and PNG files read back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <memory>

#include <png.h>

#include "../unit/TestFiles.h"
#include "plan/PlanJson.h"
#include "render/EglContext.h"
#include "render/Palette.h"
#include "render/Png.h"
#include "render/RobotGeometry.h"
#include "render/SceneRenderer.h"
#include "render/TopCamera.h"
#include "robot/Kinematics.h"
#include "robot/Standing.h"
#include "scene/SceneJson.h"

namespace pivot::render {
namespace {

constexpr int kTolerance = 6;  // per channel, out of 255: multisampling and rounding

::testing::AssertionResult near(const Image& image, double px, double py, Rgba expected) {
  const int x = static_cast<int>(px), y = static_cast<int>(py);
  if (x < 0 || y < 0 || x >= image.width || y >= image.height)
    return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") is outside";
  const auto got = image.pixel(x, y);
  const auto want = expected.bytes();
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(got[c]) - int(want[c])) > kTolerance)
      return ::testing::AssertionFailure()
             << "pixel (" << x << ", " << y << ") is " << int(got[0]) << "," << int(got[1]) << ","
             << int(got[2]) << ", expected " << int(want[0]) << "," << int(want[1]) << ","
             << int(want[2]);
  if (got[3] != 255) return ::testing::AssertionFailure() << "pixel not opaque";
  return ::testing::AssertionSuccess();
}

int countNear(const Image& image, Rgba colour) {
  const auto want = colour.bytes();
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto got = image.pixel(x, y);
      bool same = true;
      for (int c = 0; c < 3; ++c) same = same && std::abs(int(got[c]) - int(want[c])) <= kTolerance;
      n += same;
    }
  return n;
}

// The top view framing the bounds, without the legend (it would cover probed pixels).
Status drawTop(SceneRenderer& renderer, RenderContext& context, const Scene& scene,
               const Plan* plan) {
  Frame f;
  f.scene = &scene;
  f.plan = plan;
  f.layers.set(Layer::Legend, false);
  return renderer.draw(context, TopCamera::frame(scene.bounds, context.size()).view(), f);
}

// Renders a scene (and maybe a plan) at `size` into `image`, asserting every step.
void render(const Scene& scene, const Plan* plan, Size size, Image& image) {
  std::unique_ptr<EglContext> context;
  const Status opened = EglContext::create(size, context);
  ASSERT_TRUE(opened.ok()) << opened.message;
  std::unique_ptr<SceneRenderer> renderer;
  Status s = SceneRenderer::create(renderer);
  ASSERT_TRUE(s.ok()) << s.message;
  s = drawTop(*renderer, *context, scene, plan);
  ASSERT_TRUE(s.ok()) << s.message;
  s = context->readPixels(image);
  ASSERT_TRUE(s.ok()) << s.message;
  renderer.reset();
}

TEST(TopCamera, FramesTheBoundsWithAMarginKeepingTheAspect) {
  const Bounds b{0, 0, 9, 6};
  const TopCamera c = TopCamera::frame(b, {320, 240}, 0.05);
  // 9 m plus two 0.45 m margins across 320 px decide the scale; the bounds are centred.
  EXPECT_NEAR(c.metersPerPixel, 9.9 / 320, 1e-12);
  EXPECT_NEAR(c.pixelX(4.5), 160, 1e-9);
  EXPECT_NEAR(c.pixelY(3.0), 120, 1e-9);
  EXPECT_NEAR(c.pixelX(0.0), 0.45 / c.metersPerPixel, 1e-9);
  EXPECT_LT(c.pixelY(6.0), c.pixelY(0.0));  // y up in the world, row 0 at the top
  EXPECT_GT(c.pixelY(6.0), 0.0);
  const Eigen::Matrix4f m = c.view().worldToClip;
  EXPECT_NEAR((m * Eigen::Vector4f(4.5f, 3.0f, 0.0f, 1.0f)).x(), 0.0, 1e-6);
  EXPECT_NEAR((m * Eigen::Vector4f(4.5f, 3.0f, 0.0f, 1.0f)).y(), 0.0, 1e-6);
  const double left = (m * Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f)).x();
  EXPECT_NEAR(0.45 / c.metersPerPixel, (left + 1.0) / 2.0 * 320, 1e-3);
  EXPECT_NEAR(c.worldX(c.pixelX(1.25)), 1.25, 1e-9);
  EXPECT_NEAR(c.worldY(c.pixelY(5.5)), 5.5, 1e-9);
}

TEST(TopCamera, CentresTheBoundsInWhatTheInsetsLeaveFree) {
  const Bounds b{0.0, 0.0, 10.0, 5.0};
  // The GUI's layout: a panel on the left, a menu above, a bar below.
  const Insets in{390, 0, 20, 136};
  const TopCamera c = TopCamera::frame(b, {1600, 1000}, 0.05, in);
  EXPECT_NEAR(c.pixelX(5.0), (390 + 1600) / 2.0, 1e-9);
  EXPECT_NEAR(c.pixelY(2.5), (20 + 1000 - 136) / 2.0, 1e-9);
  // Every corner of the bounds is inside the free part.
  for (const double x : {b.xmin, b.xmax})
    for (const double y : {b.ymin, b.ymax}) {
      EXPECT_GE(c.pixelX(x), 390);
      EXPECT_LE(c.pixelX(x), 1600);
      EXPECT_GE(c.pixelY(y), 20);
      EXPECT_LE(c.pixelY(y), 1000 - 136);
    }
}

TEST(EglContext, OpensHeadlessWithMultisampling) {
  std::unique_ptr<EglContext> context;
  const Status s = EglContext::create({64, 32}, context);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(context->size().width, 64);
  EXPECT_EQ(context->size().height, 32);
  EXPECT_TRUE(context->platform() == "device" || context->platform() == "surfaceless");
  EXPECT_FALSE(context->renderer().empty());
  EXPECT_GE(context->samples(), 1);
  EXPECT_TRUE(context->makeCurrent().ok());
}

// Both platforms work with Mesa; each is checked alone, drawing the same picture.
TEST(EglContext, EachPlatformDrawsTheSamePicture) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  Image pictures[2];
  const EglPlatform platforms[2] = {EglPlatform::Device, EglPlatform::Surfaceless};
  for (int i = 0; i < 2; ++i) {
    std::unique_ptr<EglContext> context;
    const Status s = EglContext::create({160, 120}, context, platforms[i]);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(context->platform(), i == 0 ? "device" : "surfaceless");
    std::unique_ptr<SceneRenderer> renderer;
    ASSERT_TRUE(SceneRenderer::create(renderer).ok());
    ASSERT_TRUE(drawTop(*renderer, *context, scene, nullptr).ok());
    ASSERT_TRUE(context->readPixels(pictures[i]).ok());
  }
  EXPECT_EQ(pictures[0].rgba, pictures[1].rgba);
}

// EGL shares one display between contexts: closing one must leave the other working.
TEST(EglContext, ContextsLiveSideBySide) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  std::unique_ptr<EglContext> first, second;
  ASSERT_TRUE(EglContext::create({80, 60}, first).ok());
  ASSERT_TRUE(EglContext::create({40, 30}, second).ok());
  second.reset();
  std::unique_ptr<SceneRenderer> renderer;
  ASSERT_TRUE(first->makeCurrent().ok());
  ASSERT_TRUE(SceneRenderer::create(renderer).ok());
  ASSERT_TRUE(drawTop(*renderer, *first, scene, nullptr).ok());
  Image image;
  ASSERT_TRUE(first->readPixels(image).ok());
  EXPECT_TRUE(near(image, 0, 0, palette::kBackground));
  renderer.reset();
}

TEST(EglContext, RefusesAnEmptySize) {
  std::unique_ptr<EglContext> context;
  EXPECT_FALSE(EglContext::create({0, 10}, context).ok());
  EXPECT_EQ(context, nullptr);
}

TEST(SceneRenderer, OnePassageTopViewHasThePaletteWhereExpected) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  Image image;
  render(scene, nullptr, {320, 240}, image);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  const TopCamera cam = TopCamera::frame(scene.bounds, {320, 240});
  // w_1n, a 0.2 m wall standing at x = 4 (over a grid line, which it must hide).
  EXPECT_TRUE(near(image, cam.pixelX(4.0), cam.pixelY(4.8875), palette::kObstacle));
  EXPECT_FALSE(near(image, cam.pixelX(4.0), cam.pixelY(4.8875), palette::kFloor));  // the probe
  EXPECT_TRUE(
      near(image, cam.pixelX(scene.start.x), cam.pixelY(scene.start.y), palette::kStartBox));
  EXPECT_TRUE(near(image, cam.pixelX(6.5), cam.pixelY(4.5), palette::kFloor));
  EXPECT_TRUE(near(image, 2, 2, palette::kBackground));
  // The goal is a ghost: between the floor and the start colour.
  const auto goal = image.pixel(int(cam.pixelX(scene.goal.x)), int(cam.pixelY(scene.goal.y)));
  const auto floor = palette::kFloor.bytes(), box = palette::kStartBox.bytes();
  EXPECT_LT(goal[2], floor[2] - 20);
  EXPECT_GT(goal[2], box[2] + 20);
  EXPECT_EQ(countNear(image, palette::kTransferTrail), 0);  // no plan, no trails
}

TEST(SceneRenderer, MeshObstaclesAndAPlanAreDrawn) {
  const Scene scene = loadScene(test::testData("corridor.json"));
  const Plan plan = loadPlan(test::testData("corridor_plan.json"));
  Image image;
  render(scene, &plan, {480, 320}, image);
  const TopCamera cam = TopCamera::frame(scene.bounds, {480, 320});
  // The column mesh, 0.4 m square, at (5.2, 0.8).
  EXPECT_TRUE(near(image, cam.pixelX(5.2), cam.pixelY(0.8), palette::kObstacle));
  EXPECT_GT(countNear(image, palette::kTransferTrail), 20);
  EXPECT_GT(countNear(image, palette::kTransitTrail), 20);
  for (const PlanSegment& seg : plan.segments)
    if (seg.type == PlanSegment::Type::Transit) {
      const Pose2& p = seg.samples.front().robot;
      EXPECT_TRUE(near(image, cam.pixelX(p.x), cam.pixelY(p.y), palette::kRegrasp));
    }
}

// Pixels clearly red: the contact colour under any shading.
int countRed(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      n += p[0] > 150 && p[1] < 70 && p[2] < 70;
    }
  return n;
}

TEST(SceneRenderer, LinksInContactAreRedAndTheLegendSaysSo) {
  std::string error;
  const auto layers = parseLayers("robot,contacts,legend", error);
  ASSERT_TRUE(layers) << error;
  EXPECT_TRUE(layers->has(Layer::Contacts));
  EXPECT_STREQ(layerName(Layer::Contacts), "contacts");
  EXPECT_TRUE(LayerSet::defaults().has(Layer::Contacts));

  Scene scene;
  scene.bounds = {0.0, 0.0, 2.0, 2.0};
  const RobotModel model = RobotModel::load(test::sourceFile("assets/hrp2/hrp2.urdf"));
  const RobotGeometry geometry(model);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 1.0, 1.0, model.profile()->waist_height;
  const auto poses = forwardKinematics(model, base, standingPose(model));
  std::vector<bool> contacts(model.links().size(), false);
  contacts[static_cast<std::size_t>(model.linkIndex("CHEST_LINK1"))] = true;

  std::unique_ptr<EglContext> context;
  ASSERT_TRUE(EglContext::create({320, 240}, context).ok());
  std::unique_ptr<SceneRenderer> renderer;
  ASSERT_TRUE(SceneRenderer::create(renderer).ok());
  const CameraView view = TopCamera::frame(scene.bounds, context->size()).view();
  auto draw = [&](const std::vector<bool>* mask, Image& image) {
    DrawList body;
    geometry.build(poses, body, mask);
    Frame f;
    f.scene = &scene;
    f.robot = &body;
    f.robotContacts = mask != nullptr;
    f.layers.set(Layer::Legend, false);
    ASSERT_TRUE(renderer->draw(*context, view, f).ok());
    ASSERT_TRUE(context->readPixels(image).ok());
  };
  Image plain, marked;
  draw(nullptr, plain);
  draw(&contacts, marked);
  EXPECT_EQ(countRed(plain), 0);
  EXPECT_GT(countRed(marked), 200);  // the chest seen from above

  Frame f;
  f.scene = &scene;
  DrawList body;
  f.robot = &body;
  f.robotContacts = true;
  bool said = false;
  for (const LegendEntry& e : SceneRenderer::legendFor(f))
    said = said || e.label == "link touching";
  EXPECT_TRUE(said);
  f.layers.set(Layer::Contacts, false);
  said = false;
  for (const LegendEntry& e : SceneRenderer::legendFor(f))
    said = said || e.label == "link touching";
  EXPECT_FALSE(said);
  renderer.reset();
}

TEST(PngWriter, WritesRgbaTopRowFirstAndAtomically) {
  test::TempDir dir;
  Image image{2, 2, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 128}};
  const auto file = dir.path() / "x.png";
  const Status s = writePng(image, file);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.png.tmp"));

  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&read, file.c_str()));
  read.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(read.width, 2u);
  EXPECT_EQ(read.height, 2u);
  EXPECT_EQ(pixels, image.rgba);

  EXPECT_FALSE(writePng(image, dir.path() / "no" / "such" / "dir.png").ok());
  EXPECT_FALSE(writePng(Image{}, dir.path() / "empty.png").ok());
}

}  // namespace
}  // namespace pivot::render
