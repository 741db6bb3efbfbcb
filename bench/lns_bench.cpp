// LaCAM*'s LNS refiner on long paths: one pass of a fixed number of subsets over LaCAM's first
// solution (maze-128-128-10 N = 1000, warehouse-20-40-10-2-2 N = 900), and lacam_star under a
// node cap. Each reports the resulting SOC as a counter, so a change meant to be exact can be
// checked to leave it unchanged while the time drops.
#include <tbb/task_arena.h>

#include <string>

#include "baselines/lacam/lacam_search.hpp"
#include "baselines/lacam/lns_refiner.hpp"
#include "bench/bench_instances.hpp"
#include "mapfbench/metrics.hpp"

namespace mapfbench::bench {
namespace {

const char* lns_map(int64_t i) {
  return i == 0 ? "maze-128-128-10" : i == 1 ? "warehouse-20-40-10-2-2" : "random-32-32-10";
}

std::shared_ptr<const Instance> scen_instance(const std::string& map, int scen, int agents) {
  const std::string dir = bench_dir();
  if (dir.empty()) return nullptr;
  return std::make_shared<const Instance>(
      Instance::load(dir + "/maps/" + map + ".map",
                     dir + "/scen/" + map + "-random-" + std::to_string(scen) + ".scen", agents));
}

// Args: map (0 maze, 1 warehouse), N, subsets per pass, the largest subset.
void BM_LnsPass(benchmark::State& state) {
  const char* map = lns_map(state.range(0));
  auto inst = bench_instance(map, int(state.range(1)));
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  auto dist = std::make_shared<DistanceTable>(*inst->grid, inst->goals);
  dist->complete_all();
  baselines::LacamSearch search(*inst, baselines::LacamOptions{}, 0, dist);
  Observer obs;
  const PlanResult first = search.run(Budget::seconds(60), obs);
  if (first.status != Status::solved) return state.SkipWithError("LaCAM found no solution");
  const std::vector<Path> paths = baselines::LnsRefiner::to_paths(*inst, first.solution);
  baselines::LnsRefiner lns(*inst, *dist);
  int64_t soc = 0;
  uint64_t seed = 0;
  for (auto _ : state) {
    soc = 0;
    for (seed = 1; seed <= 3; ++seed)
      soc += lns.refine(paths, seed, state.range(2), int(state.range(3)), Budget::unlimited()).soc;
  }
  state.SetLabel(std::string(map) + " soc=" + std::to_string(soc));
  state.counters["expansions"] = double(lns.expansions());
  state.counters["us_per_expansion"] = benchmark::Counter(
      double(lns.expansions()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LnsPass)
    ->Args({0, 1000, 8, 8})
    ->Args({0, 1000, 4, 30})
    ->Args({1, 900, 8, 8})
    ->Args({1, 900, 8, 30})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// lacam_star's options under a node cap, one thread. Args: map, N, scenario, node cap.
void BM_LacamStarNodes(benchmark::State& state) {
  const char* map = lns_map(state.range(0));
  auto inst = scen_instance(map, int(state.range(2)), int(state.range(1)));
  if (!inst) return state.SkipWithError("no benchmark data (set MAPF_BENCH_DIR)");
  baselines::LacamOptions opt;
  opt.anytime = true;
  opt.scatter = true;
  opt.pibt_runs = 10;
  opt.random_insert_prob = 0.01;
  opt.refine = true;
  opt.priority_divisor = 10000;
  tbb::task_arena arena(1);
  int64_t soc = -1;
  for (auto _ : state) {
    arena.execute([&] {
      baselines::LacamSearch search(*inst, opt, 0);
      Observer obs;
      const PlanResult r = search.run(Budget::seconds(600).with_max_nodes(state.range(3)), obs);
      soc = r.status == Status::solved ? sum_of_costs(*inst, r.solution) : -1;
    });
  }
  state.SetLabel(std::string(map) + " soc=" + std::to_string(soc));
}
BENCHMARK(BM_LacamStarNodes)
    ->Args({0, 1000, 1, 600})
    ->Args({0, 1000, 2, 600})
    ->Args({0, 1000, 3, 600})
    ->Args({2, 300, 1, 20000})
    ->Args({2, 300, 2, 20000})
    ->Args({2, 300, 3, 20000})
    ->Args({1, 900, 1, 5000})
    ->Args({1, 900, 2, 5000})
    ->Args({1, 900, 3, 5000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace mapfbench::bench
