#include "PlannerJob.h"

#include "optimize/PlanningRun.h"

namespace pivot::app {

PlannerJob::~PlannerJob() {
  cancel();
  join();
}

void PlannerJob::start(const Scene& scene, const RegraspSettings& settings) {
  cancel();
  join();
  cancel_ = false;
  running_ = true;
  {
    std::lock_guard lock(mutex_);
    progress_ = {};
    result_.reset();
    cancelLatency_.reset();
  }
  thread_ = std::thread(&PlannerJob::run, this, scene, settings);
}

void PlannerJob::cancel() {
  if (!running_ || cancel_) return;
  std::lock_guard lock(mutex_);
  cancelledAt_ = std::chrono::steady_clock::now();
  cancel_ = true;
}

void PlannerJob::join() {
  if (thread_.joinable()) thread_.join();
}

PlannerProgress PlannerJob::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::optional<PlannerResult> PlannerJob::take() {
  if (running_) return std::nullopt;
  join();
  std::lock_guard lock(mutex_);
  std::optional<PlannerResult> r = std::move(result_);
  result_.reset();
  return r;
}

std::optional<double> PlannerJob::cancelLatency() const {
  std::lock_guard lock(mutex_);
  return cancelLatency_;
}

void PlannerJob::run(Scene scene, RegraspSettings settings) {
  PlannerResult result;
  try {
    RegraspPlanner planner(scene, settings);
    PlanningRun run =
        runPlanning(planner, scene, settings, &cancel_, [this](const PlannerProgress& p) {
          std::lock_guard lock(mutex_);
          progress_ = p;
        });
    result.plan = std::move(run.plan);
    result.events = planner.trace().events();
    result.header = {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
                     scene.planner.turning_radius};
    std::lock_guard lock(mutex_);
    progress_ = planner.progress();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  std::lock_guard lock(mutex_);
  result.cancelled = cancel_;
  if (cancel_)
    cancelLatency_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelledAt_).count();
  result_ = std::move(result);
  running_ = false;
}

}  // namespace pivot::app
