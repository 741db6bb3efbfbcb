// Time to first action on the small MovingAI maps (N = 10 % of the free cells, random-1), warm
// and in one process: fhhf's reset + first step against lacam's whole first solution, each
// built through the registry with its defaults and run in a two-thread arena as the CLI's
// `--threads 2` runs it. On these instances both planners finish in well under 2 ms, so what
// the ratio measures is fixed per-run cost: allocation, table set-up, dispatch.
//
//   mapfbench_bench --benchmark_filter=SmallMaps
// Arguments: map (index into kMaps), planner (see `which`), threads, fresh (see `fresh`).
#include <tbb/task_arena.h>

#include "bench/bench_instances.hpp"
#include "mapfbench/online_planner.hpp"
#include "mapfbench/registry.hpp"

namespace mapfbench::bench {
namespace {

constexpr const char* kMaps[] = {"empty-8-8",      "empty-16-16",  "empty-32-32",
                                 "room-32-32-4",   "maze-32-32-4", "random-32-32-20",
                                 "random-32-32-10"};
constexpr int kAgents[] = {6, 25, 102, 68, 79, 81, 92};  // 10 % of the free cells

void BM_SmallMapsFirstAction(benchmark::State& state) {
  const int m = int(state.range(0));
  // 0: fhhf at its defaults, 1: fhhf with ramp_horizon=0 (every step plans H steps, as the
  // paper), 2: lacam.
  const int which = int(state.range(1));
  const bool fhhf = which < 2;
  auto inst = bench_instance(kMaps[m], kAgents[m]);
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  const int threads = int(state.range(2));
  tbb::task_arena arena(threads);
  // fresh 0: one planner object, reset for every iteration (what a simulator driving step()
  // sees); 1: a new object every iteration, as every run of the CLI and of a sweep gets, its
  // construction (parameter parsing, outside a run's clock too) not timed.
  const bool fresh = state.range(3) != 0;
  Params p;
  if (which == 1) p.set("ramp_horizon", "0");
  auto make = [&] {
    Params q = p;
    return Registry<Planner>::instance().create(fhhf ? "fhhf" : "lacam", q, Context{0, threads});
  };
  std::unique_ptr<Planner> planner = make();
  for (auto _ : state) {
    if (fresh) planner = make();
    // TNBE as a run measures it: the observer's first action inside solve() (an online
    // planner's solve() is reset + step 0, its clock started as the harness starts it; fhhf is
    // stopped after that step).
    Observer obs;
    Budget budget = Budget::seconds(60);
    if (fhhf) budget.with_max_steps(1);
    arena.execute([&] {
      obs.restart();
      benchmark::DoNotOptimize(planner->solve(*inst, budget, obs));
    });
    if (!obs.first_action_ms()) return state.SkipWithError("no first action");
    state.SetIterationTime(*obs.first_action_ms() / 1000.0);
  }
  const char* names[] = {" fhhf", " fhhf ramp_horizon=0", " lacam"};
  state.SetLabel(std::string(kMaps[m]) + names[which] + (fresh ? ", new object" : ""));
}
BENCHMARK(BM_SmallMapsFirstAction)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0, 1, 2}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime();

}  // namespace
}  // namespace mapfbench::bench
