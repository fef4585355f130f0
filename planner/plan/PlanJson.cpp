#include "plan/PlanJson.h"

#include "scene/AtomicFile.h"
#include "scene/InputLimits.h"

namespace pivot {

namespace {

int readGrasp(const JsonReader& r) {
  const std::int64_t g = r.integer();
  if (g < 0 || g > 1000000) r.fail("must be a grasp index >= 0, got " + describeJson(r.value()));
  return static_cast<int>(g);
}

}  // namespace

const char* statusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Failed:
      return "failed";
    case PlanStatus::Timeout:
      return "timeout";
  }
  return "failed";
}

Plan loadPlan(const std::filesystem::path& file) {
  return parsePlan(parseJsonFile(file), file.string());
}

Plan parsePlan(const Json& doc, const std::string& file) {
  const JsonReader root(doc, file);
  root.expectObject();
  if (!root.has("format")) root.fail("missing \"format\": expected \"pivot-plan/1\"");
  const JsonReader format = root.at("format");
  if (!format.value().is_string() || format.string() != kPlanFormat)
    format.fail("unknown format " + describeJson(format.value()) + ", expected \"" + kPlanFormat +
                "\"");

  Plan plan;
  plan.scene = root.at("scene").string();
  const JsonReader status = root.at("status");
  const std::string s = status.string();
  if (s == "solved")
    plan.status = PlanStatus::Solved;
  else if (s == "failed")
    plan.status = PlanStatus::Failed;
  else if (s == "timeout")
    plan.status = PlanStatus::Timeout;
  else
    status.fail("expected \"solved\", \"failed\" or \"timeout\", got " +
                describeJson(status.value()));
  if (auto m = root.find("message")) plan.message = m->string();
  if (auto v = root.find("seed")) plan.seed = v->unsignedInteger();
  if (auto v = root.find("planning_time_s")) plan.planning_time_s = v->nonNegative();
  if (auto v = root.find("turning_radius"))
    plan.turning_radius = v->inRange(limits::kMinTurningRadius, limits::kMaxTurningRadius);
  if (auto v = root.find("stats")) {
    v->expectObject();
    plan.stats = v->value();
  }

  const JsonReader segments = root.at("segments");
  const std::size_t n = segments.expectArrayOfAtMost(limits::kPlanSamples, "segments");
  std::size_t total = 0;  // samples of all segments so far
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader seg = segments.at(i);
    seg.expectObject();
    PlanSegment out;
    const JsonReader type = seg.at("type");
    const std::string t = type.string();
    if (t == "transfer") {
      out.type = PlanSegment::Type::Transfer;
      out.grasp = readGrasp(seg.at("grasp"));
    } else if (t == "transit") {
      out.type = PlanSegment::Type::Transit;
      out.from_grasp = readGrasp(seg.at("from_grasp"));
      out.to_grasp = readGrasp(seg.at("to_grasp"));
    } else {
      type.fail("expected \"transfer\" or \"transit\", got " + describeJson(type.value()));
    }
    const JsonReader samples = seg.at("samples");
    const std::size_t m = samples.expectArrayOfAtMost(limits::kPlanSamples - total, "samples");
    if (m == 0) samples.fail("a segment needs at least one sample");
    total += m;
    out.samples.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      const JsonReader sample = samples.at(k);
      sample.expectObject();
      PlanSample ps;
      ps.object = readPose(sample.at("object"));
      ps.robot = readPose(sample.at("robot"));
      if (out.type == PlanSegment::Type::Transfer) ps.edge = readPose(sample.at("edge"));
      out.samples.push_back(ps);
    }
    plan.segments.push_back(std::move(out));
  }
  if (auto r = root.find("regrasps")) {
    const std::int64_t stated = r->integer();
    if (stated != plan.regrasps())
      r->fail("says " + std::to_string(stated) + " but the plan has " +
              std::to_string(plan.regrasps()) + " transit segments");
  }
  return plan;
}

Json planToJson(const Plan& plan) {
  Json out = Json::object();
  out["format"] = kPlanFormat;
  out["scene"] = plan.scene;
  out["status"] = statusName(plan.status);
  if (!plan.message.empty()) out["message"] = plan.message;
  out["seed"] = plan.seed;
  out["planning_time_s"] = plan.planning_time_s;
  out["turning_radius"] = plan.turning_radius;
  out["regrasps"] = plan.regrasps();
  out["stats"] = plan.stats;
  Json segments = Json::array();
  for (const PlanSegment& seg : plan.segments) {
    Json j = Json::object();
    if (seg.type == PlanSegment::Type::Transfer) {
      j["type"] = "transfer";
      j["grasp"] = seg.grasp;
    } else {
      j["type"] = "transit";
      j["from_grasp"] = seg.from_grasp;
      j["to_grasp"] = seg.to_grasp;
    }
    Json samples = Json::array();
    for (const PlanSample& s : seg.samples) {
      Json sj = {{"object", poseJson(s.object)}, {"robot", poseJson(s.robot)}};
      if (s.edge) sj["edge"] = poseJson(*s.edge);
      samples.push_back(std::move(sj));
    }
    j["samples"] = std::move(samples);
    segments.push_back(std::move(j));
  }
  out["segments"] = std::move(segments);
  return out;
}

std::string planToText(const Plan& plan) {
  // Top-level fields one per line and one sample per line: readable, diffable, and not one
  // number per line.
  const Json doc = planToJson(plan);
  std::string out = "{\n";
  bool first = true;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    out += first ? "" : ",\n";
    first = false;
    out += "  " + dumpJson(Json(it.key())) + ": ";
    if (it.key() != "segments") {
      out += dumpJson(it.value());
      continue;
    }
    out += "[";
    bool firstSegment = true;
    for (const Json& seg : it.value()) {
      out += firstSegment ? "\n" : ",\n";
      firstSegment = false;
      out += "    {";
      for (auto f = seg.begin(); f != seg.end(); ++f) {
        if (f.key() == "samples") continue;
        out += dumpJson(Json(f.key())) + ": " + dumpJson(f.value()) + ", ";
      }
      out += "\"samples\": [";
      bool firstSample = true;
      for (const Json& sample : seg["samples"]) {
        out += firstSample ? "\n" : ",\n";
        firstSample = false;
        out += "      " + dumpJson(sample);
      }
      out += "\n    ]}";
    }
    out += firstSegment ? "]" : "\n  ]";
  }
  out += "\n}\n";
  return out;
}

void savePlan(const Plan& plan, const std::filesystem::path& file) {
  writeFileAtomically(file, planToText(plan));
}

}  // namespace pivot
