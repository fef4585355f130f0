// The planner's settings table: what it accepts, what the scene's planner section sets, and
// that docs/planner.md lists every setting with its option, default and range.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "TestFiles.h"
#include "motion/MotionGenerator.h"
#include "regrasp/PlannerSettings.h"
#include "scene/SceneJson.h"
#include "simulate/PhysicsSettings.h"

namespace pivot {
namespace {

const Setting<RegraspSettings>& settingNamed(const std::string& name) {
  for (const Setting<RegraspSettings>& s : regraspSettingsTable())
    if (s.name == name) return s;
  throw std::runtime_error("no setting " + name);
}

TEST(SettingsTable, SetsOnlyValuesInRangeAndIntegersWhereCounted) {
  RegraspSettings s;
  const Setting<RegraspSettings>& stop = settingNamed("visibility_stop");
  EXPECT_TRUE(stop.isInteger());
  EXPECT_TRUE(stop.set(s, 300));
  EXPECT_EQ(s.visibility_stop, 300);
  EXPECT_FALSE(stop.set(s, 0));       // below its range
  EXPECT_FALSE(stop.set(s, 2.5));     // not a count
  EXPECT_EQ(s.visibility_stop, 300);  // left as it was
  const Setting<RegraspSettings>& walk = settingNamed("walk_connect_radius");
  EXPECT_TRUE(walk.set(s, 2.25));
  EXPECT_EQ(s.walk.connect_radius, 2.25);  // nested members too
  EXPECT_EQ(settingText(walk, s), "2.25 m");
  EXPECT_EQ(settingText(stop, RegraspSettings{}), "200");
  // Names are unique, defaults inside their ranges.
  std::set<std::string> names;
  for (const Setting<RegraspSettings>& setting : regraspSettingsTable()) {
    EXPECT_TRUE(names.insert(setting.name).second) << setting.name;
    RegraspSettings d;
    EXPECT_TRUE(setting.set(d, setting.get(RegraspSettings{}))) << setting.name;
  }
}

TEST(SettingsTable, TheScenesPlannerSectionSetsThemAndNamesABadOne) {
  const test::TempDir dir;
  const auto scene = [&](const std::string& planner) {
    return loadScene(dir.write("s.json", R"({"format": "pivot-scene/1", "bounds": [0, 0, 5, 5],
      "object": {"size": [0.5, 0.5, 0.7]}, "start": [1, 1, 0], "goal": [4, 4, 0],
      "planner": {"seed": 7, )" + planner + "}}"));
  };
  const Scene asked = scene(R"("visibility_stop": 50, "diffusion_step": 0.4)");
  const RegraspSettings s = sceneRegraspSettings(asked);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.visibility_stop, 50);
  EXPECT_EQ(s.diffusion_step, 0.4);
  EXPECT_EQ(s.grasp_neighbors, RegraspSettings{}.grasp_neighbors);
  // Saved, the scene keeps them.
  EXPECT_EQ(sceneToJson(asked)["planner"]["visibility_stop"], 50);
  try {
    sceneRegraspSettings(scene(R"("visibility_stop": 0)"));
    ADD_FAILURE() << "a visibility stop of 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "s.json: planner.visibility_stop: must be an integer in [1, 1e+09], got 0"),
              std::string::npos)
        << e.what();
  }
}

// The rows of `doc` that `table` asks for, missing or saying another default or range.
template <class S>
std::string missingRows(const std::string& doc, std::span<const Setting<S>> table) {
  std::ifstream in(test::sourceFile(doc));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return doc + " is empty";
  std::string missing;
  const S defaults{};
  for (const Setting<S>& setting : table) {
    const std::string row = "| `" + std::string(setting.name) + "` | `" + setting.option() +
                            "` | " + settingText(setting, defaults) + " | " + setting.range() +
                            " |";
    if (text.find(row) == std::string::npos) missing += "\n" + row;
  }
  return missing;
}

TEST(SettingsTable, TheDocsListEverySettingWithItsOptionDefaultAndRange) {
  EXPECT_EQ(missingRows("docs/planner.md", regraspSettingsTable()), "")
      << "docs/planner.md, \"Settings and defaults\", lacks these rows";
  EXPECT_EQ(missingRows("docs/planner.md", motionSettingsTable()), "")
      << "docs/planner.md, \"Whole-body motion settings\", lacks these rows";
  EXPECT_EQ(missingRows("docs/simulation.md", physicsSettingsTable()), "")
      << "docs/simulation.md, \"Settings\", lacks these rows";
}

TEST(SettingsTable, TheScenesPhysicsSectionSetsThePhysics) {
  const test::TempDir dir;
  const Scene scene = loadScene(dir.write("s.json", R"({"format": "pivot-scene/1",
    "bounds": [0, 0, 5, 5], "object": {"size": [0.5, 0.5, 0.7], "mass": 12},
    "start": [1, 1, 0], "goal": [4, 4, 0], "physics": {"dcm_gain": 1.0, "kp": 4000}})"));
  const PhysicsSettings p = physicsFor(scene);
  EXPECT_EQ(p.balance.dcm_gain, 1.0);
  EXPECT_EQ(p.kp, 4000.0);
  EXPECT_EQ(p.box_mass_kg, 12.0);
  EXPECT_EQ(p.leg_kp, PhysicsSettings{}.leg_kp);
  Scene bad = scene;
  bad.extra["physics"]["kp"] = -1;
  EXPECT_THROW(physicsFor(bad), InputError);
}

TEST(SettingsTable, TheScenesMotionSectionSetsTheMotion) {
  Scene scene;
  scene.extra["motion"] = {{"dt", 0.02}, {"swing_height", 0.05}};
  const MotionSettings m = sceneMotionSettings(scene);
  EXPECT_EQ(m.dt, 0.02);
  EXPECT_EQ(m.footsteps.swing_height, 0.05);
  EXPECT_EQ(m.pivot_time_s, MotionSettings{}.pivot_time_s);
  scene.extra["motion"]["dt"] = 0;
  EXPECT_THROW(sceneMotionSettings(scene), InputError);
}

}  // namespace
}  // namespace pivot
