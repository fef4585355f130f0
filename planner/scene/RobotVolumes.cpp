#include "scene/RobotVolumes.h"

#include "scene/InputLimits.h"
#include "scene/SceneJson.h"

namespace pivot {

namespace {

// A length > 0 and at most the largest body.
double bodySize(const JsonReader& r) {
  const double v = r.positive();
  if (v > limits::kBodySize)
    r.fail("must be at most " + describeJson(limits::kBodySize) + ", got " +
           describeJson(r.value()));
  return v;
}

}  // namespace

std::filesystem::path profileFileFor(const std::filesystem::path& urdf) {
  std::filesystem::path file = urdf;
  file.replace_extension(".profile.json");
  return file;
}

std::optional<std::filesystem::path> sceneProfileFile(const Scene& scene) {
  if (!scene.robot.profile.empty()) {
    if (auto found = resolveScenePath(scene, scene.robot.profile)) return found;
    throw InputError(scene.source.string() + ": robot.profile: file '" + scene.robot.profile +
                     "' not found");
  }
  const auto urdf = resolveScenePath(scene, scene.robot.model);
  if (!urdf) return std::nullopt;
  std::error_code ec;
  std::filesystem::path beside = profileFileFor(*urdf);
  if (!std::filesystem::is_regular_file(beside, ec)) return std::nullopt;
  return beside;
}

void readRobotVolumes(const JsonReader& section, RobotSpec& robot, bool required,
                      const std::function<void(const std::string&)>& given) {
  const auto field = [&](const char* key) -> std::optional<JsonReader> {
    if (required) return section.at(key);
    return section.find(key);
  };
  const auto read = [&](const char* key) {
    if (given) given(key);
  };
  if (auto f = field("footprint")) {
    f->expectArray(2);
    robot.depth = bodySize(f->at(std::size_t{0}));
    robot.width = bodySize(f->at(std::size_t{1}));
    read("footprint");
  }
  if (auto h = field("height")) robot.height = bodySize(*h), read("height");
  if (auto g = field("grasp_gap"))
    robot.grasp_gap = g->inRange(0.0, limits::kBodySize), read("grasp_gap");
  if (auto h = field("hands")) {
    h->expectArray(2);
    robot.hand_depth = bodySize(h->at(std::size_t{0}));
    robot.hand_width = bodySize(h->at(std::size_t{1}));
    read("hands");
  }
  if (auto k = field("knees")) {
    k->expectArray(3);
    robot.knee_depth = k->at(std::size_t{0}).inRange(0.0, limits::kBodySize);
    robot.knee_width = bodySize(k->at(std::size_t{1}));
    robot.knee_height = bodySize(k->at(std::size_t{2}));
    read("knees");
  }
}

RobotSpec readProfileVolumes(const std::filesystem::path& profile) {
  const Json doc = parseJsonFile(profile);
  const JsonReader root(doc, profile.string());
  root.expectObject();
  const JsonReader planning = root.at("planning");
  planning.expectObject();
  RobotSpec robot;
  readRobotVolumes(planning, robot, true);
  return robot;
}

void copyRobotVolumes(const RobotSpec& from, RobotSpec& to) {
  RobotSpec copy = from;
  copy.model = to.model;
  copy.profile = to.profile;
  to = std::move(copy);
}

void writeRobotVolumes(const RobotSpec& r, const RobotSpec& d,
                       const std::function<bool(const std::string&)>& given, Json& out) {
  if (given("footprint") || r.depth != d.depth || r.width != d.width)
    out["footprint"] = Json::array({r.depth, r.width});
  if (given("height") || r.height != d.height) out["height"] = r.height;
  if (given("grasp_gap") || r.grasp_gap != d.grasp_gap) out["grasp_gap"] = r.grasp_gap;
  if (given("hands") || r.hand_depth != d.hand_depth || r.hand_width != d.hand_width)
    out["hands"] = Json::array({r.hand_depth, r.hand_width});
  if (given("knees") || r.knee_depth != d.knee_depth || r.knee_width != d.knee_width ||
      r.knee_height != d.knee_height)
    out["knees"] = Json::array({r.knee_depth, r.knee_width, r.knee_height});
}

}  // namespace pivot
