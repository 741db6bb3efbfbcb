// Shared helpers of the FHHF tests: build fhhf with parameters, run it, validate.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mapfbench/online_planner.hpp"
#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "mapfbench/validator.hpp"
#include "tests/test_support.hpp"

namespace mapfbench::fhhf::testing {

using Sets = std::vector<std::pair<std::string, std::string>>;

// `name`: fhhf or another registered name of the same planner (fhhf_plus).
inline std::unique_ptr<OnlinePlanner> make_fhhf(const Sets& sets, uint64_t seed = 0,
                                                const std::string& name = "fhhf") {
  Params p;
  for (const auto& [k, v] : sets) p.set(k, v);
  Context ctx{seed, 1};
  auto planner = Registry<Planner>::instance().create(name, p, ctx);
  p.finish();
  auto* online = dynamic_cast<OnlinePlanner*>(planner.get());
  if (online == nullptr) throw Error(name + " is not an OnlinePlanner");
  planner.release();
  return std::unique_ptr<OnlinePlanner>(online);
}

struct Outcome {
  PlanResult result;
  std::optional<Violation> violation;
};

inline Outcome run_fhhf(const Instance& inst, const Sets& sets, uint64_t seed = 0,
                        Budget budget = Budget::seconds(60), const std::string& name = "fhhf") {
  auto planner = make_fhhf(sets, seed, name);
  Observer obs;
  Outcome out;
  out.result = planner->solve(inst, budget, obs);
  if (out.result.status == Status::solved) out.violation = validate(inst, out.result.solution);
  return out;
}

// A random instance on a generated map (always available, unlike the benchmark files): random
// obstacles, distinct starts and distinct goals drawn from the largest connected component.
// (The framework declares generators but does not define them yet, so the tests build their own.)
inline Instance random_instance(int w, int h, double obstacles, int agents, uint64_t seed) {
  SplitMix64 rng(counter_hash(seed, 0, 0, RngPurpose::generator));
  std::vector<std::string> rows(size_t(h), std::string(size_t(w), '.'));
  for (auto& r : rows)
    for (auto& c : r)
      if (rng.unit() < obstacles) c = '@';
  auto grid = mapfbench::testing::grid_from_rows(rows);
  std::vector<int32_t> cells;
  for (int32_t c = 0; c < grid->size(); ++c)
    if (grid->passable(c) && grid->component(c) == grid->largest_component()) cells.push_back(c);
  auto pick = [&](std::vector<int32_t> pool) {
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < agents; ++i) {
      const size_t j = size_t(i) + size_t(rng.below(uint64_t(pool.size() - size_t(i))));
      std::swap(pool[size_t(i)], pool[j]);
      out.emplace_back(grid->x(pool[size_t(i)]), grid->y(pool[size_t(i)]));
    }
    return out;
  };
  const auto starts = pick(cells);
  const auto goals = pick(cells);
  return mapfbench::testing::make_instance(grid, starts, goals);
}

}  // namespace mapfbench::fhhf::testing
