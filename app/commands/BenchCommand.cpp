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

#include "BenchResults.h"
#include "Command.h"
#include "OptionChecks.h"
#include "PlannerOptions.h"
#include "SceneLoading.h"
#include "pipeline/PlanningRun.h"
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
  std::string shard;  ///< "K/N", empty for the whole grid
  PlannerOptions planner;
};

/// One way of running the planner: the method asked for, or in an ablation the full method
/// without one addition.
struct Variant {
  std::string name;
  std::bitset<kAdditionCount> without;
};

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
  r.critical_nodes = s.value("critical_nodes", 0);
  const Json phases = s.value("phase_time_s", Json::object());
  for (const std::string& p : kBenchPhases) r.phase_s.push_back(phases.value(p, 0.0));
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

// "K/N" with 1 <= K <= N, or nothing when the option is not given.
bool parseShard(const std::string& text, int& index, int& count) {
  index = count = 1;
  if (text.empty()) return true;
  char tail = 0;
  return std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) == 2 && count >= 1 &&
         count <= 1000000 && index >= 1 && index <= count;
}

int writeOutputs(const BenchRecord& record, const std::string& json, const std::string& log) {
  try {
    if (!json.empty()) writeFileAtomically(json, dumpJson(benchToJson(record), 1) + "\n");
    if (!log.empty()) writeFileAtomically(log, omplLog(record));
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  for (const SceneBench& b : record.benches)
    for (const RunResult& r : b.runs)
      if (r.status == PlanStatus::Solved && !r.valid)
        return kNotSolved;  // never hide an invalid plan
  return kOk;
}

void printRecord(const BenchRecord& record, bool ablation, std::ostream& out) {
  if (!ablation) {
    for (const SceneBench& b : record.benches) printSummary(b, record.threads, out);
    return;
  }
  // Each scene's variants, the full method first.
  for (std::size_t i = 0; i < record.benches.size();) {
    std::size_t j = i + 1;
    while (j < record.benches.size() && record.benches[j].variant != "full") ++j;
    printAblation({record.benches.begin() + static_cast<std::ptrdiff_t>(i),
                   record.benches.begin() + static_cast<std::ptrdiff_t>(j)},
                  out);
    i = j;
  }
}

int runBench(const BenchArgs& args) {
  if (args.scenes.empty()) {
    std::cerr << "bench: SCENE is required (or `pivot bench merge SHARD.json...`)\n";
    return kBadInput;
  }
  if (args.ablation && args.planner.method != "full") {
    std::cerr << "--ablation turns off the full method's additions one by one: it cannot run with "
                 "--planner "
              << args.planner.method << "\n";
    return kBadInput;
  }
  BenchRecord record;
  if (!parseShard(args.shard, record.shard_index, record.shard_count)) {
    std::cerr << "--shard: expected K/N with 1 <= K <= N, got '" << args.shard << "'\n";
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
  record.method = args.ablation ? std::string("ablation") : args.planner.method;
  record.threads = args.threads;
  record.runs_per_scene = args.runs;
  record.scene_files = args.scenes;
  record.started = started;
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
    for (const Variant& variant : variants) {
      RegraspSettings settings = args.planner.settingsFor(scene);
      settings.without |= variant.without;
      SceneBench bench;
      bench.name = scene.name;
      bench.variant = variant.name;
      bench.time_limit_s = settings.time_limit_s;
      // This shard's seeds of the scene bench.
      std::vector<std::uint64_t> seeds;
      for (int i = 1; i <= args.runs; ++i)
        if (inShard(record.benches.size(), static_cast<std::uint64_t>(i), args.runs,
                    record.shard_index, record.shard_count))
          seeds.push_back(static_cast<std::uint64_t>(i));
      bench.runs.resize(seeds.size());
      const int count = static_cast<int>(seeds.size());
      std::atomic<int> next{0}, done{0};
      std::mutex progressMutex;
      const auto sceneStart = std::chrono::steady_clock::now();
      auto worker = [&] {
        for (int i = next++; i < count; i = next++) {
          bench.runs[static_cast<std::size_t>(i)] =
              runOne(scene, settings, seeds[static_cast<std::size_t>(i)]);
          const int d = ++done;
          if (tty) {
            std::lock_guard<std::mutex> lock(progressMutex);
            std::fprintf(stderr, "\r  %s, %s: %d/%d runs ", scene.name.c_str(),
                         variant.name.c_str(), d, count);
          }
        }
      };
      std::vector<std::thread> pool;
      for (int t = 0; t < std::max(1, args.threads); ++t) pool.emplace_back(worker);
      for (std::thread& t : pool) t.join();
      if (tty) std::fprintf(stderr, "\r%70s\r", "");
      bench.wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - sceneStart).count();
      if (!args.ablation) printSummary(bench, args.threads, std::cout);
      record.benches.push_back(std::move(bench));
    }
    if (args.ablation)
      printAblation({record.benches.end() - static_cast<std::ptrdiff_t>(variants.size()),
                     record.benches.end()},
                    std::cout);
  }
  record.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - startClock).count();
  return writeOutputs(record, args.json, args.omplLog);
}

struct MergeArgs {
  std::vector<std::string> shards;
  std::string json;
  std::string omplLog;
  bool quiet = false;
};

int runMerge(const MergeArgs& args) {
  std::vector<BenchRecord> shards;
  BenchRecord merged;
  try {
    if (!args.json.empty()) checkWritable(args.json);
    if (!args.omplLog.empty()) checkWritable(args.omplLog);
    for (const std::string& file : args.shards)
      shards.push_back(benchFromJson(parseJsonFile(file), file));
    merged = mergeShards(shards, args.shards);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return kBadInput;
  }
  if (!args.quiet) printRecord(merged, merged.method == "ablation", std::cout);
  return writeOutputs(merged, args.json, args.omplLog);
}

}  // namespace

void addBenchCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand("bench",
                                     "Plan each scene with seeds 1..N and print success rate, "
                                     "times, regrasps, path length and counts");
  sub->add_option("SCENE", args->scenes, "pivot-scene/1 files");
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
  sub->add_option("--shard", args->shard,
                  "K/N: run only the K-th of N shares of the (scene, variant, seed) grid, for a "
                  "job array; `pivot bench merge` joins the shards' --json files");
  sub->callback([&run, args, sub] {
    if (sub->get_subcommands().empty()) run = [args] { return runBench(*args); };
  });

  auto merge = std::make_shared<MergeArgs>();
  CLI::App* join = sub->add_subcommand(
      "merge",
      "Join the --json files of `pivot bench --shard K/N` runs (all N of them) into what one "
      "run would have written: the summaries printed, --json and --ompl-log as bench writes "
      "them (exit 0, 1 when a run's plan was not valid, 2 bad input)");
  join->add_option("SHARD", merge->shards, "pivot-bench/1 files of shards 1..N, any order")
      ->required();
  join->add_option("--json", merge->json, "write the merged runs and summaries as JSON here");
  join->add_option("--ompl-log", merge->omplLog, "write OMPL's benchmark log format here");
  join->add_flag("--quiet", merge->quiet, "print no summaries");
  join->callback([&run, merge] { run = [merge] { return runMerge(*merge); }; });
}

}  // namespace pivot::app
