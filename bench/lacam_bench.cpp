// LaCAM expansions at warehouse-20-40-10-2-2 with 900 agents, distance tables prebuilt: the
// search runs under a node cap of 50 expansions; the reported time is per expansion (one
// low-level node, the PIBT run(s), the explored-table lookup and the new node).
#include <tbb/task_arena.h>

#include "baselines/lacam/lacam_search.hpp"
#include "bench/bench_instances.hpp"

namespace mapfbench::bench {
namespace {

void BM_LacamExpansion(benchmark::State& state) {
  auto inst = bench_instance("warehouse-20-40-10-2-2", 900);
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  auto dist = std::make_shared<DistanceTable>(*inst->grid, inst->goals);
  dist->complete_all();
  baselines::LacamOptions opt;  // the `lacam` defaults
  opt.swap = state.range(0) != 0;
  opt.pibt_runs = int(state.range(1));
  constexpr int kExpansions = 50;
  for (auto _ : state) {
    baselines::LacamSearch search(*inst, opt, 0, dist);
    Observer obs;
    Budget budget = Budget::unlimited();
    budget.with_max_nodes(kExpansions);
    benchmark::DoNotOptimize(search.run(budget, obs));
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kExpansions);
  state.counters["us_per_expansion"] =
      benchmark::Counter(double(state.iterations()) * kExpansions,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["swap"] = double(state.range(0));
  state.counters["pibt_runs"] = double(state.range(1));
}
BENCHMARK(BM_LacamExpansion)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({1, 10})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace mapfbench::bench

namespace mapfbench::bench {
namespace {

// The whole first solution of vanilla LaCAM (tables included), in a one-thread arena so that
// CPU time counts all the work: on a loaded machine it is the figure closest to a quiet run.
void BM_LacamFirstSolution(benchmark::State& state) {
  const char* map = state.range(0) == 0 ? "warehouse-20-40-10-2-2" : "random-64-64-10";
  auto inst = bench_instance(map, int(state.range(1)));
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  tbb::task_arena arena(1);
  for (auto _ : state) {
    arena.execute([&] {
      baselines::LacamSearch search(*inst, baselines::LacamOptions{}, 0);
      Observer obs;
      benchmark::DoNotOptimize(search.run(Budget::seconds(60), obs));
    });
  }
  state.SetLabel(map);
}
BENCHMARK(BM_LacamFirstSolution)
    ->Args({0, 100})
    ->Args({0, 900})
    ->Args({1, 100})
    ->Args({1, 500})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mapfbench::bench
