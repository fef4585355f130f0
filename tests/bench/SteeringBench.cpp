// Steering query costs: ours against OMPL's Reeds-Shepp distance on the same random pose pairs.
// Each benchmark reports ns_per_query; SpeedRatio times both on the same pairs, interleaved, and
// reports ompl_over_ours.

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <chrono>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "steering/Dubins.h"
#include "steering/ReedsShepp.h"

namespace {

namespace ob = ompl::base;
using pivot::Pose2;
constexpr double kRho = 0.5;
constexpr std::size_t kPairs = 4096;
constexpr std::uint64_t kSeed = 20240601;

struct Pairs {
  std::vector<Pose2> a, b;
};

/// The same 4096 pairs for every benchmark: positions in [-5, 5]^2 m, yaws in [-pi, pi].
const Pairs& pairs() {
  static const Pairs p = [] {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> pos(-5.0, 5.0), yaw(-std::numbers::pi, std::numbers::pi);
    Pairs out;
    for (std::size_t i = 0; i < kPairs; ++i) {
      out.a.push_back({pos(rng), pos(rng), yaw(rng)});
      out.b.push_back({pos(rng), pos(rng), yaw(rng)});
    }
    return out;
  }();
  return p;
}

/// The pairs as OMPL states of `space`, freed with it.
class OmplStates {
 public:
  explicit OmplStates(const ob::StateSpace& space) : space_(space) {
    const Pairs& p = pairs();
    for (std::size_t i = 0; i < kPairs; ++i) {
      a_.push_back(make(p.a[i]));
      b_.push_back(make(p.b[i]));
    }
  }
  ~OmplStates() {
    for (ob::State* s : a_) space_.freeState(s);
    for (ob::State* s : b_) space_.freeState(s);
  }
  OmplStates(const OmplStates&) = delete;
  OmplStates& operator=(const OmplStates&) = delete;
  const ob::State* a(std::size_t i) const { return a_[i]; }
  const ob::State* b(std::size_t i) const { return b_[i]; }

 private:
  ob::State* make(const Pose2& pose) const {
    ob::State* s = space_.allocState();
    auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    se2->setXY(pose.x, pose.y);
    se2->setYaw(pose.yaw);
    return s;
  }
  const ob::StateSpace& space_;
  std::vector<ob::State*> a_, b_;
};

/// Runs `query(i)` over all pairs per iteration and reports ns_per_query.
template <class Query>
void runOverPairs(benchmark::State& state, Query query) {
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPairs; ++i) benchmark::DoNotOptimize(query(i));
  }
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  const double queries = static_cast<double>(state.iterations()) * kPairs;
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
  state.counters["ns_per_query"] = ns / queries;
}

void BM_ReedsSheppDistance(benchmark::State& state) {
  const pivot::ReedsSheppSteering rs(kRho);
  const Pairs& p = pairs();
  runOverPairs(state, [&](std::size_t i) { return rs.distance(p.a[i], p.b[i]); });
}

void BM_OmplReedsSheppDistance(benchmark::State& state) {
  const ob::ReedsSheppStateSpace space(kRho);
  const OmplStates states(space);
  runOverPairs(state, [&](std::size_t i) { return space.distance(states.a(i), states.b(i)); });
}

void BM_ReedsSheppPath(benchmark::State& state) {
  const pivot::ReedsSheppSteering rs(kRho);
  const Pairs& p = pairs();
  runOverPairs(state, [&](std::size_t i) { return rs.path(p.a[i], p.b[i]).length(); });
}

void BM_DubinsDistance(benchmark::State& state) {
  const pivot::DubinsSteering dubins(kRho);
  const Pairs& p = pairs();
  runOverPairs(state, [&](std::size_t i) { return dubins.distance(p.a[i], p.b[i]); });
}

/// Both implementations timed alternately on the same pairs, so that machine noise hits both.
void BM_SpeedRatio(benchmark::State& state) {
  const pivot::ReedsSheppSteering rs(kRho);
  const ob::ReedsSheppStateSpace space(kRho);
  const OmplStates states(space);
  const Pairs& p = pairs();
  using Clock = std::chrono::steady_clock;
  double oursNs = 0.0, omplNs = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < kPairs; ++i) benchmark::DoNotOptimize(rs.distance(p.a[i], p.b[i]));
    const auto t1 = Clock::now();
    for (std::size_t i = 0; i < kPairs; ++i)
      benchmark::DoNotOptimize(space.distance(states.a(i), states.b(i)));
    const auto t2 = Clock::now();
    oursNs += std::chrono::duration<double, std::nano>(t1 - t0).count();
    omplNs += std::chrono::duration<double, std::nano>(t2 - t1).count();
  }
  const double queries = static_cast<double>(state.iterations()) * kPairs;
  state.counters["ours_ns"] = oursNs / queries;
  state.counters["ompl_ns"] = omplNs / queries;
  state.counters["ompl_over_ours"] = omplNs / oursNs;
}

BENCHMARK(BM_ReedsSheppDistance);
BENCHMARK(BM_OmplReedsSheppDistance);
BENCHMARK(BM_ReedsSheppPath);
BENCHMARK(BM_DubinsDistance);
BENCHMARK(BM_SpeedRatio);

}  // namespace

BENCHMARK_MAIN();
