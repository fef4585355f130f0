// Every kind of bad scene gets one clear line naming the file, the JSON path and the problem.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <type_traits>

#include "TestFiles.h"
#include "collision/CollisionWorld.h"
#include "collision/SceneCheck.h"
#include "scene/SceneJson.h"

namespace pivot {
namespace {

const char* kBase = R"({
  "format": "pivot-scene/1",
  "name": "base",
  "bounds": [0, 0, 6, 4],
  "object": {"size": [0.5, 0.5, 0.7]},
  "robot": {"model": "assets/hrp2/hrp2.urdf", "footprint": [0.36, 0.62], "height": 1.54, "grasp_gap": 0.15},
  "grasps": "faces",
  "start": [2.0, 2.0, 0.0],
  "goal": [4.0, 2.0, 0.0],
  "obstacles": [{"name": "wall", "box": {"center": [3.0, 3.5], "size": [0.2, 0.6], "yaw": 0.0, "height": 1.2}}],
  "planner": {"turning_radius": 0.5, "seed": 1, "time_limit_s": 60}
})";

std::string replaceFirst(std::string text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  return at == std::string::npos ? text : text.substr(0, at) + by + text.substr(at + what.size());
}

// Loads and checks a scene the way the command line does; returns the first error, or "".
std::string firstError(const std::filesystem::path& file) {
  try {
    Scene scene = loadScene(file);
    CollisionWorld world(scene);
    for (const SceneProblem& p : checkScene(scene, world))
      if (p.error) return p.format(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Json base() {
  return Json::parse(kBase);
}

// A scene file's contents, made when the case runs: some are megabytes, and the table is built
// by every test process at start-up.
struct Text {
  Text(const char* text) : Text(std::string(text)) {}
  Text(std::string text) : make([t = std::move(text)] { return t; }) {}
  template <class F, class = std::enable_if_t<std::is_invocable_r_v<std::string, F>>>
  Text(F f) : make(std::move(f)) {}
  std::function<std::string()> make;
};

struct Case {
  const char* name;
  Text text;             // the scene file's contents
  std::string expected;  // the message after "case.json"
};

// n arrays, each inside the last.
std::string deep(std::size_t n) {
  return std::string(n, '[') + std::string(n, ']');
}

std::function<std::string()> with(std::function<void(Json&)> edit) {
  return [edit = std::move(edit)] {
    Json j = base();
    edit(j);
    return j.dump(2);
  };
}

std::vector<Case> cases() {
  const std::string column = test::sourceFile("assets/meshes/column.obj").string();
  const std::string garbage = test::testData("garbage.bin").string();
  const std::string noTriangles = test::testData("broken.obj").string();
  auto cage = [](Json& j) {
    j["obstacles"] = Json::array();
    for (auto [cx, cy, sx, sy] : {std::array<double, 4>{2.0, 2.35, 1.0, 0.1},
                                  {2.0, 1.65, 1.0, 0.1},
                                  {2.35, 2.0, 0.1, 1.0},
                                  {1.65, 2.0, 0.1, 1.0}})
      j["obstacles"].push_back(
          {{"name", "cage"}, {"box", {{"center", {cx, cy}}, {"size", {sx, sy}}, {"height", 1.0}}}});
  };
  return {
      {"malformed", "{\n  \"format\": \"pivot-scene/1\",\n  \"name\": \n}", ":4:1: malformed JSON"},
      {"empty_file", "", ":1:1: malformed JSON"},
      {"nan_literal", replaceFirst(kBase, "2.0", "NaN"), ":8:13: malformed JSON"},
      {"infinite_number", replaceFirst(kBase, "4.0", "1e999"),
       ": malformed JSON: number overflow parsing '1e999' (numbers must be finite)"},
      {"binary_garbage", std::string("\x01\x02\xff garbage", 12), ":1:1: malformed JSON"},
      {"top_level_array", "[1, 2]", ": (top level): expected an object, got an array"},
      {"missing_format", with([](Json& j) { j.erase("format"); }),
       ": (top level): missing \"format\""},
      {"unknown_format", with([](Json& j) { j["format"] = "pivot-scene/2"; }),
       ": format: unknown format \"pivot-scene/2\", expected \"pivot-scene/1\""},
      {"format_not_string", with([](Json& j) { j["format"] = 1; }), ": format: unknown format 1"},
      {"name_not_string", with([](Json& j) { j["name"] = 3; }),
       ": name: expected a string, got a number"},
      {"missing_bounds", with([](Json& j) { j.erase("bounds"); }),
       ": bounds: missing required field"},
      {"bounds_short", with([](Json& j) {
         j["bounds"] = {0, 0, 6};
       }),
       ": bounds: expected an array of 4 numbers, got 3 elements"},
      {"bounds_mistyped", with([](Json& j) { j["bounds"][1] = "zero"; }),
       ": bounds[1]: expected a number, got a string"},
      {"bounds_inverted", with([](Json& j) {
         j["bounds"] = {6, 0, 0, 4};
       }),
       ": bounds[2]: xmax must be > xmin"},
      {"missing_object", with([](Json& j) { j.erase("object"); }),
       ": object: missing required field"},
      {"object_size_negative", with([](Json& j) { j["object"]["size"][0] = -1; }),
       ": object.size[0]: must be > 0, got -1"},
      {"object_size_zero", with([](Json& j) { j["object"]["size"][2] = 0.0; }),
       ": object.size[2]: must be > 0, got 0.0"},
      {"robot_not_object", with([](Json& j) { j["robot"] = "hrp2"; }),
       ": robot: expected an object, got a string"},
      {"robot_model_mistyped", with([](Json& j) { j["robot"]["model"] = false; }),
       ": robot.model: expected a string, got a boolean"},
      {"footprint_zero", with([](Json& j) { j["robot"]["footprint"][1] = 0; }),
       ": robot.footprint[1]: must be > 0, got 0"},
      {"grasp_gap_negative", with([](Json& j) { j["robot"]["grasp_gap"] = -0.1; }),
       ": robot.grasp_gap: must be in [0.0, 100.0], got -0.1"},
      {"grasps_unknown_word", with([](Json& j) { j["grasps"] = "edges"; }),
       ": grasps: expected \"faces\" or a list of [dx, dy, dyaw], got \"edges\""},
      {"grasps_empty", with([](Json& j) { j["grasps"] = Json::array(); }),
       ": grasps: the list of grasps is empty"},
      {"grasp_short", with([](Json& j) {
         j["grasps"] = {{0.5, 0.0}};
       }),
       ": grasps[0]: expected an array of 3 numbers, got 2 elements"},
      {"missing_start", with([](Json& j) { j.erase("start"); }), ": start: missing required field"},
      {"start_object", with([](Json& j) {
         j["start"] = {{"x", 1}};
       }),
       ": start: expected an array, got an object"},
      {"goal_mistyped", with([](Json& j) { j["goal"][2] = true; }),
       ": goal[2]: expected a number, got a boolean"},
      {"obstacles_not_array", with([](Json& j) {
         j["obstacles"] = {{"a", 1}};
       }),
       ": obstacles: expected an array, got an object"},
      {"obstacle_both_shapes", with([=](Json& j) {
         j["obstacles"][0]["mesh"] = {{"file", column}};
       }),
       ": obstacles[0]: expected exactly one of \"box\" or \"mesh\""},
      {"obstacle_no_shape", with([](Json& j) { j["obstacles"][0].erase("box"); }),
       ": obstacles[0]: expected exactly one of \"box\" or \"mesh\""},
      {"box_center_missing", with([](Json& j) { j["obstacles"][0]["box"].erase("center"); }),
       ": obstacles[0].box.center: missing required field"},
      {"box_size_negative", with([](Json& j) { j["obstacles"][0]["box"]["size"][0] = -0.5; }),
       ": obstacles[0].box.size[0]: must be > 0, got -0.5"},
      {"box_height_zero", with([](Json& j) { j["obstacles"][0]["box"]["height"] = 0; }),
       ": obstacles[0].box.height: must be > 0, got 0"},
      {"mesh_missing_file", with([](Json& j) {
         j["obstacles"][0] = {{"name", "m"}, {"mesh", {{"file", "nope/missing.obj"}}}};
       }),
       ": obstacles[0].mesh.file: mesh file 'nope/missing.obj' not found"},
      {"mesh_unreadable", with([=](Json& j) {
         j["obstacles"][0] = {{"name", "m"}, {"mesh", {{"file", garbage}}}};
       }),
       ": obstacles[0].mesh.file: " + garbage + ": assimp cannot read it: "},
      {"mesh_without_triangles", with([=](Json& j) {
         j["obstacles"][0] = {{"name", "m"}, {"mesh", {{"file", noTriangles}}}};
       }),
       ": obstacles[0].mesh.file: " + noTriangles + ": the mesh has no triangles"},
      {"mesh_scale_zero", with([=](Json& j) {
         j["obstacles"][0] = {{"name", "m"}, {"mesh", {{"file", column}, {"scale", 0}}}};
       }),
       ": obstacles[0].mesh.scale: must be > 0, got 0"},
      {"mesh_pose_short", with([=](Json& j) {
         j["obstacles"][0] = {{"name", "m"}, {"mesh", {{"file", column}, {"pose", {1, 2}}}}};
       }),
       ": obstacles[0].mesh.pose: expected an array of 3 numbers, got 2 elements"},
      {"planner_radius_zero", with([](Json& j) { j["planner"]["turning_radius"] = 0; }),
       ": planner.turning_radius: must be in [0.01, 100.0], got 0"},
      {"grasp_robot_inside_box", with([](Json& j) {
         j["grasps"] = {{0.0, 0.1, 1.5708}};
       }),
       ": grasps[0]: the robot stands inside the box (its footprint overlaps it)"},
      {"grasp_out_of_reach", with([](Json& j) {
         j["grasps"] = {{30.0, 0.0, 3.1416}};
       }),
       ": grasps[0]: the robot stands 29.6 m from the box, beyond the 0.5 m its arms reach"},
      // Hostile values: each would crash, hang or fail far later without its limit.
      {"format_nested_deep", [] { return replaceFirst(kBase, "\"pivot-scene/1\"", deep(100000)); },
       ":2:76: nested deeper than 64 arrays and objects"},
      {"unknown_field_nested_deep",
       [] {
         return replaceFirst(kBase, "\"name\": \"base\",",
                             "\"name\": \"base\", \"x\": " + deep(1000000) + ",");
       },
       ":3:87: nested deeper than 64 arrays and objects"},
      {"seed_nested_deep",
       with([](Json& j) { j["planner"]["seed"] = Json::array({Json::array()}); }),
       ": planner.seed: expected an integer >= 0, got [[...]]"},
      {"robot_footprint_huge", with([](Json& j) {
         j["robot"]["footprint"] = {0.36, 1e100};
       }),
       ": robot.footprint[1]: must be at most 100.0, got 1e+100"},
      {"robot_footprint_1e25", with([](Json& j) {
         j["robot"]["footprint"] = {0.36, 1e25};
       }),
       ": robot.footprint[1]: must be at most 100.0, got 1e+25"},
      {"bounds_huge", with([](Json& j) {
         j["bounds"] = {-1e308, -1e308, 1e308, 1e308};
       }),
       ": bounds[0]: must be in [-1000000.0, 1000000.0], got -1e+308"},
      {"start_yaw_huge", with([](Json& j) {
         j["start"] = {2.0, 2.0, 1e300};
       }),
       ": start[2]: must be in [-1000.0, 1000.0], got 1e+300"},
      {"planner_radius_tiny", with([](Json& j) { j["planner"]["turning_radius"] = 1e-300; }),
       ": planner.turning_radius: must be in [0.01, 100.0], got 1e-300"},
      {"name_too_long", with([](Json& j) { j["name"] = std::string(70000, 'n'); }),
       ": name: a string of 70000 bytes, more than the 65536 allowed"},
      {"too_many_grasps", with([](Json& j) {
         j["grasps"] = Json::array();
         for (int i = 0; i < 65; ++i) j["grasps"].push_back({0.0, -0.5, 1.5708});
       }),
       ": grasps: 65 grasps, more than the 64 allowed"},
      {"too_many_obstacles", with([](Json& j) {
         const Json post = {{"box", {{"center", {1.0, 1.0}}, {"size", {0.1, 0.1}}}}};
         j["obstacles"] = Json::array();
         for (int i = 0; i < 100001; ++i) j["obstacles"].push_back(post);
       }),
       ": obstacles: 100001 obstacles, more than the 100000 allowed"},
      {"planner_seed_negative", with([](Json& j) { j["planner"]["seed"] = -3; }),
       ": planner.seed: expected an integer >= 0, got -3"},
      {"planner_time_mistyped", with([](Json& j) { j["planner"]["time_limit_s"] = "long"; }),
       ": planner.time_limit_s: expected a number, got a string"},
      {"start_outside_bounds", with([](Json& j) {
         j["start"] = {9.0, 2.0, 0.0};
       }),
       ": start: [9, 2, 0] is outside the bounds [0, 0, 6, 4]"},
      {"goal_outside_bounds", with([](Json& j) {
         j["goal"] = {4.0, -1.0, 0.0};
       }),
       ": goal: [4, -1, 0] is outside the bounds [0, 0, 6, 4]"},
      {"start_box_collides", with([](Json& j) {
         j["start"] = {3.0, 3.3, 0.0};
       }),
       ": start: the box at [3, 3.3, 0] collides with 'wall'"},
      {"goal_box_leaves_bounds", with([](Json& j) {
         j["goal"] = {0.1, 2.0, 0.0};
       }),
       ": goal: the box at [0.1, 2, 0] collides with 'bounds'"},
      {"start_mesh_collides", with([=](Json& j) {
         j["obstacles"][0] = {{"name", "col"},
                              {"mesh", {{"file", column}, {"pose", {2.3, 2.0, 0.0}}}}};
       }),
       ": start: the box at [2, 2, 0] collides with 'col'"},
      {"no_free_grasp_at_start", with(cage),
       ": start: no grasp whose robot is collision-free (grasp 0 hits 'cage'"},
  };
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class SceneErrorTest : public ::testing::TestWithParam<Case> {};

TEST_P(SceneErrorTest, NamesFilePathAndProblem) {
  test::TempDir dir;
  const Case& c = GetParam();
  const std::filesystem::path file = dir.write("case.json", c.text.make());
  const std::string message = firstError(file);
  const std::string expected = file.string() + c.expected;
  EXPECT_EQ(message.rfind(expected, 0), 0u)
      << "message:  " << message << "\nexpected: " << expected << "...";
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

INSTANTIATE_TEST_SUITE_P(BadScenes, SceneErrorTest, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SceneError, BaseSceneIsValid) {
  test::TempDir dir;
  EXPECT_EQ(firstError(dir.write("case.json", kBase)), "");
}

TEST(SceneError, MissingFileIsNamed) {
  test::TempDir dir;
  const std::filesystem::path missing = dir.path() / "nope.json";
  EXPECT_EQ(firstError(missing), missing.string() + ": cannot open file");
  EXPECT_EQ(firstError(dir.path()), dir.path().string() + ": is a directory, expected a JSON file");
}

TEST(SceneError, MissingRobotModelIsAWarningOnly) {
  test::TempDir dir;
  const std::filesystem::path file =
      dir.write("case.json", with([](Json& j) { j["robot"]["model"] = "no/such/robot.urdf"; })());
  Scene scene = loadScene(file);
  CollisionWorld world(scene);
  const auto problems = checkScene(scene, world);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_FALSE(problems[0].error);
  EXPECT_EQ(problems[0].path, "robot.model");
  EXPECT_NE(problems[0].format(scene).find("warning: file 'no/such/robot.urdf' not found"),
            std::string::npos);
}

// Whatever bytes the file holds, loading throws InputError or succeeds; it never crashes.
TEST(SceneError, MutatedFilesNeverCrash) {
  test::TempDir dir;
  const std::string text = base().dump(1);
  std::mt19937 rng(7);
  for (int i = 0; i < 300; ++i) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t[at] = static_cast<char>(rng() % 256);
          break;
        case 1:
          t = t.substr(0, at) + t.substr(std::min(t.size(), at + 1 + rng() % 8));
          break;
        default:
          t = t.substr(0, at) + "{}[]\",:-0e9."[rng() % 12] + t.substr(at);
          break;
      }
      if (t.empty()) t = "{";
    }
    const auto file = dir.write("fuzz.json", t);
    EXPECT_NO_THROW(firstError(file)) << t;
  }
}

}  // namespace
}  // namespace pivot
