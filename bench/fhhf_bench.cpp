// Micro-benchmarks of FHHF's stages at N = 900 on warehouse-20-40-10-2-2 (first scenario), so
// a regression in one stage shows up on its own: distance-oracle cold start, individual
// planning (cold and warm oracle), conflict detection, grouping, group resolution, and the
// whole first step (reset + step, what TNBE measures).
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <memory>
#include <numeric>
#include <optional>

#include "mapfbench/harness/run.hpp"
#include "mapfbench/online_planner.hpp"
#include "planners/fhhf/conflict_detector.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/grouper.hpp"
#include "planners/fhhf/individual_planner.hpp"

namespace mapfbench::fhhf {
namespace {

constexpr int kAgents = 900;
constexpr int kHorizon = 10;
constexpr int kThreads = 2;

// One loaded instance and the stage-1 state of its first timestep, shared by the benchmarks.
struct Fixture {
  std::optional<Instance> inst;
  std::optional<DistanceOracle> dist;
  std::vector<double> priority;
  PathTable paths;
  ConflictSet conflicts;
  std::vector<int> all, remaining;
  std::vector<std::pair<int, int>> pairs;

  static Fixture* get() {
    static Fixture f;
    return f.inst ? &f : nullptr;
  }
  StageContext context() {
    StageContext c;
    c.grid = inst->grid.get();
    c.goals = inst->goals;
    c.current = inst->starts;
    c.dist = &*dist;
    c.priority = priority;
    c.horizon = kHorizon;
    return c;
  }

 private:
  Fixture() {
    const std::string dir = bench_dir();
    if (dir.empty()) return;
    inst = Instance::load(dir + "/maps/warehouse-20-40-10-2-2.map",
                          dir + "/scen/warehouse-20-40-10-2-2-random-1.scen", kAgents);
    dist.emplace(*inst->grid, inst->goals);
    priority.assign(kAgents, 0.5);
    all.resize(kAgents);
    std::iota(all.begin(), all.end(), 0);
    paths.resize(kAgents, kHorizon);
    conflicts.flagged.assign(kAgents, 0);
    Params p;
    auto planner = Registry<IndividualPlanner>::instance().create("balanced_greedy", p, {});
    const StageContext ctx = context();
    for (int a = 0; a < kAgents; ++a) planner->plan(ctx, a, SpaceTimeObstacles{}, paths.row(a));
    auto detector = Registry<ConflictDetector>::instance().create("spatial_hash", p, {});
    detector->detect(ctx, all, paths, conflicts);
    for (int a : all)
      if (conflicts.flagged[size_t(a)]) remaining.push_back(a);
    pairs = conflicts.pairs;
  }
};

template <class F>
void in_arena(F&& f) {
  tbb::task_arena arena(kThreads);
  arena.execute(f);
}

void BM_FhhfFirstStep(benchmark::State& state) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  for (auto _ : state) {
    Params p;
    auto planner = Registry<Planner>::instance().create("fhhf", p, Context{0, kThreads});
    auto* online = dynamic_cast<OnlinePlanner*>(planner.get());
    in_arena([&] {
      online->reset(*f->inst);
      benchmark::DoNotOptimize(online->step(Budget::unlimited()).data());
    });
  }
}
BENCHMARK(BM_FhhfFirstStep)->Unit(benchmark::kMillisecond)->UseRealTime();

// Stage 1 from scratch: every agent's distance search starts here (the bulk of TNBE).
void BM_FhhfIndividualColdOracle(benchmark::State& state) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  Params p;
  auto planner = Registry<IndividualPlanner>::instance().create("balanced_greedy", p, {});
  PathTable paths;
  paths.resize(kAgents, kHorizon);
  for (auto _ : state) {
    DistanceOracle dist(*f->inst->grid, f->inst->goals);
    StageContext ctx = f->context();
    ctx.dist = &dist;
    in_arena([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, kAgents, 8), [&](const auto& r) {
        for (int a = r.begin(); a < r.end(); ++a)
          planner->plan(ctx, a, SpaceTimeObstacles{}, paths.row(a));
      });
    });
  }
}
BENCHMARK(BM_FhhfIndividualColdOracle)->Unit(benchmark::kMillisecond)->UseRealTime();

// Stage 1 with distances already known around the paths (a steady-state step without reuse).
void BM_FhhfIndividualWarm(benchmark::State& state) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  Params p;
  auto planner = Registry<IndividualPlanner>::instance().create("balanced_greedy", p, {});
  PathTable paths;
  paths.resize(kAgents, kHorizon);
  const StageContext ctx = f->context();
  for (auto _ : state)
    in_arena([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, kAgents, 8), [&](const auto& r) {
        for (int a = r.begin(); a < r.end(); ++a)
          planner->plan(ctx, a, SpaceTimeObstacles{}, paths.row(a));
      });
    });
}
BENCHMARK(BM_FhhfIndividualWarm)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_FhhfDetect(benchmark::State& state) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  Params p;
  auto detector = Registry<ConflictDetector>::instance().create("spatial_hash", p, {});
  ConflictSet out;
  out.flagged.assign(kAgents, 0);
  const StageContext ctx = f->context();
  for (auto _ : state) {
    detector->detect(ctx, f->all, f->paths, out);
    benchmark::DoNotOptimize(out.pairs.data());
  }
  state.counters["conflicting"] = double(f->remaining.size());
}
BENCHMARK(BM_FhhfDetect)->Unit(benchmark::kMicrosecond);

void BM_FhhfGroup(benchmark::State& state, const char* name) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  Params p;
  auto grouper = Registry<Grouper>::instance().create(name, p, {});
  GroupList groups;
  const StageContext ctx = f->context();
  for (auto _ : state) {
    grouper->group(ctx, f->remaining, f->pairs, groups);
    benchmark::DoNotOptimize(groups.size());
  }
  state.counters["groups"] = groups.size();
}
BENCHMARK_CAPTURE(BM_FhhfGroup, reachability, "reachability")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FhhfGroup, conflict_components, "conflict_components")
    ->Unit(benchmark::kMicrosecond);

// Stage 4: every group of the first step, committed agents as obstacles, sequentially.
void BM_FhhfResolve(benchmark::State& state, const char* name) {
  Fixture* f = Fixture::get();
  if (!f) return state.SkipWithError("benchmark data not found");
  Params p;
  auto grouper = Registry<Grouper>::instance().create("reachability", p, {});
  auto resolver = Registry<ConflictResolver>::instance().create(name, p, {});
  GroupList groups;
  const StageContext ctx = f->context();
  grouper->group(ctx, f->remaining, f->pairs, groups);
  kernels::HorizonReservationTable committed;
  committed.reset(kHorizon, kAgents);
  for (int a : f->all)
    if (!f->conflicts.flagged[size_t(a)]) committed.add(a, f->paths.row(a));
  PathTable paths = f->paths;
  int solved = 0;
  for (auto _ : state) {
    solved = 0;
    for (int g = 0; g < groups.size(); ++g)
      solved += resolver->resolve(ctx, groups.group(g), committed, paths) ? 1 : 0;
  }
  state.counters["groups"] = groups.size();
  state.counters["solved"] = solved;
}
BENCHMARK_CAPTURE(BM_FhhfResolve, pibt, "pibt")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FhhfResolve, prioritized, "prioritized")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mapfbench::fhhf
