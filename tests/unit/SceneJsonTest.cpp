#include <gtest/gtest.h>

#include <numbers>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "collision/SceneCheck.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

TEST(SceneJson, ReferenceScenesLoadAndCheck) {
  for (const char* name : {"open_room", "one_passage", "two_passages", "unreachable"}) {
    SCOPED_TRACE(name);
    const Scene scene = loadScene(test::sourceFile(std::string("scenes/") + name + ".json"));
    EXPECT_EQ(scene.name, name);
    EXPECT_EQ(scene.grasps.size(), 4u);
    const CollisionWorld world(scene);
    for (const SceneProblem& p : checkScene(scene, world)) EXPECT_FALSE(p.error) << p.format(scene);
  }
}

TEST(SceneJson, FaceGraspsFollowTheDocumentedOrder) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  const double reach = 0.25 + 0.15 + 0.18;
  const Pose2 expected[4] = {{reach, 0, std::numbers::pi},
                             {0, reach, -std::numbers::pi / 2},
                             {-reach, 0, 0},
                             {0, -reach, std::numbers::pi / 2}};
  for (int g = 0; g < 4; ++g) {
    EXPECT_NEAR(scene.grasps[g].x, expected[g].x, 1e-12);
    EXPECT_NEAR(scene.grasps[g].y, expected[g].y, 1e-12);
    EXPECT_NEAR(wrapAngle(scene.grasps[g].yaw - expected[g].yaw), 0.0, 1e-12);
    // Each grasp's edge frame lies on the face it grasps, facing into the box.
    const Pose2 edge = edgePoseForGrasp(scene, {0, 0, 0}, g);
    EXPECT_NEAR(std::hypot(edge.x, edge.y), 0.25, 1e-12);
    EXPECT_NEAR(wrapAngle(edge.yaw - expected[g].yaw), 0.0, 1e-12);
    const Pose2 object{1.0, 2.0, 0.3};
    const Pose2 back = objectPoseFromEdge(scene, edgePoseForGrasp(scene, object, g), g);
    EXPECT_NEAR(planarDistance(back, object), 0.0, 1e-12);
    EXPECT_NEAR(angleDistance(back, object), 0.0, 1e-12);
  }
}

TEST(SceneJson, DefaultsApplyWhenSectionsAreAbsent) {
  test::TempDir dir;
  const auto file = dir.write("min.json", R"({"format": "pivot-scene/1", "bounds": [0, 0, 5, 5],
    "object": {"size": [0.4, 0.6, 0.7]}, "start": [1, 1, 0], "goal": [4, 4, 1]})");
  const Scene scene = loadScene(file);
  EXPECT_EQ(scene.name, "min");
  EXPECT_EQ(scene.robot.model, "assets/hrp2/hrp2.urdf");
  EXPECT_DOUBLE_EQ(scene.robot.depth, 0.36);
  EXPECT_DOUBLE_EQ(scene.robot.width, 0.62);
  EXPECT_DOUBLE_EQ(scene.robot.height, 1.54);
  EXPECT_DOUBLE_EQ(scene.robot.grasp_gap, 0.15);
  EXPECT_TRUE(scene.grasps_are_faces);
  EXPECT_EQ(scene.grasps.size(), 4u);
  EXPECT_DOUBLE_EQ(scene.planner.turning_radius, 0.5);
  EXPECT_EQ(scene.planner.seed, 1u);
  EXPECT_DOUBLE_EQ(scene.planner.time_limit_s, 60.0);
  EXPECT_TRUE(scene.obstacles.empty());
}

TEST(SceneJson, SavingWritesWhatTheFileSaidAndWhatChanged) {
  test::TempDir dir;
  const auto file = dir.write("few.json", R"({"format": "pivot-scene/1", "bounds": [0, 0, 5, 5],
    "object": {"size": [0.4, 0.6, 0.7]}, "planner": {"seed": 1},
    "start": [1, 1, 0], "goal": [4, 4, 1],
    "obstacles": [{"name": "b", "box": {"center": [2, 2], "size": [1, 1], "yaw": 0}}]})");
  Scene scene = loadScene(file);
  const Json same = sceneToJson(scene);
  // Defaults the file never had are not added; a default the file wrote is kept.
  EXPECT_FALSE(same.contains("name"));
  EXPECT_FALSE(same.contains("robot"));
  EXPECT_FALSE(same.contains("grasps"));
  EXPECT_EQ(same["planner"], Json({{"seed", 1}}));
  EXPECT_EQ(same["obstacles"][0]["box"], Json::parse(R"({"center": [2, 2], "size": [1, 1],
    "yaw": 0})"));
  // What was changed is written, whether or not the file had it.
  scene.planner.time_limit_s = 7.0;
  scene.robot.grasp_gap = 0.2;
  std::get<BoxObstacle>(scene.obstacles[0].shape).height = 2.0;
  const Json changed = sceneToJson(scene);
  EXPECT_EQ(changed["planner"], Json({{"seed", 1}, {"time_limit_s", 7.0}}));
  EXPECT_EQ(changed["robot"], Json({{"grasp_gap", 0.2}}));
  EXPECT_EQ(changed["obstacles"][0]["box"]["height"], 2.0);
  saveScene(scene, dir.path() / "few2.json");
  const Scene again = loadScene(dir.path() / "few2.json");
  EXPECT_DOUBLE_EQ(again.planner.time_limit_s, 7.0);
  EXPECT_DOUBLE_EQ(again.robot.grasp_gap, 0.2);
  EXPECT_EQ(again.robot.model, scene.robot.model);
  // A scene made from nothing writes its name and no default.
  Scene fresh;
  fresh.name = "fresh";
  const Json made = sceneToJson(fresh);
  EXPECT_EQ(made["name"], "fresh");
  EXPECT_FALSE(made.contains("planner"));
  EXPECT_FALSE(made.contains("robot"));
}

TEST(SceneJson, ExplicitGraspListIsKept) {
  test::TempDir dir;
  const auto file = dir.write("g.json", R"({"format": "pivot-scene/1", "bounds": [0, 0, 5, 5],
    "object": {"size": [0.5, 0.5, 0.7]}, "grasps": [[-0.6, 0.1, 0.0], [0.0, 0.7, -1.5]],
    "start": [2, 2, 0], "goal": [3, 3, 0]})");
  Scene scene = loadScene(file);
  ASSERT_EQ(scene.grasps.size(), 2u);
  EXPECT_FALSE(scene.grasps_are_faces);
  EXPECT_DOUBLE_EQ(scene.grasps[1].y, 0.7);
  saveScene(scene, dir.path() / "g2.json");
  const Scene again = loadScene(dir.path() / "g2.json");
  ASSERT_EQ(again.grasps.size(), 2u);
  EXPECT_EQ(again.grasps[0], scene.grasps[0]);
}

TEST(SceneJson, TheRobotsPlanningVolumesAreItsProfilesWhereTheSceneWritesNone) {
  test::TempDir dir;
  dir.write("robot.urdf", "<robot name=\"r\"/>\n");
  dir.write("robot.profile.json", R"({"planning": {"footprint": [0.4, 0.7], "height": 1.6,
    "grasp_gap": 0.1, "hands": [0.11, 0.09], "knees": [0.05, 0.3, 0.5]}})");
  const auto sceneWith = [&](const std::string& robot) {
    return dir.write("s.json", R"({"format": "pivot-scene/1", "bounds": [0, 0, 5, 5],
      "object": {"size": [0.5, 0.5, 0.7]}, "robot": {"model": "robot.urdf")" +
                                   robot + R"(}, "start": [1, 1, 0], "goal": [4, 4, 0]})");
  };
  // The profile beside the URDF gives every volume.
  const Scene fromProfile = loadScene(sceneWith(""));
  EXPECT_EQ(fromProfile.robot.depth, 0.4);
  EXPECT_EQ(fromProfile.robot.width, 0.7);
  EXPECT_EQ(fromProfile.robot.height, 1.6);
  EXPECT_EQ(fromProfile.robot.grasp_gap, 0.1);
  EXPECT_EQ(fromProfile.robot.hand_depth, 0.11);
  EXPECT_EQ(fromProfile.robot.hand_width, 0.09);
  EXPECT_EQ(fromProfile.robot.knee_depth, 0.05);
  EXPECT_EQ(fromProfile.robot.knee_width, 0.3);
  EXPECT_EQ(fromProfile.robot.knee_height, 0.5);
  // The grasps stand the profile's grasp gap from the faces.
  ASSERT_EQ(fromProfile.grasps.size(), 4u);
  EXPECT_NEAR(fromProfile.grasps[0].x, 0.25 + 0.1 + 0.2, 1e-12);
  // Saved, the scene still says only what it said.
  const Json saved = sceneToJson(fromProfile);
  EXPECT_EQ(saved["robot"].size(), 1u) << saved["robot"].dump();

  // What the scene writes wins, and is saved.
  const Scene own = loadScene(sceneWith(R"(, "footprint": [0.3, 0.5], "knees": [0, 0.3, 0.5])"));
  EXPECT_EQ(own.robot.depth, 0.3);
  EXPECT_EQ(own.robot.knee_depth, 0.0);
  EXPECT_EQ(own.robot.hand_depth, 0.11);
  const Json ownSaved = sceneToJson(own);
  EXPECT_EQ(ownSaved["robot"]["footprint"], Json::array({0.3, 0.5}));
  EXPECT_EQ(ownSaved["robot"]["knees"], Json::array({0.0, 0.3, 0.5}));
  EXPECT_FALSE(ownSaved["robot"].contains("hands"));
  // Edited away from the profile's, a volume is saved.
  Scene edited = fromProfile;
  edited.robot.hand_width = 0.2;
  EXPECT_EQ(sceneToJson(edited)["robot"]["hands"], Json::array({0.11, 0.2}));

  // A profile named but not there, and a profile whose volumes are wrong, are refused by name.
  try {
    loadScene(sceneWith(R"(, "profile": "nowhere.profile.json")"));
    ADD_FAILURE() << "a missing profile was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.profile: file 'nowhere.profile.json' not found"),
              std::string::npos)
        << e.what();
  }
  dir.write("robot.profile.json", R"({"planning": {"footprint": [0.4, 0.7], "height": 1.6,
    "grasp_gap": 0.1, "hands": [0.11, -1], "knees": [0.05, 0.3, 0.5]}})");
  try {
    loadScene(sceneWith(""));
    ADD_FAILURE() << "a negative hand width was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.profile.json: planning.hands[1]: must be > 0"),
              std::string::npos)
        << e.what();
  }
}

TEST(SceneJson, AMovedSceneStillFindsItsFiles) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "project/assets");
  std::filesystem::create_directories(dir.path() / "project/scenes/copies");
  std::filesystem::create_directories(dir.path() / "elsewhere");
  dir.write("project/assets/robot.urdf", "<robot name=\"r\"/>\n");
  dir.write("project/assets/robot.profile.json", R"({"planning": {"footprint": [0.4, 0.7],
    "height": 1.6, "grasp_gap": 0.1, "hands": [0.1, 0.1], "knees": [0.05, 0.3, 0.5]}})");
  dir.write("project/scenes/m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto file = dir.write("project/scenes/s.json", R"({"format": "pivot-scene/1",
    "bounds": [0, 0, 5, 5], "object": {"size": [0.5, 0.5, 0.7]},
    "robot": {"model": "assets/robot.urdf", "profile": "assets/robot.profile.json"},
    "start": [1, 1, 0], "goal": [4, 4, 0],
    "obstacles": [{"name": "m", "mesh": {"file": "m.obj", "pose": [3, 1, 0]}}]})");
  Scene scene = loadScene(file);
  // A name that finds nothing (the file went away since the scene was read).
  scene.obstacles.push_back(scene.obstacles[0]);
  std::get<MeshObstacle>(scene.obstacles[1].shape).file = "missing.obj";
  const auto meshFile = [](const Scene& s, std::size_t i) {
    return std::get<MeshObstacle>(s.obstacles[i].shape).file;
  };

  // One folder down: both are still found in the folder above, and stay as they were.
  Scene down = scene;
  moveScene(down, dir.path() / "project/scenes/copies/s.json");
  EXPECT_EQ(down.robot.model, "assets/robot.urdf");
  EXPECT_EQ(down.robot.profile, "assets/robot.profile.json");
  EXPECT_EQ(meshFile(down, 0), "m.obj");
  EXPECT_EQ(meshFile(down, 1), "missing.obj");

  // Out of the project: both become absolute, and both still name the same files.
  Scene out = scene;
  moveScene(out, dir.path() / "elsewhere/s.json");
  EXPECT_EQ(out.source, dir.path() / "elsewhere/s.json");
  ASSERT_TRUE(std::filesystem::path(out.robot.model).is_absolute()) << out.robot.model;
  const auto model = resolveScenePath(out, out.robot.model);
  ASSERT_TRUE(model.has_value());
  EXPECT_TRUE(std::filesystem::equivalent(*model, dir.path() / "project/assets/robot.urdf"));
  const auto profile = resolveScenePath(out, out.robot.profile);
  ASSERT_TRUE(profile.has_value()) << out.robot.profile;
  EXPECT_TRUE(
      std::filesystem::equivalent(*profile, dir.path() / "project/assets/robot.profile.json"));
  const auto mesh = resolveScenePath(out, meshFile(out, 0));
  ASSERT_TRUE(mesh.has_value());
  EXPECT_TRUE(std::filesystem::equivalent(*mesh, dir.path() / "project/scenes/m.obj"));
  EXPECT_EQ(meshFile(out, 1), "missing.obj");
  // Saved and read back there, the scene names the same model.
  out.obstacles.pop_back();
  saveScene(out, out.source);
  const Scene back = loadScene(out.source);
  EXPECT_TRUE(resolveScenePath(back, back.robot.model).has_value());
  EXPECT_EQ(back.robot.profile, out.robot.profile);
}

TEST(SceneJson, SaveKeepsNoteAndUnknownFields) {
  test::TempDir dir;
  const auto file =
      dir.write("u.json", R"({"format": "pivot-scene/1", "name": "u", "note": "keep me",
    "author": {"who": "someone", "when": 2026},
    "bounds": [0, 0, 5, 5], "object": {"size": [0.5, 0.5, 0.7], "mass_kg": 12},
    "robot": {"footprint": [0.36, 0.62], "arm_span": 1.1},
    "start": [2, 2, 0], "goal": [3, 3, 0],
    "obstacles": [{"name": "b", "color": "red", "box": {"center": [4, 1], "size": [0.2, 0.2], "material": "oak"}}],
    "planner": {"turning_radius": 0.6, "future_knob": [1, 2]}})");
  Scene scene = loadScene(file);
  scene.obstacles[0].name = "renamed";
  std::get<BoxObstacle>(scene.obstacles[0].shape).cx = 4.2;
  const auto out = dir.path() / "u2.json";
  saveScene(scene, out);
  const Json saved = parseJsonFile(out);
  EXPECT_EQ(saved["note"], "keep me");
  EXPECT_EQ(saved["author"]["when"], 2026);
  EXPECT_EQ(saved["object"]["mass_kg"], 12);
  EXPECT_EQ(saved["robot"]["arm_span"], 1.1);
  EXPECT_EQ(saved["obstacles"][0]["color"], "red");
  EXPECT_EQ(saved["obstacles"][0]["box"]["material"], "oak");
  EXPECT_EQ(saved["obstacles"][0]["name"], "renamed");
  EXPECT_DOUBLE_EQ(saved["obstacles"][0]["box"]["center"][0].get<double>(), 4.2);
  EXPECT_EQ(saved["planner"]["future_knob"], Json::array({1, 2}));
  EXPECT_DOUBLE_EQ(saved["planner"]["turning_radius"].get<double>(), 0.6);
  // Known fields come first, in the documented order.
  EXPECT_EQ(saved.begin().key(), "format");
  // Loading the saved file gives the same scene again.
  const Scene again = loadScene(out);
  EXPECT_EQ(again.obstacles[0].name, "renamed");
  EXPECT_EQ(sceneToJson(again), sceneToJson(scene));
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
}

TEST(SceneJson, ReferenceScenesRoundTrip) {
  test::TempDir dir;
  for (const char* name : {"open_room", "two_passages"}) {
    const Scene scene = loadScene(test::sourceFile(std::string("scenes/") + name + ".json"));
    saveScene(scene, dir.path() / "s.json");
    const Scene again = loadScene(dir.path() / "s.json");
    EXPECT_EQ(sceneToJson(again).dump(), sceneToJson(scene).dump());
    EXPECT_EQ(again.obstacles.size(), scene.obstacles.size());
  }
}

TEST(SceneJson, SavingIntoAMissingFolderFailsCleanly) {
  test::TempDir dir;
  const Scene scene = loadScene(test::sourceFile("scenes/open_room.json"));
  EXPECT_THROW(saveScene(scene, dir.path() / "no" / "such" / "dir.json"), InputError);
}

TEST(SceneJson, RelativeMeshPathsResolveFromTheFoldersAboveTheScene) {
  const Scene scene = loadScene(test::testData("corridor.json"));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const auto& mesh = std::get<MeshObstacle>(scene.obstacles[0].shape);
  EXPECT_EQ(mesh.file, "assets/meshes/column.obj");
  EXPECT_TRUE(
      std::filesystem::equivalent(mesh.resolved, test::sourceFile("assets/meshes/column.obj")));
}

}  // namespace
}  // namespace pivot
