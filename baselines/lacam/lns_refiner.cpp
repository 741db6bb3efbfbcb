// LNS refinement of a complete solution (Engineering LaCAM*, AAMAS-24).
#include "baselines/lacam/lns_refiner.hpp"

#include <algorithm>
#include <numeric>
#include <span>

#include "mapfbench/rng.hpp"

namespace mapfbench::baselines {

std::vector<Path> LnsRefiner::to_paths(const Instance& instance, const Solution& solution) {
  const int n = instance.num_agents();
  std::vector<Path> paths(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int32_t g = instance.goals[size_t(i)];
    int T = int(solution.size()) - 1;
    while (T > 0 && solution[size_t(T - 1)][size_t(i)] == g) --T;
    Path& p = paths[size_t(i)];
    p.resize(size_t(T) + 1);
    for (int t = 0; t <= T; ++t) p[size_t(t)] = solution[size_t(t)][size_t(i)];
  }
  return paths;
}

Solution LnsRefiner::to_solution(const std::vector<Path>& paths) {
  size_t T = 0;
  for (const Path& p : paths) T = std::max(T, p.size() - 1);
  Solution sol(T + 1, Config(paths.size()));
  for (size_t i = 0; i < paths.size(); ++i)
    for (size_t t = 0; t <= T; ++t)
      sol[t][i] = kernels::PathReservationTable::position(paths[i], int(t));
  return sol;
}

LnsRefiner::Outcome LnsRefiner::refine(const std::vector<Path>& input, uint64_t seed,
                                       int64_t max_iterations, int max_subset, const Budget& budget,
                                       int64_t max_expansions) {
  const Instance& inst = *instance_;
  const int n = inst.num_agents();
  Outcome out;
  out.paths = input;
  std::vector<Path>& paths = out.paths;
  if (table_) {
    table_->reset(paths);
  } else {
    table_.emplace(*inst.grid, paths);
  }
  kernels::PathReservationTable& table = *table_;
  for (int i = 0; i < n; ++i) table.add(i);

  SplitMix64 rng(seed);
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  // Small subsets keep each re-plan cheap; large ones escape local optima. The published
  // refiner draws the size per pass, so consecutive passes mix both.
  const int k = std::max(
      1, std::min<int>(1 + int(rng.below(uint64_t(std::max(1, max_subset)))), std::max(1, n / 4)));
  std::vector<Path> fresh(static_cast<size_t>(k));
  const int64_t expansions_before = astar_.expansions();
  auto expansions_left = [&] { return max_expansions - (astar_.expansions() - expansions_before); };
  for (int base = 0; base + k <= n && out.iterations < max_iterations; base += k) {
    if (budget.expired() || expansions_left() <= 0) break;
    ++out.iterations;
    const std::span<const int> subset(order.data() + base, size_t(k));
    int64_t old_cost = 0;
    for (int i : subset) {
      old_cost += cost(paths[size_t(i)]);
      table.remove(i);
    }
    // The later agents of the subset need at least their distance: a tighter bound per agent.
    int64_t remaining_lb = 0;
    for (int i : subset) remaining_lb += dist_->get(i, inst.starts[size_t(i)]);
    int64_t new_cost = 0;
    int planned = 0;
    std::vector<Path>& kept = kept_;
    kept.resize(static_cast<size_t>(k));
    for (int s = 0; s < k; ++s) kept[size_t(s)] = std::move(paths[size_t(subset[size_t(s)])]);
    bool ok = true;
    for (int s = 0; s < k; ++s) {
      const int i = subset[size_t(s)];
      const int32_t lb_i = dist_->get(i, inst.starts[size_t(i)]);
      remaining_lb -= lb_i;
      const int64_t bound = old_cost - new_cost - remaining_lb;
      auto d = [&](int32_t c) { return dist_->get(i, c); };
      if (!astar_.plan_to_goal(*inst.grid, inst.starts[size_t(i)], inst.goals[size_t(i)], d, table,
                               int(std::min<int64_t>(bound, 1 << 30)), budget, fresh[size_t(s)],
                               expansions_left())) {
        ok = false;
        break;
      }
      new_cost += cost(fresh[size_t(s)]);
      paths[size_t(i)] = fresh[size_t(s)];
      table.add(i);
      ++planned;
    }
    if (ok && new_cost <= old_cost) {
      if (new_cost < old_cost) ++out.accepted;
      continue;
    }
    // Roll back: release what was planned, restore and re-reserve the old paths.
    for (int s = 0; s < planned; ++s) table.remove(subset[size_t(s)]);
    for (int s = 0; s < k; ++s) {
      const int i = subset[size_t(s)];
      paths[size_t(i)] = std::move(kept[size_t(s)]);
      table.add(i);
    }
  }
  for (const Path& p : paths) out.soc += cost(p);
  out.expansions = astar_.expansions() - expansions_before;
  return out;
}

}  // namespace mapfbench::baselines
