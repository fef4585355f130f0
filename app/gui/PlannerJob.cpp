#include "PlannerJob.h"

#include "pipeline/PlanningRun.h"

namespace pivot::app {

PlannerJob::~PlannerJob() {
  cancel();
  join();
  for (std::thread& t : letGo_) t.join();
}

void PlannerJob::start(const Scene& scene, const RegraspSettings& settings) {
  cancel();
  join();
  dropped_.reset();
  cancelLatency_.reset();
  run_ = std::make_shared<Run>();
  thread_ = std::thread(&PlannerJob::work, run_, scene, settings);
}

void PlannerJob::cancel() {
  if (!run_) return;
  std::unique_lock lock(run_->mutex);
  if (run_->done || run_->cancel) return;
  const auto asked = std::chrono::steady_clock::now();
  run_->cancel = true;
  const bool stopped = run_->ended.wait_for(lock, kCancelWait, [&] { return run_->done; });
  cancelLatency_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  if (stopped) return;
  // Let it go: it ends by itself (it sees the cancel at its first step) into a state no one
  // reads any more.
  lock.unlock();
  letGo_.push_back(std::move(thread_));
  PlannerResult r;
  r.cancelled = true;
  r.letGo = true;
  dropped_ = std::move(r);
  run_.reset();
}

void PlannerJob::join() {
  if (thread_.joinable()) thread_.join();
}

bool PlannerJob::running() const {
  if (!run_) return false;
  std::lock_guard lock(run_->mutex);
  return !run_->done;
}

bool PlannerJob::pending() const {
  if (dropped_) return true;
  if (!run_) return false;
  std::lock_guard lock(run_->mutex);
  return !run_->done || run_->result.has_value();
}

PlannerProgress PlannerJob::progress() const {
  if (!run_) return {};
  std::lock_guard lock(run_->mutex);
  return run_->progress;
}

std::vector<TraceEvent> PlannerJob::takeLiveEvents() {
  if (!run_) return {};
  std::lock_guard lock(run_->mutex);
  std::vector<TraceEvent> out;
  out.swap(run_->live);
  return out;
}

std::optional<PlannerResult> PlannerJob::take() {
  if (dropped_) {
    std::optional<PlannerResult> r = std::move(dropped_);
    dropped_.reset();
    return r;
  }
  if (!run_ || running()) return std::nullopt;
  join();
  std::lock_guard lock(run_->mutex);
  std::optional<PlannerResult> r = std::move(run_->result);
  run_->result.reset();
  return r;
}

std::optional<double> PlannerJob::cancelLatency() const {
  return cancelLatency_;
}

void PlannerJob::work(std::shared_ptr<Run> run, Scene scene, RegraspSettings settings) {
  PlannerResult result;
  try {
    RegraspPlanner planner(scene, settings);
    std::size_t sent = 0;  // trace events handed to the UI so far
    PlanningRun planned = runPlanning(
        planner, scene, settings, &run->cancel, [&run, &planner, &sent](const PlannerProgress& p) {
          // Called on this thread between planner steps: the trace is not growing meanwhile.
          const std::vector<TraceEvent>& events = planner.trace().events();
          std::lock_guard lock(run->mutex);
          run->progress = p;
          sent = std::min(sent, events.size());  // (the search never takes events back)
          run->live.insert(run->live.end(), events.begin() + static_cast<std::ptrdiff_t>(sent),
                           events.end());
          sent = events.size();
        });
    result.plan = std::move(planned.plan);
    result.events = planner.trace().events();
    result.header = {scene.name, settings.seed, static_cast<int>(scene.grasps.size()),
                     scene.planner.turning_radius};
    std::lock_guard lock(run->mutex);
    run->progress = planner.progress();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  std::lock_guard lock(run->mutex);
  result.cancelled = run->cancel;
  run->result = std::move(result);
  run->done = true;
  run->ended.notify_all();
}

}  // namespace pivot::app
