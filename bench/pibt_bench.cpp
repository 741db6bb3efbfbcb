// One PIBT step (PibtKernel::step) for 1000 agents on warehouse-20-40-10-2-2 once the distance
// tables exist (the target: well under 1 ms), without and with the swap operation.
#include <numeric>

#include "bench/bench_instances.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"

namespace mapfbench::bench {
namespace {

void BM_PibtStep(benchmark::State& state) {
  const int n = int(state.range(0));
  auto inst = bench_instance("warehouse-20-40-10-2-2", n);
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  DistanceTable dist(*inst->grid, inst->goals);
  dist.complete_all();
  kernels::PibtKernel kernel(*inst->grid);
  if (state.range(1)) kernel.set_swap(inst->goals);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  auto d = [&](int i, int32_t c) { return dist.get(i, c); };
  Config to(static_cast<size_t>(n));
  int t = 0;
  for (auto _ : state) {
    std::fill(to.begin(), to.end(), kernels::PibtKernel::kUndecided);
    benchmark::DoNotOptimize(kernel.step(inst->starts, to, order, d, 1, t++));
  }
  state.counters["agents"] = n;
  state.counters["swap"] = double(state.range(1));
}
BENCHMARK(BM_PibtStep)->Args({1000, 0})->Args({1000, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mapfbench::bench
