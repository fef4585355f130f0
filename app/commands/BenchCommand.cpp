#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bitset>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "Command.h"
#include "OptionChecks.h"
#include "PlannerOptions.h"
#include "SceneLoading.h"
#include "optimize/PlanningRun.h"
#include "plan/PlanValidator.h"
#include "scene/AtomicFile.h"
#include "scene/JsonReader.h"

namespace pivot::app {

namespace {

struct BenchArgs {
  std::vector<std::string> scenes;
  int runs = 10;
  int threads = 1;
  std::string json;
  std::string omplLog;
  bool ablation = false;
  PlannerOptions planner;
};

/// One way of running the planner: the method asked for, or in an ablation the full method
/// without one addition.
struct Variant {
  std::string name;
  std::bitset<kAdditionCount> without;
};

struct RunResult {
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::Failed;
  bool valid = false;
  double time_s = 0.0;
  int regrasps = 0;
  double length_m = 0.0;  // box path plus walks
  double motion_s = 0.0;  // estimated seconds of robot motion
  int object_nodes = 0, grasp_nodes = 0, grasp_edges = 0, regrasp_links = 0, walk_nodes = 0;
  std::uint64_t collision_queries = 0;
  std::string visibility_end;
  std::string message;
};

struct SceneBench {
  std::string name;
  std::string variant;
  std::vector<RunResult> runs;
  double wall_s = 0.0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

RunResult runOne(const Scene& scene, const RegraspSettings& base, std::uint64_t seed) {
  RegraspSettings settings = base;
  settings.seed = seed;
  RegraspPlanner planner(scene, settings);
  PlanningRun run = runPlanning(planner, scene, settings);
  RunResult r;
  r.seed = seed;
  r.status = run.plan.status;
  r.time_s = run.plan.planning_time_s;
  r.message = run.plan.message;
  const Json& s = run.plan.stats;
  r.object_nodes = s.value("object_nodes", 0);
  for (const Json& g : s.value("grasp_roadmaps", Json::array())) {
    r.grasp_nodes += g.value("nodes", 0);
    r.grasp_edges += g.value("edges", 0);
  }
  r.regrasp_links = s.value("regrasp_links", 0);
  r.walk_nodes = s.value("walk_nodes", 0);
  r.visibility_end = s.value("visibility_end", "");
  r.collision_queries = s.value("collision_queries", std::uint64_t{0}) +
                        s.value("distance_queries", std::uint64_t{0});
  if (r.status == PlanStatus::Solved) {
    const PlanReport report = validatePlan(scene, planner.world(), run.plan);
    r.valid = report.valid();
    r.regrasps = run.plan.regrasps();
    r.length_m = report.object_path_m + report.walk_m;
    r.motion_s = run.plan.stats.value("motion_time_s", 0.0);
  }
  return r;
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

void printSummary(const SceneBench& b, const BenchArgs& args, std::ostream& out) {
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
                b.name.c_str(), b.variant.c_str(), b.runs.size(), args.threads,
                args.threads == 1 ? "" : "s", s["solved"].get<int>(), b.runs.size(),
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

// One line per variant, beside the full method's figures.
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

std::string hostName() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "UNKNOWN";
  return buf;
}

// OMPL's benchmark log format, so ompl_benchmark_statistics.py and Planner Arena can read it.
std::string omplLog(const std::vector<SceneBench>& benches, const BenchArgs& args,
                    const RegraspSettings& settings, const std::string& started,
                    double totalSeconds) {
  std::ostringstream out;
  out << "Pivot version " << PIVOT_VERSION << "\n";
  out << "Experiment " << (benches.size() == 1 ? benches[0].name : std::string("pivot")) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << hostName() << "\n";
  out << "Starting at " << started << "\n";
  out << "<<<|\n";
  for (const std::string& s : args.scenes) out << "scene " << s << "\n";
  out << "method " << (args.ablation ? "ablation" : args.planner.method) << ", seeds 1.."
      << args.runs << ", " << args.threads << " threads\n";
  out << "|>>>\n";
  out << "<<<|\n" << std::thread::hardware_concurrency() << " hardware threads\n|>>>\n";
  out << "1 is the random seed\n";
  out << settings.time_limit_s << " seconds per run\n";
  out << "0 MB per run\n";
  out << args.runs << " runs per planner\n";
  out << totalSeconds << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status|solved|failed|timeout\n";
  out << benches.size() << " planners\n";
  for (const SceneBench& b : benches) {
    std::string name = "pivot_" + b.variant + "_" + b.name;
    std::replace(name.begin(), name.end(), ' ', '_');
    std::replace(name.begin(), name.end(), '-', '_');
    out << name << "\n";
    out << "0 common properties\n";
    out << "11 properties for each run\n";
    out << "time REAL\nsolved BOOLEAN\nstatus ENUM\ncorrect solution BOOLEAN\nregrasps INTEGER\n"
           "solution length REAL\ngraph states INTEGER\ngraph motions INTEGER\nregrasp links "
           "INTEGER\n"
           "collision checks INTEGER\nseed INTEGER\n";
    out << b.runs.size() << " runs\n";
    for (const RunResult& r : b.runs) {
      const bool solved = r.status == PlanStatus::Solved;
      out << r.time_s << "; " << (solved ? 1 : 0) << "; " << static_cast<int>(r.status) << "; ";
      if (solved) {
        out << (r.valid ? 1 : 0) << "; " << r.regrasps << "; " << r.length_m << "; ";
      } else {
        out << "; ; ; ";
      }
      out << r.object_nodes + r.grasp_nodes + r.walk_nodes << "; " << r.grasp_edges << "; "
          << r.regrasp_links << "; " << r.collision_queries << "; " << r.seed << "; \n";
    }
    out << ".\n";
  }
  return out.str();
}

int runBench(const BenchArgs& args) {
  if (args.ablation && args.planner.method != "full") {
    std::cerr << "--ablation turns off the full method's additions one by one: it cannot run with "
                 "--planner "
              << args.planner.method << "\n";
    return kBadInput;
  }
  try {
    if (!args.json.empty()) checkWritable(args.json);
    if (!args.omplLog.empty()) checkWritable(args.omplLog);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  std::vector<LoadedScene> scenes;
  for (const std::string& file : args.scenes) {
    auto loaded = loadCheckedScene(file, std::cerr, true);
    if (!loaded) return kBadInput;
    scenes.push_back(std::move(*loaded));
  }
  const auto startClock = std::chrono::steady_clock::now();
  const std::time_t now = std::time(nullptr);
  char started[64];
  std::strftime(started, sizeof started, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  std::vector<SceneBench> benches;
  RegraspSettings lastSettings;
  const bool tty = ::isatty(STDERR_FILENO);
  std::vector<Variant> variants;
  if (args.ablation) {
    variants.push_back({"full", {}});
    for (const AdditionInfo& a : plannerAdditions()) {
      Variant v{std::string("without ") + a.name, {}};
      v.without.set(static_cast<std::size_t>(a.addition));
      variants.push_back(v);
    }
  } else {
    std::string name = args.planner.method;
    for (std::size_t i = 0; i < args.planner.without.size(); ++i)
      name += (i == 0 ? " without " : ",") + args.planner.without[i];
    variants.push_back({name, {}});
  }
  for (const LoadedScene& loaded : scenes) {
    const Scene& scene = loaded.scene;
    std::vector<SceneBench> sceneBenches;
    for (const Variant& variant : variants) {
      RegraspSettings settings = args.planner.settingsFor(scene);
      settings.without |= variant.without;
      lastSettings = settings;
      SceneBench bench;
      bench.name = scene.name;
      bench.variant = variant.name;
      bench.runs.resize(static_cast<std::size_t>(args.runs));
      std::atomic<int> next{0}, done{0};
      std::mutex progressMutex;
      const auto sceneStart = std::chrono::steady_clock::now();
      auto worker = [&] {
        for (int i = next++; i < args.runs; i = next++) {
          bench.runs[static_cast<std::size_t>(i)] =
              runOne(scene, settings, static_cast<std::uint64_t>(i + 1));
          const int d = ++done;
          if (tty) {
            std::lock_guard<std::mutex> lock(progressMutex);
            std::fprintf(stderr, "\r  %s, %s: %d/%d runs ", scene.name.c_str(),
                         variant.name.c_str(), d, args.runs);
          }
        }
      };
      std::vector<std::thread> pool;
      for (int t = 0; t < std::max(1, args.threads); ++t) pool.emplace_back(worker);
      for (std::thread& t : pool) t.join();
      if (tty) std::fprintf(stderr, "\r%70s\r", "");
      bench.wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - sceneStart).count();
      if (!args.ablation) printSummary(bench, args, std::cout);
      sceneBenches.push_back(std::move(bench));
    }
    if (args.ablation) printAblation(sceneBenches, std::cout);
    for (SceneBench& b : sceneBenches) benches.push_back(std::move(b));
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - startClock).count();
  try {
    if (!args.json.empty()) {
      Json doc = {{"format", "pivot-bench/1"},
                  {"method", args.ablation ? std::string("ablation") : args.planner.method},
                  {"threads", args.threads},
                  {"runs_per_scene", args.runs}};
      Json list = Json::array();
      for (const SceneBench& b : benches) {
        Json runs = Json::array();
        for (const RunResult& r : b.runs)
          runs.push_back({{"seed", r.seed},
                          {"status", statusName(r.status)},
                          {"valid", r.valid},
                          {"time_s", r.time_s},
                          {"regrasps", r.regrasps},
                          {"path_length_m", r.length_m},
                          {"motion_time_s", r.motion_s},
                          {"object_nodes", r.object_nodes},
                          {"grasp_nodes", r.grasp_nodes},
                          {"regrasp_links", r.regrasp_links},
                          {"walk_nodes", r.walk_nodes},
                          {"queries", r.collision_queries},
                          {"visibility_end", r.visibility_end},
                          {"message", r.message}});
        list.push_back({{"scene", b.name},
                        {"variant", b.variant},
                        {"summary", summaryJson(b)},
                        {"runs", runs}});
      }
      doc["scenes"] = list;
      writeFileAtomically(args.json, dumpJson(doc, 1) + "\n");
    }
    if (!args.omplLog.empty())
      writeFileAtomically(args.omplLog, omplLog(benches, args, lastSettings, started, total));
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  for (const SceneBench& b : benches)
    for (const RunResult& r : b.runs)
      if (r.status == PlanStatus::Solved && !r.valid)
        return kNotSolved;  // never hide an invalid plan
  return kOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench",
                                     "Plan each scene with seeds 1..N and print success rate, "
                                     "times, regrasps, path length and counts");
  sub->add_option("SCENE", args->scenes, "pivot-scene/1 files")->required();
  sub->add_option("--runs", args->runs, "seeds 1..N per scene")
      ->capture_default_str()
      ->check(integerIn(1, 1000000));
  sub->add_option("--threads", args->threads, "runs in parallel")
      ->capture_default_str()
      ->check(integerIn(1, 256));
  args->planner.addTo(*sub, false);
  sub->add_flag("--ablation", args->ablation,
                "run the full method, then the full method without each addition in turn "
                "(--planner list names them), and print them side by side");
  sub->add_option("--json", args->json, "write every run and the summaries as JSON here");
  sub->add_option(
      "--ompl-log", args->omplLog,
      "write OMPL's benchmark log format here (for ompl_benchmark_statistics.py, Planner Arena)");
  sub->callback([&run, args] { run = [args] { return runBench(*args); }; });
}

}  // namespace pivot::app
