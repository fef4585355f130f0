#include "BenchResults.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>
#include <thread>

namespace pivot::app {

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string hostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "UNKNOWN";
  return buf;
}

int count(const JsonReader& r, std::int64_t lo, std::int64_t hi) {
  const std::int64_t v = r.integer();
  if (v < lo || v > hi)
    r.fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
           std::to_string(v));
  return static_cast<int>(v);
}

// The elements of an array member.
std::vector<JsonReader> items(const JsonReader& r) {
  std::vector<JsonReader> out;
  const std::size_t n = r.expectArray();
  for (std::size_t i = 0; i < n; ++i) out.push_back(r.at(i));
  return out;
}

PlanStatus statusFromName(const JsonReader& r) {
  const std::string s = r.string();
  for (PlanStatus p : {PlanStatus::Solved, PlanStatus::Failed, PlanStatus::Timeout})
    if (s == statusName(p)) return p;
  r.fail("unknown status \"" + s + "\", expected solved, failed or timeout");
}

// The values OMPL's log gives the visibility phase's end, in its enum's order.
const std::vector<std::string> kVisibilityEnds{"rule", "node cap", "unfinished", "skipped"};

RunResult runFromJson(const JsonReader& r) {
  RunResult run;
  run.seed = r.at("seed").unsignedInteger();
  run.status = statusFromName(r.at("status"));
  run.valid = r.at("valid").boolean();
  run.time_s = r.at("time_s").inRange(0.0, 1e9);
  run.regrasps = count(r.at("regrasps"), 0, 1000000);
  run.length_m = r.at("path_length_m").inRange(0.0, 1e9);
  run.motion_s = r.at("motion_time_s").inRange(0.0, 1e12);
  run.object_nodes = count(r.at("object_nodes"), 0, 1 << 30);
  run.critical_nodes = count(r.at("critical_nodes"), 0, 1 << 30);
  run.grasp_nodes = count(r.at("grasp_nodes"), 0, 1 << 30);
  run.grasp_edges = count(r.at("grasp_edges"), 0, 1 << 30);
  run.regrasp_links = count(r.at("regrasp_links"), 0, 1 << 30);
  run.walk_nodes = count(r.at("walk_nodes"), 0, 1 << 30);
  run.collision_queries = r.at("queries").unsignedInteger();
  const JsonReader phases = r.at("phase_time_s");
  for (const std::string& p : kBenchPhases)
    run.phase_s.push_back(phases.has(p) ? phases.at(p).inRange(0.0, 1e9) : 0.0);
  run.visibility_end = r.at("visibility_end").string();
  run.message = r.at("message").string();
  return run;
}

Json runToJson(const RunResult& r) {
  Json phases = Json::object();
  for (std::size_t i = 0; i < kBenchPhases.size() && i < r.phase_s.size(); ++i)
    phases[kBenchPhases[i]] = r.phase_s[i];
  return {{"seed", r.seed},
          {"status", statusName(r.status)},
          {"valid", r.valid},
          {"time_s", r.time_s},
          {"phase_time_s", phases},
          {"regrasps", r.regrasps},
          {"path_length_m", r.length_m},
          {"motion_time_s", r.motion_s},
          {"object_nodes", r.object_nodes},
          {"critical_nodes", r.critical_nodes},
          {"grasp_nodes", r.grasp_nodes},
          {"grasp_edges", r.grasp_edges},
          {"regrasp_links", r.regrasp_links},
          {"walk_nodes", r.walk_nodes},
          {"queries", r.collision_queries},
          {"visibility_end", r.visibility_end},
          {"message", r.message}};
}

}  // namespace

bool inShard(std::size_t bench, std::uint64_t seed, int runsPerScene, int shardIndex,
             int shardCount) {
  const std::uint64_t cell = bench * static_cast<std::uint64_t>(runsPerScene) + (seed - 1);
  return cell % static_cast<std::uint64_t>(shardCount) ==
         static_cast<std::uint64_t>(shardIndex - 1);
}

Json summaryJson(const SceneBench& b) {
  std::vector<double> times, regrasps, lengths, motions, nodes, queries;
  int solved = 0, invalid = 0, byRule = 0;
  for (const RunResult& r : b.runs) {
    byRule += r.visibility_end == "rule" ? 1 : 0;
    times.push_back(r.time_s);
    nodes.push_back(r.object_nodes + r.grasp_nodes + r.walk_nodes);
    queries.push_back(static_cast<double>(r.collision_queries));
    if (r.status != PlanStatus::Solved) continue;
    ++solved;
    invalid += r.valid ? 0 : 1;
    regrasps.push_back(r.regrasps);
    lengths.push_back(r.length_m);
    motions.push_back(r.motion_s);
  }
  Json s = Json::object();
  s["runs"] = b.runs.size();
  s["visibility_by_rule"] = byRule;
  s["solved"] = solved;
  s["invalid"] = invalid;
  s["time_s"] = {{"min", quantile(times, 0)},
                 {"median", quantile(times, 0.5)},
                 {"p95", quantile(times, 0.95)},
                 {"max", quantile(times, 1)}};
  s["regrasps"] = {{"min", quantile(regrasps, 0)},
                   {"median", quantile(regrasps, 0.5)},
                   {"max", quantile(regrasps, 1)}};
  s["path_length_m_median"] = quantile(lengths, 0.5);
  s["motion_time_s_median"] = quantile(motions, 0.5);
  s["nodes_median"] = quantile(nodes, 0.5);
  s["queries_median"] = quantile(queries, 0.5);
  s["wall_s"] = b.wall_s;
  return s;
}

Json benchToJson(const BenchRecord& record) {
  Json doc = {{"format", "pivot-bench/1"},
              {"method", record.method},
              {"threads", record.threads},
              {"runs_per_scene", record.runs_per_scene},
              {"scene_files", record.scene_files}};
  if (record.shard_count > 1)
    doc["shard"] = std::to_string(record.shard_index) + "/" + std::to_string(record.shard_count);
  doc["started"] = record.started;
  doc["total_s"] = record.total_s;
  Json list = Json::array();
  for (const SceneBench& b : record.benches) {
    Json runs = Json::array();
    for (const RunResult& r : b.runs) runs.push_back(runToJson(r));
    list.push_back({{"scene", b.name},
                    {"variant", b.variant},
                    {"time_limit_s", b.time_limit_s},
                    {"summary", summaryJson(b)},
                    {"runs", runs}});
  }
  doc["scenes"] = list;
  return doc;
}

BenchRecord benchFromJson(const Json& doc, const std::string& file) {
  const JsonReader root(doc, file);
  root.expectObject();
  if (!root.has("format") || !root.at("format").value().is_string() ||
      root.at("format").string() != "pivot-bench/1")
    root.fail("not a pivot-bench/1 file (its \"format\" is missing or another)");
  BenchRecord r;
  r.method = root.at("method").string();
  r.threads = count(root.at("threads"), 1, 256);
  r.runs_per_scene = count(root.at("runs_per_scene"), 1, 1000000);
  for (const JsonReader& f : items(root.at("scene_files"))) r.scene_files.push_back(f.string());
  if (root.has("shard")) {
    const JsonReader shard = root.at("shard");
    int k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(shard.string().c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 ||
        k > n)
      shard.fail("expected \"K/N\" with 1 <= K <= N, got \"" + shard.string() + "\"");
    r.shard_index = k;
    r.shard_count = n;
  }
  r.started = root.at("started").string();
  r.total_s = root.at("total_s").inRange(0.0, 1e12);
  for (const JsonReader& s : items(root.at("scenes"))) {
    SceneBench b;
    b.name = s.at("scene").string();
    b.variant = s.at("variant").string();
    b.time_limit_s = s.at("time_limit_s").inRange(0.0, 1e9);
    b.wall_s = s.at("summary").at("wall_s").inRange(0.0, 1e12);
    for (const JsonReader& run : items(s.at("runs"))) b.runs.push_back(runFromJson(run));
    r.benches.push_back(std::move(b));
  }
  return r;
}

BenchRecord mergeShards(const std::vector<BenchRecord>& shards,
                        const std::vector<std::string>& files) {
  if (shards.empty()) throw InputError("bench merge: no shard files given");
  const BenchRecord& first = shards.front();
  BenchRecord out = first;
  out.shard_index = out.shard_count = 1;
  out.total_s = 0.0;
  for (SceneBench& b : out.benches) {
    b.runs.clear();
    b.wall_s = 0.0;
  }
  std::vector<bool> seen(static_cast<std::size_t>(first.shard_count) + 1, false);
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const BenchRecord& s = shards[i];
    const std::string& file = files[i];
    auto refuse = [&](const std::string& why) {
      throw InputError(file + ": not a shard of the same benchmark as " + files[0] + ": " + why);
    };
    if (s.shard_count != first.shard_count)
      refuse("shard " + std::to_string(s.shard_index) + "/" + std::to_string(s.shard_count) +
             " against " + std::to_string(first.shard_index) + "/" +
             std::to_string(first.shard_count));
    if (s.method != first.method) refuse("method " + s.method + " against " + first.method);
    if (s.runs_per_scene != first.runs_per_scene)
      refuse(std::to_string(s.runs_per_scene) + " runs per scene against " +
             std::to_string(first.runs_per_scene));
    if (s.benches.size() != first.benches.size())
      refuse(std::to_string(s.benches.size()) + " scene benches against " +
             std::to_string(first.benches.size()));
    for (std::size_t b = 0; b < s.benches.size(); ++b)
      if (s.benches[b].name != first.benches[b].name ||
          s.benches[b].variant != first.benches[b].variant)
        refuse("scenes[" + std::to_string(b) + "] is " + s.benches[b].name + " (" +
               s.benches[b].variant + ") against " + first.benches[b].name + " (" +
               first.benches[b].variant + ")");
    if (seen[static_cast<std::size_t>(s.shard_index)])
      throw InputError(file + ": shard " + std::to_string(s.shard_index) + "/" +
                       std::to_string(s.shard_count) + " is given twice");
    seen[static_cast<std::size_t>(s.shard_index)] = true;
    for (std::size_t b = 0; b < s.benches.size(); ++b) {
      for (const RunResult& r : s.benches[b].runs) {
        if (r.seed < 1 || r.seed > static_cast<std::uint64_t>(s.runs_per_scene) ||
            !inShard(b, r.seed, s.runs_per_scene, s.shard_index, s.shard_count))
          throw InputError(file + ": scenes[" + std::to_string(b) + "]: seed " +
                           std::to_string(r.seed) + " is not shard " +
                           std::to_string(s.shard_index) + "/" + std::to_string(s.shard_count) +
                           "'s");
        out.benches[b].runs.push_back(r);
      }
      out.benches[b].wall_s += s.benches[b].wall_s;
    }
    out.total_s += s.total_s;
    out.started = std::min(out.started, s.started);
    out.threads = std::max(out.threads, s.threads);
  }
  for (int k = 1; k <= first.shard_count; ++k)
    if (!seen[static_cast<std::size_t>(k)])
      throw InputError("bench merge: shard " + std::to_string(k) + "/" +
                       std::to_string(first.shard_count) + " is missing");
  for (std::size_t b = 0; b < out.benches.size(); ++b) {
    std::vector<RunResult>& runs = out.benches[b].runs;
    std::sort(runs.begin(), runs.end(),
              [](const RunResult& x, const RunResult& y) { return x.seed < y.seed; });
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].seed != i + 1)
        throw InputError("bench merge: scenes[" + std::to_string(b) + "] (" + out.benches[b].name +
                         "): seed " + std::to_string(i + 1) + " is missing or given twice");
    if (runs.size() != static_cast<std::size_t>(out.runs_per_scene))
      throw InputError("bench merge: scenes[" + std::to_string(b) + "] (" + out.benches[b].name +
                       ") has " + std::to_string(runs.size()) + " runs, expected " +
                       std::to_string(out.runs_per_scene));
  }
  return out;
}

void printSummary(const SceneBench& b, int threads, std::ostream& out) {
  const Json s = summaryJson(b);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s (%s, %zu runs, %d thread%s)\n"
                "  solved    %d/%zu%s\n"
                "  time      min %.2f s  median %.2f s  p95 %.2f s  max %.2f s\n"
                "  regrasps  median %.0f (%.0f..%.0f)\n"
                "  path      median %.1f m (box path + walks), about %.0f s of motion\n"
                "  nodes     median %.0f (object + grasp roadmaps + walking roadmap)\n"
                "  queries   median %.0f (collision + distance)\n",
                b.name.c_str(), b.variant.c_str(), b.runs.size(), threads, threads == 1 ? "" : "s",
                s["solved"].get<int>(), b.runs.size(),
                s["invalid"].get<int>()
                    ? ("  (" + std::to_string(s["invalid"].get<int>()) + " INVALID)").c_str()
                    : "",
                s["time_s"]["min"].get<double>(), s["time_s"]["median"].get<double>(),
                s["time_s"]["p95"].get<double>(), s["time_s"]["max"].get<double>(),
                s["regrasps"]["median"].get<double>(), s["regrasps"]["min"].get<double>(),
                s["regrasps"]["max"].get<double>(), s["path_length_m_median"].get<double>(),
                s["motion_time_s_median"].get<double>(), s["nodes_median"].get<double>(),
                s["queries_median"].get<double>());
  out << buf;
}

void printAblation(const std::vector<SceneBench>& benches, std::ostream& out) {
  const Json full = summaryJson(benches.front());
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s ablation, %zu runs each\n  %-26s %7s %9s %9s %8s %9s\n",
                benches.front().name.c_str(), benches.front().runs.size(), "variant", "solved",
                "time", "vs full", "regrasps", "path");
  out << buf;
  for (const SceneBench& b : benches) {
    const Json s = summaryJson(b);
    const double time = s["time_s"]["median"].get<double>();
    const double fullTime = full["time_s"]["median"].get<double>();
    std::snprintf(buf, sizeof buf, "  %-26s %3d/%-3zu %7.2f s %8.2fx %4.0f..%-3.0f %7.1f m%s\n",
                  b.variant.c_str(), s["solved"].get<int>(), b.runs.size(), time,
                  fullTime > 0 ? time / fullTime : 0.0, s["regrasps"]["min"].get<double>(),
                  s["regrasps"]["max"].get<double>(), s["path_length_m_median"].get<double>(),
                  s["invalid"].get<int>() ? "  INVALID PLANS" : "");
    out << buf;
  }
}

std::string omplLog(const BenchRecord& record) {
  std::ostringstream out;
  const std::vector<SceneBench>& benches = record.benches;
  out << "Pivot version " << PIVOT_VERSION << "\n";
  out << "Experiment " << (benches.size() == 1 ? benches[0].name : std::string("pivot")) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << hostName() << "\n";
  out << "Starting at " << record.started << "\n";
  out << "<<<|\n";
  for (const std::string& s : record.scene_files) out << "scene " << s << "\n";
  out << "method " << record.method << ", seeds 1.." << record.runs_per_scene << ", "
      << record.threads << " threads\n";
  out << "|>>>\n";
  out << "<<<|\n" << std::thread::hardware_concurrency() << " hardware threads\n|>>>\n";
  out << "1 is the random seed\n";
  out << (benches.empty() ? 0.0 : benches.back().time_limit_s) << " seconds per run\n";
  out << "0 MB per run\n";
  out << record.runs_per_scene << " runs per planner\n";
  out << record.total_s << " seconds spent to collect the data\n";
  out << "2 enum types\n";
  out << "status|solved|failed|timeout\n";
  out << "visibility_end";
  for (const std::string& v : kVisibilityEnds) out << "|" << v;
  out << "\n";
  out << benches.size() << " planners\n";
  for (const SceneBench& b : benches) {
    std::string name = "pivot_" + b.variant + "_" + b.name;
    std::replace(name.begin(), name.end(), ' ', '_');
    std::replace(name.begin(), name.end(), '-', '_');
    out << name << "\n";
    out << "0 common properties\n";
    out << 16 + kBenchPhases.size() << " properties for each run\n";
    out << "time REAL\nsolved BOOLEAN\nstatus ENUM\ncorrect solution BOOLEAN\nregrasps INTEGER\n"
           "solution length REAL\nmotion time REAL\ngraph states INTEGER\ngraph motions "
           "INTEGER\nobject nodes INTEGER\ncritical configurations INTEGER\ngrasp nodes "
           "INTEGER\nregrasp links INTEGER\nwalk nodes INTEGER\ncollision checks INTEGER\n"
           "visibility end ENUM\n";
    for (const std::string& p : kBenchPhases) out << p << " time REAL\n";
    out << b.runs.size() << " runs\n";
    for (const RunResult& r : b.runs) {
      const bool solved = r.status == PlanStatus::Solved;
      out << r.time_s << "; " << (solved ? 1 : 0) << "; " << static_cast<int>(r.status) << "; ";
      if (solved)
        out << (r.valid ? 1 : 0) << "; " << r.regrasps << "; " << r.length_m << "; " << r.motion_s
            << "; ";
      else
        out << "; ; ; ; ";
      const auto end = std::find(kVisibilityEnds.begin(), kVisibilityEnds.end(), r.visibility_end);
      out << r.object_nodes + r.grasp_nodes + r.walk_nodes << "; " << r.grasp_edges << "; "
          << r.object_nodes << "; " << r.critical_nodes << "; " << r.grasp_nodes << "; "
          << r.regrasp_links << "; " << r.walk_nodes << "; " << r.collision_queries << "; ";
      if (end != kVisibilityEnds.end()) out << end - kVisibilityEnds.begin();
      out << "; ";
      for (std::size_t i = 0; i < kBenchPhases.size(); ++i)
        out << (i < r.phase_s.size() ? r.phase_s[i] : 0.0) << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace pivot::app
