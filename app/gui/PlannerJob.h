#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "plan/Plan.h"
#include "regrasp/PlannerSettings.h"
#include "regrasp/RegraspPlanner.h"
#include "scene/Scene.h"
#include "trace/TraceJson.h"

namespace pivot::app {

/// What a finished planning run hands the GUI.
struct PlannerResult {
  Plan plan;
  std::vector<TraceEvent> events;
  TraceHeader header;
  bool cancelled = false;
  bool letGo = false;  ///< cancelled, and let go before it stopped: no plan, no trace
  std::string error;   ///< the planner could not start (a scene it cannot build), else empty
};

/// The planner on a worker thread. The UI reads its progress and takes its result under a
/// lock (MuJoCo simulate's pattern), so the worker never touches UI state and the UI never
/// waits for a step. Each run has its own state, so a run that does not stop in time after
/// Cancel (still building the world of a huge scene, which no step can interrupt) is let go:
/// it finishes alone, its result dropped, and the UI is free at once.
class PlannerJob {
 public:
  PlannerJob() = default;
  PlannerJob(const PlannerJob&) = delete;
  PlannerJob& operator=(const PlannerJob&) = delete;
  ~PlannerJob();

  /// Starts planning a copy of `scene`; a running job is cancelled first.
  void start(const Scene& scene, const RegraspSettings& settings);
  /// Asks the worker to stop and waits for it up to kCancelWait; one that has not stopped by
  /// then is let go, and the job ends as cancelled with no trace.
  void cancel();
  /// Waits for the worker to end.
  void join();

  bool running() const;
  /// Running, or done with a result not taken yet.
  bool pending() const;
  PlannerProgress progress() const;
  /// The trace events the worker added since the last call (sent with its progress, about
  /// every 100 ms, and once more when the search ends): the roadmaps as they grow.
  std::vector<TraceEvent> takeLiveEvents();
  /// The result once the worker is done (once: later calls give nothing).
  std::optional<PlannerResult> take();
  /// Seconds from cancel() to the job's end (the worker's, or letting it go), after a cancel.
  std::optional<double> cancelLatency() const;

  /// How long cancel() waits for the worker before letting it go.
  static constexpr std::chrono::milliseconds kCancelWait{80};

 private:
  /// What one run's worker shares with the job: only through this, under its lock.
  struct Run {
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable ended;
    bool done = false;
    PlannerProgress progress;
    std::vector<TraceEvent> live;  ///< trace events not yet taken by the UI
    std::optional<PlannerResult> result;
  };

  static void work(std::shared_ptr<Run> run, Scene scene, RegraspSettings settings);

  std::shared_ptr<Run> run_;
  std::thread thread_;
  std::vector<std::thread> letGo_;        ///< workers of runs let go, joined at the end
  std::optional<PlannerResult> dropped_;  ///< the result of the run let go last
  std::optional<double> cancelLatency_;
};

}  // namespace pivot::app
