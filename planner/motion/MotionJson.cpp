#include "motion/MotionJson.h"

#include <charconv>
#include <cmath>

#include "scene/AtomicFile.h"
#include "scene/InputLimits.h"
#include "scene/NumberText.h"

namespace pivot {

namespace {

constexpr int kDigits = 6;     // 1 micrometre, 1 microradian
constexpr int kComDigits = 9;  // second differences over 10 ms amplify rounding 10^4 times

void appendArray(std::string& out, const double* values, std::size_t n, int digits = kDigits) {
  out += '[';
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ", ";
    appendNumber(out, values[i], digits);
  }
  out += ']';
}

void appendPose(std::string& out, const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.linear());
  q.normalize();
  // One of the two quaternions of a rotation, always the same one.
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d& p = pose.translation();
  const double v[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  appendArray(out, v, 7);
}

void appendString(std::string& out, const std::string& s) {
  out += dumpJson(Json(s));
}

// Numbers of an array of exactly `n`, read without a JsonReader per element unless one is
// wrong (a motion has hundreds of thousands of them).
void readNumbers(const JsonReader& r, std::size_t n, double* out) {
  r.expectArray(n);
  const Json& a = r.value();
  for (std::size_t i = 0; i < n; ++i) {
    const Json& v = a[i];
    if (v.is_number() && std::isfinite(v.get<double>()))
      out[i] = v.get<double>();
    else
      out[i] = r.at(i).number();  // throws the located error
  }
}

Eigen::Isometry3d readPose3(const JsonReader& r) {
  double v[7];
  readNumbers(r, 7, v);
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    r.fail("the quaternion (qw, qx, qy, qz) must have norm 1, got " + std::to_string(norm));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return t;
}

template <typename E, int N>
E readName(const JsonReader& r, const char* (&name)(E), const char* expected) {
  const std::string s = r.string();
  for (int i = 0; i < N; ++i)
    if (s == name(static_cast<E>(i))) return static_cast<E>(i);
  r.fail(std::string("expected ") + expected + ", got " + describeJson(r.value()));
}

int readCount(const JsonReader& r) {
  const std::int64_t v = r.integer();
  if (v < 0 || v > 1000000000) r.fail("must be a count >= 0, got " + describeJson(r.value()));
  return static_cast<int>(v);
}

}  // namespace

const char* supportName(Support support) {
  switch (support) {
    case Support::Double:
      return "double";
    case Support::Left:
      return "left";
    case Support::Right:
      return "right";
  }
  return "double";
}

const char* motionPhaseName(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::Pivot:
      return "pivot";
    case MotionPhase::Step:
      return "step";
    case MotionPhase::Release:
      return "release";
    case MotionPhase::Walk:
      return "walk";
    case MotionPhase::Grasp:
      return "grasp";
  }
  return "walk";
}

const char* motionEventName(MotionEventType type) {
  switch (type) {
    case MotionEventType::Pivot:
      return "pivot";
    case MotionEventType::Step:
      return "step";
    case MotionEventType::Release:
      return "release";
    case MotionEventType::Grasp:
      return "grasp";
  }
  return "step";
}

std::string motionToText(const Motion& m) {
  std::string out;
  out.reserve(600 * m.frames.size() + 100 * m.events.size() + 4096);
  out += "{\n  \"format\": \"";
  out += kMotionFormat;
  out += "\",\n  \"robot\": ";
  appendString(out, m.robot);
  if (!m.profile.empty()) {
    out += ",\n  \"profile\": ";
    appendString(out, m.profile);
  }
  out += ",\n  \"dt\": ";
  appendNumber(out, m.dt, 9);
  if (m.box_mass_kg > 0.0) {
    out += ",\n  \"box_mass_kg\": ";
    appendNumber(out, m.box_mass_kg, 9);
  }
  out += ",\n  \"links\": {\"left_sole\": ";
  appendString(out, m.links.left_sole);
  out += ", \"right_sole\": ";
  appendString(out, m.links.right_sole);
  out += ", \"left_hand\": ";
  appendString(out, m.links.left_hand);
  out += ", \"right_hand\": ";
  appendString(out, m.links.right_hand);
  out += "},\n  \"joint_names\": [";
  for (std::size_t i = 0; i < m.joint_names.size(); ++i) {
    if (i) out += ", ";
    appendString(out, m.joint_names[i]);
  }
  out += "],\n  \"frames\": [";
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const MotionFrame& f = m.frames[i];
    out += i ? ",\n    {\"t\": " : "\n    {\"t\": ";
    appendNumber(out, f.t, kDigits);
    out += ", \"base\": ";
    appendPose(out, f.base);
    out += ", \"q\": ";
    appendArray(out, f.q.data(), static_cast<std::size_t>(f.q.size()));
    out += ", \"object\": ";
    appendPose(out, f.object);
    out += ", \"com\": ";
    appendArray(out, f.com.data(), 3, kComDigits);
    out += ", \"zmp\": ";
    appendArray(out, f.zmp.data(), 2);
    out += ", \"support\": \"";
    out += supportName(f.support);
    out += "\", \"grasp\": ";
    out += f.grasp ? "true" : "false";
    out += ", \"phase\": \"";
    out += motionPhaseName(f.phase);
    out += "\"}";
  }
  out += m.frames.empty() ? "],\n  \"events\": [" : "\n  ],\n  \"events\": [";
  for (std::size_t i = 0; i < m.events.size(); ++i) {
    const MotionEvent& e = m.events[i];
    out += i ? ",\n    {\"t\": " : "\n    {\"t\": ";
    appendNumber(out, e.t, kDigits);
    out += ", \"type\": \"";
    out += motionEventName(e.type);
    out += "\", \"detail\": ";
    appendString(out, e.detail);
    out += "}";
  }
  out += m.events.empty() ? "],\n" : "\n  ],\n";
  const MotionSummary& s = m.summary;
  out += "  \"summary\": {\"duration_s\": ";
  appendNumber(out, s.duration_s, kDigits);
  out += ", \"pivots\": " + std::to_string(s.pivots);
  out += ", \"steps\": " + std::to_string(s.steps);
  out += ", \"max_hand_error_m\": ";
  appendNumber(out, s.max_hand_error_m, kDigits);
  out += ", \"min_zmp_margin_m\": ";
  appendNumber(out, s.min_zmp_margin_m, kDigits);
  out += ", \"joint_limit_violations\": " + std::to_string(s.joint_limit_violations);
  out += ", \"link_obstacle_contact_frames\": " + std::to_string(s.link_obstacle_contact_frames);
  out += ", \"link_box_contact_frames\": " + std::to_string(s.link_box_contact_frames);
  out += ", \"self_contact_frames\": " + std::to_string(s.self_contact_frames);
  out += ", \"generation_time_s\": ";
  appendNumber(out, s.generation_time_s, 3);
  out += "}\n}\n";
  return out;
}

void saveMotion(const Motion& motion, const std::filesystem::path& file) {
  writeFileAtomically(file, motionToText(motion));
}

Motion loadMotion(const std::filesystem::path& file) {
  return parseMotion(parseJsonFile(file), file.string());
}

Motion parseMotion(const Json& doc, const std::string& file) {
  const JsonReader root(doc, file);
  root.expectObject();
  if (!root.has("format"))
    root.fail(std::string("missing \"format\": expected \"") + kMotionFormat + "\"");
  const JsonReader format = root.at("format");
  if (!format.value().is_string() || format.string() != kMotionFormat)
    format.fail("unknown format " + describeJson(format.value()) + ", expected \"" + kMotionFormat +
                "\"");

  Motion m;
  m.robot = root.at("robot").string();
  if (auto profile = root.find("profile")) m.profile = profile->string();
  m.dt = root.at("dt").inRange(1e-6, 1.0);
  if (auto mass = root.find("box_mass_kg")) m.box_mass_kg = mass->inRange(0.0, 1000.0);
  const JsonReader links = root.at("links");
  links.expectObject();
  m.links.left_sole = links.at("left_sole").string();
  m.links.right_sole = links.at("right_sole").string();
  m.links.left_hand = links.at("left_hand").string();
  m.links.right_hand = links.at("right_hand").string();
  const JsonReader names = root.at("joint_names");
  const std::size_t dof = names.expectArrayOfAtMost(1000, "joints");
  for (std::size_t i = 0; i < dof; ++i) m.joint_names.push_back(names.at(i).string());

  const JsonReader frames = root.at("frames");
  const std::size_t n = frames.expectArrayOfAtMost(limits::kMotionFrames, "frames");
  m.frames.reserve(n);
  double last = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader f = frames.at(i);
    f.expectObject();
    MotionFrame out;
    const JsonReader t = f.at("t");
    out.t = t.number();
    if (i > 0 && !(out.t > last))
      t.fail("times must increase, got " + describeJson(t.value()) + " after " +
             std::to_string(last));
    last = out.t;
    out.base = readPose3(f.at("base"));
    out.q.resize(static_cast<Eigen::Index>(dof));
    readNumbers(f.at("q"), dof, out.q.data());
    out.object = readPose3(f.at("object"));
    readNumbers(f.at("com"), 3, out.com.data());
    readNumbers(f.at("zmp"), 2, out.zmp.data());
    out.support =
        readName<Support, 3>(f.at("support"), supportName, "\"double\", \"left\" or \"right\"");
    out.grasp = f.at("grasp").boolean();
    out.phase = readName<MotionPhase, 5>(f.at("phase"), motionPhaseName,
                                         "\"pivot\", \"step\", \"release\", \"walk\" or \"grasp\"");
    m.frames.push_back(std::move(out));
  }

  const JsonReader events = root.at("events");
  const std::size_t k = events.expectArrayOfAtMost(limits::kMotionFrames, "events");
  for (std::size_t i = 0; i < k; ++i) {
    const JsonReader e = events.at(i);
    e.expectObject();
    MotionEvent out;
    out.t = e.at("t").number();
    out.type = readName<MotionEventType, 4>(e.at("type"), motionEventName,
                                            "\"pivot\", \"step\", \"release\" or \"grasp\"");
    if (auto d = e.find("detail")) out.detail = d->string();
    m.events.push_back(std::move(out));
  }

  const JsonReader s = root.at("summary");
  s.expectObject();
  m.summary.duration_s = s.at("duration_s").nonNegative();
  m.summary.pivots = readCount(s.at("pivots"));
  m.summary.steps = readCount(s.at("steps"));
  m.summary.max_hand_error_m = s.at("max_hand_error_m").nonNegative();
  m.summary.min_zmp_margin_m = s.at("min_zmp_margin_m").number();
  m.summary.joint_limit_violations = readCount(s.at("joint_limit_violations"));
  m.summary.generation_time_s = s.at("generation_time_s").nonNegative();
  for (const auto& [key, field] :
       {std::pair<const char*, int*>{"link_obstacle_contact_frames",
                                     &m.summary.link_obstacle_contact_frames},
        {"link_box_contact_frames", &m.summary.link_box_contact_frames},
        {"self_contact_frames", &m.summary.self_contact_frames}})
    if (auto v = s.find(key)) *field = readCount(*v);
  return m;
}

RobotModel loadMotionRobot(
    const Motion& motion, const std::string& file, const std::string& where,
    const std::function<std::optional<std::filesystem::path>(const std::string&)>& find) {
  const auto found = [&](const char* field, const std::string& name) {
    const auto path = find(name);
    if (!path)
      throw InputError(file + ": " + field + ": file '" + name + "' not found (looked " + where +
                       ")");
    return *path;
  };
  const std::filesystem::path urdf = found("robot", motion.robot);
  if (motion.profile.empty()) return RobotModel::load(urdf);
  return RobotModel::load(urdf, found("profile", motion.profile));
}

}  // namespace pivot
