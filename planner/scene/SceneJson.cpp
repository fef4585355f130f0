#include "scene/SceneJson.h"

#include <initializer_list>
#include <system_error>

#include "scene/AtomicFile.h"
#include "scene/InputLimits.h"
#include "scene/RobotVolumes.h"

namespace pivot {

namespace {

// The members of `section` that the reader does not know, to be written back on save.
Json unknownMembers(const Json& section, std::initializer_list<const char*> known) {
  Json out = Json::object();
  if (!section.is_object()) return out;
  for (auto it = section.begin(); it != section.end(); ++it) {
    bool isKnown = false;
    for (const char* k : known) isKnown = isKnown || it.key() == k;
    if (!isKnown) out[it.key()] = it.value();
  }
  return out;
}

// Adds the fields of `extra` that `out` lacks, recursing into objects both have.
void mergeUnknown(Json& out, const Json& extra) {
  if (!extra.is_object()) return;
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    auto mine = out.find(it.key());
    if (mine == out.end()) {
      out[it.key()] = it.value();
    } else if (mine->is_object() && it->is_object()) {
      mergeUnknown(*mine, *it);
    }
  }
}

using limits::kAngle, limits::kBodySize, limits::kCoordinate;
// A day: no planning run is meant to take longer.
constexpr double kMaxTimeLimit = 86400.0;

// A length that must be > 0 and at most `most`.
double size(const JsonReader& r, double most) {
  const double v = r.positive();
  if (v > most)
    r.fail("must be at most " + describeJson(most) + ", got " + describeJson(r.value()));
  return v;
}

Obstacle readObstacle(const JsonReader& r, std::size_t index, const std::filesystem::path& source) {
  r.expectObject();
  Obstacle o;
  o.name = r.has("name") ? r.at("name").string() : "obstacle_" + std::to_string(index);
  const bool hasBox = r.has("box"), hasMesh = r.has("mesh");
  if (hasBox == hasMesh) r.fail("expected exactly one of \"box\" or \"mesh\"");
  if (hasBox) {
    const JsonReader b = r.at("box");
    b.expectObject();
    BoxObstacle box;
    const JsonReader c = b.at("center");
    c.expectArray(2);
    box.cx = c.at(0).inRange(-kCoordinate, kCoordinate);
    box.cy = c.at(1).inRange(-kCoordinate, kCoordinate);
    const JsonReader s = b.at("size");
    s.expectArray(2);
    box.sx = size(s.at(0), kCoordinate);
    box.sy = size(s.at(1), kCoordinate);
    if (auto y = b.find("yaw")) box.yaw = y->inRange(-kAngle, kAngle), o.given.insert("yaw");
    if (auto h = b.find("height")) box.height = size(*h, kCoordinate), o.given.insert("height");
    o.shape = box;
    o.extra = unknownMembers(r.value(), {"name", "box"});
    Json boxExtra = unknownMembers(b.value(), {"center", "size", "yaw", "height"});
    if (!boxExtra.empty()) o.extra["box"] = boxExtra;
  } else {
    const JsonReader m = r.at("mesh");
    m.expectObject();
    MeshObstacle mesh;
    const JsonReader f = m.at("file");
    mesh.file = f.string();
    if (mesh.file.empty()) f.fail("must name a mesh file");
    auto found = findBeside(source, mesh.file);
    if (!found)
      f.fail("mesh file '" + mesh.file +
             "' not found (looked beside the scene, in the folders above it and in the working "
             "directory)");
    mesh.resolved = *found;
    if (auto p = m.find("pose")) mesh.pose = readPose(*p), o.given.insert("pose");
    if (auto s = m.find("scale")) mesh.scale = size(*s, kCoordinate), o.given.insert("scale");
    o.shape = mesh;
    o.extra = unknownMembers(r.value(), {"name", "mesh"});
    Json meshExtra = unknownMembers(m.value(), {"file", "pose", "scale"});
    if (!meshExtra.empty()) o.extra["mesh"] = meshExtra;
  }
  return o;
}

// The relative `file` beside `source` or in a folder above it.
std::optional<std::filesystem::path> findAbove(const std::filesystem::path& source,
                                               const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::absolute(source, ec).parent_path();
  while (!dir.empty()) {
    if (std::filesystem::is_regular_file(dir / file, ec)) return (dir / file).lexically_normal();
    if (dir == dir.root_path()) break;
    dir = dir.parent_path();
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> findBeside(const std::filesystem::path& source,
                                                const std::string& file) {
  std::error_code ec;
  const std::filesystem::path p(file);
  if (p.is_absolute()) {
    if (std::filesystem::is_regular_file(p, ec)) return p;
    return std::nullopt;
  }
  if (!source.empty())
    if (auto found = findAbove(source, p)) return found;
  if (std::filesystem::is_regular_file(p, ec)) return p;
  return std::nullopt;
}

std::optional<std::filesystem::path> resolveScenePath(const Scene& scene, const std::string& file) {
  return findBeside(scene.source, file);
}

void moveScene(Scene& scene, const std::filesystem::path& file) {
  std::error_code ec;
  auto rebase = [&](std::string& name) {
    if (name.empty() || std::filesystem::path(name).is_absolute()) return;
    const auto now = findBeside(scene.source, name);
    if (!now) return;
    // Beside the new file or above it only: the working directory is not where the file is.
    const auto then = findAbove(file, name);
    if (then && std::filesystem::equivalent(*then, *now, ec)) return;
    name = std::filesystem::absolute(*now, ec).lexically_normal().string();
  };
  rebase(scene.robot.model);
  rebase(scene.robot.profile);
  for (Obstacle& o : scene.obstacles)
    if (auto* m = std::get_if<MeshObstacle>(&o.shape)) rebase(m->file);
  scene.source = file;
}

void recomputeFaceGrasps(Scene& scene) {
  if (scene.grasps_are_faces)
    scene.grasps = faceGrasps(scene.object_sx, scene.object_sy, scene.robot);
}

Scene loadScene(const std::filesystem::path& file) {
  return parseScene(parseJsonFile(file), file);
}

Scene parseScene(const Json& doc, const std::filesystem::path& file) {
  const JsonReader root(doc, file.string());
  root.expectObject();
  Scene scene;
  scene.source = file;

  if (!root.has("format")) root.fail("missing \"format\": expected \"pivot-scene/1\"");
  const JsonReader format = root.at("format");
  if (!format.value().is_string() || format.string() != kSceneFormat)
    format.fail("unknown format " + describeJson(format.value()) + ", expected \"" + kSceneFormat +
                "\"");

  scene.name = root.has("name") ? root.at("name").string() : file.stem().string();
  // The optional members the file wrote, by dotted name, saved back even at their defaults.
  auto given = [&](const std::string& key) { scene.given.insert(key); };
  if (root.has("name")) given("name");
  if (auto n = root.find("note")) scene.note = n->string();

  const JsonReader b = root.at("bounds");
  b.expectArray(4);
  scene.bounds = {
      b.at(0).inRange(-kCoordinate, kCoordinate), b.at(1).inRange(-kCoordinate, kCoordinate),
      b.at(2).inRange(-kCoordinate, kCoordinate), b.at(3).inRange(-kCoordinate, kCoordinate)};
  if (!(scene.bounds.xmax > scene.bounds.xmin)) b.at(2).fail("xmax must be > xmin");
  if (!(scene.bounds.ymax > scene.bounds.ymin)) b.at(3).fail("ymax must be > ymin");

  const JsonReader object = root.at("object");
  object.expectObject();
  const JsonReader objectSize = object.at("size");
  objectSize.expectArray(3);
  scene.object_sx = size(objectSize.at(0), kBodySize);
  scene.object_sy = size(objectSize.at(1), kBodySize);
  scene.object_sz = size(objectSize.at(2), kBodySize);
  if (auto m = object.find("mass"))
    scene.object_mass = m->inRange(0.0, 1000.0), given("object.mass");
  if (auto f = object.find("friction"))
    scene.object_friction = f->inRange(0.0, 5.0), given("object.friction");

  if (auto r = root.find("robot")) {
    r->expectObject();
    given("robot");
    if (auto m = r->find("model")) scene.robot.model = m->string(), given("robot.model");
    if (auto p = r->find("profile")) scene.robot.profile = p->string(), given("robot.profile");
  }
  // The volumes the scene does not write are its robot's profile's.
  if (const auto profile = sceneProfileFile(scene)) {
    const RobotSpec volumes = readProfileVolumes(*profile);
    copyRobotVolumes(volumes, scene.robot_defaults);
    copyRobotVolumes(volumes, scene.robot);
  }
  if (auto r = root.find("robot"))
    readRobotVolumes(*r, scene.robot, false,
                     [&](const std::string& key) { given("robot." + key); });
  if (auto g = root.find("grasps")) {
    given("grasps");
    if (g->value().is_string()) {
      if (g->string() != "faces")
        g->fail("expected \"faces\" or a list of [dx, dy, dyaw], got " + describeJson(g->value()));
    } else {
      const std::size_t n = g->expectArrayOfAtMost(limits::kGrasps, "grasps");
      if (n == 0) g->fail("the list of grasps is empty");
      scene.grasps_are_faces = false;
      for (std::size_t i = 0; i < n; ++i) scene.grasps.push_back(readPose(g->at(i)));
    }
  }
  recomputeFaceGrasps(scene);

  scene.start = readPose(root.at("start"));
  scene.goal = readPose(root.at("goal"));

  if (auto obs = root.find("obstacles")) {
    given("obstacles");
    const std::size_t n = obs->expectArrayOfAtMost(limits::kObstacles, "obstacles");
    for (std::size_t i = 0; i < n; ++i)
      scene.obstacles.push_back(readObstacle(obs->at(i), i, file));
  }

  if (auto p = root.find("planner")) {
    p->expectObject();
    given("planner");
    for (const char* key :
         {"turning_radius", "seed", "time_limit_s", "walk_turning_radius", "walk_linear_max"})
      if (p->has(key)) given(std::string("planner.") + key);
    PlannerSettings& s = scene.planner;
    using limits::kSceneMaxTurningRadius, limits::kSceneMinTurningRadius;
    if (auto v = p->find("turning_radius"))
      s.turning_radius = v->inRange(kSceneMinTurningRadius, kSceneMaxTurningRadius);
    if (auto v = p->find("seed")) s.seed = v->unsignedInteger();
    if (auto v = p->find("time_limit_s")) s.time_limit_s = size(*v, kMaxTimeLimit);
    if (auto v = p->find("walk_turning_radius"))
      s.walk_turning_radius = v->inRange(kSceneMinTurningRadius, kSceneMaxTurningRadius);
    if (auto v = p->find("walk_linear_max")) s.walk_linear_max = v->inRange(0.0, kBodySize);
  }

  scene.extra = unknownMembers(doc, {"format", "name", "note", "bounds", "object", "robot",
                                     "grasps", "start", "goal", "obstacles", "planner"});
  auto keepSection = [&](const char* key, std::initializer_list<const char*> known) {
    if (!doc.contains(key)) return;
    Json e = unknownMembers(doc[key], known);
    if (!e.empty()) scene.extra[key] = e;
  };
  keepSection("object", {"size", "mass", "friction"});
  keepSection("robot", {"model", "profile", "footprint", "height", "grasp_gap", "hands", "knees"});
  keepSection("planner",
              {"turning_radius", "seed", "time_limit_s", "walk_turning_radius", "walk_linear_max"});
  return scene;
}

Json sceneToJson(const Scene& scene) {
  // An optional member is written when the file had it or it differs from its default, so a
  // saved scene says what its author said and no more.
  const Scene defaults;
  const auto keep = [&](const std::string& key, bool differs) {
    return differs || scene.given.contains(key);
  };
  Json out = Json::object();
  out["format"] = kSceneFormat;
  if (keep("name", scene.source.empty() || scene.name != scene.source.stem().string()))
    out["name"] = scene.name;
  if (!scene.note.empty()) out["note"] = scene.note;
  out["bounds"] =
      Json::array({scene.bounds.xmin, scene.bounds.ymin, scene.bounds.xmax, scene.bounds.ymax});
  out["object"] = {{"size", Json::array({scene.object_sx, scene.object_sy, scene.object_sz})}};
  if (keep("object.mass", scene.object_mass != defaults.object_mass))
    out["object"]["mass"] = scene.object_mass;
  if (keep("object.friction", scene.object_friction != defaults.object_friction))
    out["object"]["friction"] = scene.object_friction;

  const RobotSpec& r = scene.robot;
  const RobotSpec r0;
  Json robot = Json::object();
  if (keep("robot.model", r.model != r0.model)) robot["model"] = r.model;
  if (keep("robot.profile", r.profile != r0.profile)) robot["profile"] = r.profile;
  writeRobotVolumes(
      r, scene.robot_defaults,
      [&](const std::string& key) { return scene.given.contains("robot." + key); }, robot);
  if (keep("robot", !robot.empty())) out["robot"] = robot;

  if (scene.grasps_are_faces) {
    if (keep("grasps", false)) out["grasps"] = "faces";
  } else {
    Json g = Json::array();
    for (const Pose2& p : scene.grasps) g.push_back(poseJson(p));
    out["grasps"] = g;
  }
  out["start"] = poseJson(scene.start);
  out["goal"] = poseJson(scene.goal);

  Json obstacles = Json::array();
  for (const Obstacle& o : scene.obstacles) {
    const auto keepField = [&](const char* key, bool differs) {
      return differs || o.given.contains(key);
    };
    Json j = Json::object();
    j["name"] = o.name;
    if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) {
      const BoxObstacle b0;
      Json box = {{"center", Json::array({b->cx, b->cy})}, {"size", Json::array({b->sx, b->sy})}};
      if (keepField("yaw", b->yaw != b0.yaw)) box["yaw"] = b->yaw;
      if (keepField("height", b->height != b0.height)) box["height"] = b->height;
      j["box"] = box;
    } else {
      const auto& m = std::get<MeshObstacle>(o.shape);
      const MeshObstacle m0;
      Json mesh = {{"file", m.file}};
      if (keepField("pose", m.pose != m0.pose)) mesh["pose"] = poseJson(m.pose);
      if (keepField("scale", m.scale != m0.scale)) mesh["scale"] = m.scale;
      j["mesh"] = mesh;
    }
    mergeUnknown(j, o.extra);
    obstacles.push_back(j);
  }
  if (keep("obstacles", !obstacles.empty())) out["obstacles"] = obstacles;

  const PlannerSettings& s = scene.planner;
  const PlannerSettings& s0 = defaults.planner;
  Json planner = Json::object();
  if (keep("planner.turning_radius", s.turning_radius != s0.turning_radius))
    planner["turning_radius"] = s.turning_radius;
  if (keep("planner.seed", s.seed != s0.seed)) planner["seed"] = s.seed;
  if (keep("planner.time_limit_s", s.time_limit_s != s0.time_limit_s))
    planner["time_limit_s"] = s.time_limit_s;
  if (keep("planner.walk_turning_radius", s.walk_turning_radius != s0.walk_turning_radius))
    planner["walk_turning_radius"] = s.walk_turning_radius;
  if (keep("planner.walk_linear_max", s.walk_linear_max != s0.walk_linear_max))
    planner["walk_linear_max"] = s.walk_linear_max;
  if (keep("planner", !planner.empty())) out["planner"] = planner;
  mergeUnknown(out, scene.extra);
  return out;
}

void saveScene(const Scene& scene, const std::filesystem::path& file) {
  writeFileAtomically(file, dumpJson(sceneToJson(scene), 2) + "\n");
}

}  // namespace pivot
