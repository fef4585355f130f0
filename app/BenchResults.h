#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "plan/Plan.h"
#include "scene/JsonReader.h"

namespace pivot::app {

/// What one planning run of a benchmark gave.
struct RunResult {
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::Failed;
  bool valid = false;
  double time_s = 0.0;
  int regrasps = 0;
  double length_m = 0.0;  ///< box path plus walks
  double motion_s = 0.0;  ///< estimated seconds of robot motion
  int object_nodes = 0, critical_nodes = 0, grasp_nodes = 0, grasp_edges = 0, regrasp_links = 0,
      walk_nodes = 0;
  std::uint64_t collision_queries = 0;
  /// Seconds in each phase, in kBenchPhases' order (0 for a phase that did not run).
  std::vector<double> phase_s;
  std::string visibility_end;
  std::string message;
};

/// The phases whose times a run records.
inline const std::vector<std::string> kBenchPhases{"walk", "visibility", "seeding", "diffusion",
                                                   "optimization"};

/// The runs of one scene with one planner variant.
struct SceneBench {
  std::string name;
  std::string variant;
  double time_limit_s = 0.0;
  std::vector<RunResult> runs;  ///< in seed order
  double wall_s = 0.0;
};

/// A pivot-bench/1 document: a benchmark, or one shard of one.
struct BenchRecord {
  std::string method;  ///< the planner method, or "ablation"
  int threads = 1;
  int runs_per_scene = 0;
  std::vector<std::string> scene_files;
  /// This record holds shard `shard_index` of `shard_count` (1-based) of the (scene, variant,
  /// seed) grid: the cells whose index in that order is shard_index - 1 modulo shard_count.
  int shard_index = 1, shard_count = 1;
  std::string started;  ///< local time, "YYYY-MM-DD HH:MM:SS"
  double total_s = 0.0;
  std::vector<SceneBench> benches;  ///< scene by scene, each scene's variants in order
};

/// Whether the grid cell (bench `b` of the record, seed) falls to the shard.
bool inShard(std::size_t bench, std::uint64_t seed, int runsPerScene, int shardIndex,
             int shardCount);

/// The figures of a scene bench: success, time, regrasp and length quantiles.
Json summaryJson(const SceneBench& b);
Json benchToJson(const BenchRecord& record);
/// Reads a pivot-bench/1 file's document; throws InputError naming the file and field.
BenchRecord benchFromJson(const Json& doc, const std::string& file);
/// Joins the shards of one benchmark into the record one run of it would have written (the
/// timings apart: wall times and the total add up, the start is the earliest). Throws
/// InputError naming the file when the shards are not all the shards of one benchmark.
BenchRecord mergeShards(const std::vector<BenchRecord>& shards,
                        const std::vector<std::string>& files);

/// The summary block `pivot bench` prints for a scene bench.
void printSummary(const SceneBench& b, int threads, std::ostream& out);
/// One line per variant, beside the first (the full method).
void printAblation(const std::vector<SceneBench>& benches, std::ostream& out);
/// OMPL's benchmark log format (ompl_benchmark_statistics.py, Planner Arena), with our run
/// properties typed.
std::string omplLog(const BenchRecord& record);

}  // namespace pivot::app
