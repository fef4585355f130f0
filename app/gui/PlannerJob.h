#pragma once

#include <atomic>
#include <chrono>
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
  std::string error;  ///< the planner could not start (a scene it cannot build), else empty
};

/// The planner on a worker thread. The UI reads its progress and takes its result under a
/// lock (MuJoCo simulate's pattern), so the worker never touches UI state and the UI never
/// waits for a step.
class PlannerJob {
 public:
  PlannerJob() = default;
  PlannerJob(const PlannerJob&) = delete;
  PlannerJob& operator=(const PlannerJob&) = delete;
  ~PlannerJob();

  /// Starts planning a copy of `scene`; a running job is cancelled and joined first.
  void start(const Scene& scene, const RegraspSettings& settings);
  /// Asks the worker to stop; it does within one planner step.
  void cancel();
  /// Waits for the worker to end.
  void join();

  bool running() const { return running_.load(); }
  PlannerProgress progress() const;
  /// The result once the worker is done (once: later calls give nothing).
  std::optional<PlannerResult> take();
  /// Seconds from cancel() to the worker's end, once it ended after a cancel.
  std::optional<double> cancelLatency() const;

 private:
  void run(Scene scene, RegraspSettings settings);

  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;
  PlannerProgress progress_;
  std::optional<PlannerResult> result_;
  std::chrono::steady_clock::time_point cancelledAt_;
  std::optional<double> cancelLatency_;
};

}  // namespace pivot::app
