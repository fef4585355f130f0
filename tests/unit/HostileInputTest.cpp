// Hostile and broken input: every reader refuses it with one line naming the file and the JSON
// path, within limits that keep the stack, the memory and the time bounded; writers never
// replace what is not a regular file and never leave temporary files behind.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "TestFiles.h"
#include "collision/MeshLoader.h"
#include "collision/SceneCheck.h"
#include "motion/Motion.h"
#include "motion/MotionJson.h"
#include "plan/PlanJson.h"
#include "plan/PlanValidator.h"
#include "regrasp/Reachability.h"
#include "regrasp/RegraspPlanner.h"
#include "scene/AtomicFile.h"
#include "scene/JsonReader.h"
#include "scene/SceneJson.h"
#include "trace/TraceJson.h"

namespace pivot {
namespace {

std::string deep(std::size_t n) {
  return std::string(n, '[') + std::string(n, ']');
}

// The message a reader throws for `text`, or "" when it reads it.
std::string refusal(const std::function<void(const std::filesystem::path&)>& read,
                    const std::string& text) {
  test::TempDir dir;
  const std::filesystem::path file = dir.write("input.json", text);
  try {
    read(file);
  } catch (const InputError& e) {
    const std::string m = e.what();
    return m.substr(m.find("input.json") + std::string("input.json").size());
  }
  return "";
}

struct ReaderCase {
  const char* name;
  std::function<void(const std::filesystem::path&)> read;
  // The file's contents, made when the case runs (some are megabytes, and every test process
  // builds the table at start-up).
  std::function<std::string()> text;
  std::string expected;  // the message after the file name
};

std::string planText() {
  std::ifstream in(test::testData("corridor_plan.json"));
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string replaced(std::string text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  return at == std::string::npos ? text : text.replace(at, what.size(), by);
}

const char* kTrace = R"({"format": "pivot-trace/1", "scene": "s", "seed": 1, "grasps": 4,
  "turning_radius": 0.5, "events": [
  {"type": "node", "roadmap": "regrasp", "id": 0, "q": [1, 1, 0], "kind": "critical"},
  {"type": "node", "roadmap": "regrasp", "id": 1, "q": [1, 1, 0], "kind": "critical"},
  {"type": "regrasp", "id": 0, "a": 0, "b": 1,
  "q": [1, 1, 0], "from_grasp": 0, "to_grasp": 1, "length": 6,
  "walk": {"start": [1, 1, 0], "radius": RADIUS, "pieces": [["L+", 6]]}}]})";

std::vector<ReaderCase> readerCases() {
  const auto plan = [](const std::filesystem::path& f) { loadPlan(f); };
  const auto trace = [](const std::filesystem::path& f) { loadTrace(f); };
  const auto motion = [](const std::filesystem::path& f) { loadMotion(f); };
  const auto deepFormat = [] { return R"({"format": )" + deep(100000) + "}"; };
  // The hand-made plan with one replacement.
  const auto planWith = [](std::string what, std::string by) {
    return [what, by] { return replaced(planText(), what, by); };
  };
  return {
      {"plan_format_deep", plan, deepFormat, ":1:75: nested deeper than 64 arrays and objects"},
      {"trace_format_deep", trace, deepFormat, ":1:75: nested deeper than 64 arrays and objects"},
      {"motion_format_deep", motion, deepFormat, ":1:75: nested deeper than 64 arrays and objects"},
      {"plan_stats_deep", plan,
       [] {
         return replaced(planText(), "\"stats\": {", "\"stats\": {\"x\": " + deep(1000000) + ", ");
       },
       "nested deeper than 64 arrays and objects"},
      {"plan_format_not_a_string_is_shown_briefly", plan,
       [] { return R"({"format": ")" + std::string(1000, 'x') + "\"}"; },
       ": format: unknown format \"" + std::string(36, 'x') + "..., expected \"pivot-plan/1\""},
      {"trace_walk_radius_tiny", trace, [] { return replaced(kTrace, "RADIUS", "1e-7"); },
       ": events[2].walk.radius: must be in [0.001, 1000000.0], got 1e-07"},
      {"plan_turning_radius_tiny", plan,
       planWith("\"turning_radius\": 0.5", "\"turning_radius\": 1e-300"),
       ": turning_radius: must be in [0.001, 1000000.0], got 1e-300"},
      {"plan_yaw_huge", plan, planWith("\"object\":[2.0,2.0,0.0]", "\"object\":[2.0,2.0,1e300]"),
       ".object[2]: must be in [-1000.0, 1000.0], got 1e+300"},
  };
}

class ReaderRefuses : public ::testing::TestWithParam<ReaderCase> {};

TEST_P(ReaderRefuses, WithOneLineNamingThePath) {
  const ReaderCase& c = GetParam();
  const std::string message = refusal(c.read, c.text());
  EXPECT_NE(message.find(c.expected), std::string::npos)
      << "message:  " << message << "\nexpected: ..." << c.expected;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_LT(message.size(), 300u) << "a message names a value briefly";
}

INSTANTIATE_TEST_SUITE_P(Hostile, ReaderRefuses, ::testing::ValuesIn(readerCases()),
                         [](const auto& info) { return std::string(info.param.name); });

// A whole circle at 0.3 m: the walk ends where it starts, on both nodes' pose.
std::string circleTrace() {
  const std::string circle = "1.8849555921538759";  // 2 pi 0.3
  return replaced(
      replaced(replaced(kTrace, "RADIUS", "0.3"), "[\"L+\", 6]", "[\"L+\", " + circle + "]"),
      "\"length\": 6", "\"length\": " + circle);
}

TEST(HostileInput, TheTraceWithAnOrdinaryRadiusReads) {
  EXPECT_EQ(refusal([](const std::filesystem::path& f) { loadTrace(f); }, circleTrace()), "");
}

// The viewer draws a regrasp link's walk between its nodes: one that starts elsewhere (found
// by fuzzing; replay refused it, but only after the reader had accepted it) is refused on load.
TEST(HostileInput, ARegraspWalkOffItsNodesIsRefused) {
  const std::string off =
      replaced(circleTrace(), "\"walk\": {\"start\": [1, 1, 0]", "\"walk\": {\"start\": [2, 1, 0]");
  EXPECT_EQ(refusal([](const std::filesystem::path& f) { loadTrace(f); }, off),
            ": events[2].walk: its start is not the pose of regrasp node 0 [1.0,1.0,0.0]");
}

TEST(HostileInput, AMeshWithANonFiniteVertexIsRefused) {
  test::TempDir dir;
  const std::filesystem::path obj = dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  try {
    loadTriangleMesh(obj);
    FAIL() << "a NaN vertex was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a finite point"), std::string::npos) << e.what();
  }
}

// A closed mesh is a solid: a 3 x 3 x 2.1 m block sunk 0.1 m into the floor, with the start
// and the goal inside it, is refused by the scene check, and a plan inside it by the validator.
TEST(HostileInput, AClosedMeshIsSolidToTheCheckerAndTheValidator) {
  test::TempDir dir;
  std::string obj;
  for (const double z : {-0.1, 2.0})
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}, {0.0, 3.0}})
      obj += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  // Outward faces of the block (1-based vertices: bottom 1-4, top 5-8).
  obj += "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n";
  obj += "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  dir.write("block.obj", obj);
  Json scene = Json::parse(R"({"format": "pivot-scene/1", "name": "solid", "bounds": [0, 0, 6, 6],
    "object": {"size": [0.5, 0.5, 0.7]}, "start": [1.0, 1.5, 0.0], "goal": [2.0, 1.5, 0.0],
    "obstacles": [{"name": "block", "mesh": {"file": "block.obj", "pose": [1.0, 0.0, 0.0]}}]})");
  const std::filesystem::path file = dir.write("solid.json", dumpJson(scene));
  const Scene loaded = loadScene(file);
  const CollisionWorld world(loaded);
  const std::vector<SceneProblem> problems = checkScene(loaded, world);
  ASSERT_FALSE(problems.empty());
  EXPECT_TRUE(problems[0].error);
  EXPECT_NE(problems[0].format(loaded).find("start: the box at [1, 1.5, 0] collides with 'block'"),
            std::string::npos)
      << problems[0].format(loaded);

  Plan plan;
  plan.scene = "solid";
  plan.status = PlanStatus::Solved;
  PlanSegment move;
  for (int k = 0; k <= 100; ++k) {
    const Pose2 box{1.0 + 0.01 * k, 1.5, 0.0};
    move.samples.push_back(
        {box, robotPoseForGrasp(loaded, box, 0), edgePoseForGrasp(loaded, box, 0)});
  }
  plan.segments.push_back(move);
  const PlanReport report = validatePlan(loaded, world, plan);
  ASSERT_FALSE(report.valid());
  EXPECT_NE(report.violation->describe().find("'block'"), std::string::npos)
      << report.violation->describe();
}

// A motion's frames are found by their own times, which a file need not space by dt.
TEST(HostileInput, MotionFramesAreFoundByTheirTimes) {
  Motion m;
  m.dt = 0.01;
  for (const double t : {0.0, 0.5, 2.0, 2.1}) {
    MotionFrame f;
    f.t = t;
    m.frames.push_back(f);
  }
  EXPECT_EQ(frameAt(m, 0.2).t, 0.0);
  EXPECT_EQ(frameAt(m, 0.3).t, 0.5);
  EXPECT_EQ(frameAt(m, 1.9).t, 2.0);
  EXPECT_EQ(frameAt(m, 2.06).t, 2.1);
  EXPECT_EQ(frameAt(m, 99.0).t, 2.1);
  EXPECT_EQ(frameAt(m, -1.0).t, 0.0);
}

TEST(HostileInput, APlanWithAGraspTheSceneLacksIsNamed) {
  const Scene scene = loadScene(test::testData("corridor.json"));
  Plan plan = loadPlan(test::testData("corridor_plan.json"));
  EXPECT_FALSE(planMismatch(scene, plan));
  plan.segments[0].grasp = static_cast<int>(scene.grasps.size());
  const std::optional<std::string> why = planMismatch(scene, plan);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("segments[0] uses grasp 4 but the scene has 4 grasps"), std::string::npos)
      << *why;
}

// Bounds of 10 km: cells fine enough for a proof would not fit the budget, so none is tried.
// Bounds of 500 m: the cells get coarser to fit it, and a stop request ends the fill.
TEST(HostileInput, ReachabilityOfAHugeRoomIsBoundedAndStops) {
  Scene scene = loadScene(test::testData("corridor.json"));
  int asked = 0;
  const auto stop = [&] { return ++asked > 3; };
  scene.bounds = {0.0, 0.0, 10000.0, 10000.0};
  EXPECT_FALSE(checkBoxReachability(scene, CollisionWorld(scene), stop).provenUnreachable);
  EXPECT_EQ(asked, 0);
  scene.bounds = {0.0, 0.0, 500.0, 500.0};
  scene.goal = {490.0, 490.0, 0.0};
  EXPECT_FALSE(checkBoxReachability(scene, CollisionWorld(scene), stop).provenUnreachable);
  EXPECT_EQ(asked, 4);
}

// The time limit counts from the clock start given, so work before the planner's first step
// counts too.
TEST(HostileInput, TheTimeLimitCountsFromTheClockStart) {
  const Scene scene = loadScene(test::sourceFile("scenes/one_passage.json"));
  RegraspSettings settings;
  settings.time_limit_s = 5.0;
  settings.clock_start = std::chrono::steady_clock::now() - std::chrono::seconds(6);
  RegraspPlanner planner(scene, settings);
  const Plan plan = planner.solve();
  EXPECT_EQ(plan.status, PlanStatus::Timeout);
  EXPECT_LT(plan.planning_time_s, 6.5);
}

bool isCharDevice(const std::filesystem::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicFile, ReplacesARegularFileAndKeepsItsPermissions) {
  test::TempDir dir;
  const std::filesystem::path f = dir.write("a.json", "old");
  ::chmod(f.c_str(), 0640);
  writeFileAtomically(f, "new");
  EXPECT_EQ(contents(f), "new");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(AtomicFile, FollowsASymbolicLink) {
  test::TempDir dir;
  const std::filesystem::path target = dir.write("target.json", "old");
  const std::filesystem::path link = dir.path() / "link.json";
  std::filesystem::create_symlink("target.json", link);
  writeFileAtomically(link, "new");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(contents(target), "new");
  // A dangling link: its target is created.
  const std::filesystem::path dangling = dir.path() / "dangling.json";
  std::filesystem::create_symlink("made.json", dangling);
  writeFileAtomically(dangling, "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dangling));
  EXPECT_EQ(contents(dir.path() / "made.json"), "made");
}

TEST(AtomicFile, WritesIntoADeviceWithoutReplacingIt) {
  ASSERT_TRUE(isCharDevice("/dev/null"));
  writeFileAtomically("/dev/null", "nothing");
  EXPECT_TRUE(isCharDevice("/dev/null"));
}

TEST(AtomicFile, WritesIntoAFifo) {
  test::TempDir dir;
  const std::filesystem::path fifo = dir.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string read;
  std::thread reader([&] { read = contents(fifo); });
  writeFileAtomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(read, "through the pipe");
}

TEST(AtomicFile, RefusesADirectoryAndAMissingFolderBeforeAndWhenWriting) {
  test::TempDir dir;
  for (const std::filesystem::path& p : {dir.path(), dir.path() / "no" / "such.json"}) {
    EXPECT_THROW(checkWritable(p), InputError) << p;
    EXPECT_THROW(writeFileAtomically(p, "x"), InputError) << p;
  }
  try {
    writeFileAtomically(dir.path(), "x");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": cannot write: is a directory");
  }
  EXPECT_NO_THROW(checkWritable(dir.path() / "new.json"));
}

// A writer killed while writing leaves the old file as it was and no temporary file.
TEST(AtomicFile, AKilledWriterLeavesNothingBehind) {
  test::TempDir dir;
  const std::filesystem::path f = dir.write("big.json", "old");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string bytes(std::size_t{1} << 28, 'x');
    ::write(ready[1], "r", 1);
    writeFileAtomically(f, bytes);
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  const std::string now = contents(f);
  EXPECT_TRUE(now == "old" || now.size() == (std::size_t{1} << 28)) << "half a file";
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1)
      << "a temporary file was left";
}

TEST(AtomicFile, WritesBytesThatAreNotUtf8) {
  test::TempDir dir;
  Json j = {{"name", std::string("bad\xff")}};
  const std::filesystem::path f = dir.path() / "x.json";
  writeFileAtomically(f, dumpJson(j));
  EXPECT_EQ(contents(f), "{\"name\":\"bad\xEF\xBF\xBD\"}");
}

}  // namespace
}  // namespace pivot
