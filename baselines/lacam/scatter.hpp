// Space-utilisation paths ("scatter") of Okumura, "Engineering LaCAM*", AAMAS-24: before the
// search, every agent gets a spatial path that is at most `margin` longer than its shortest one
// and collides least with the others' (prioritised re-planning passes, repeated while the total
// collision count drops). PIBT then tries each agent's next cell on its path first, so agents
// spread over parallel corridors instead of all taking the same shortest one. This is what makes
// LaCAM3's first solutions near-optimal on dense warehouse instances.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "baselines/lacam/collision_counter.hpp"
#include "mapfbench/budget.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/kernels/pibt_preferences.hpp"
#include "mapfbench/rng.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::baselines {

class Scatter final : public kernels::PibtPreferences {
 public:
  // `dist` must hold complete tables (only read).
  Scatter(const Instance& instance, DistanceTable& dist, int margin, uint64_t seed);

  // Runs the passes until no pass reduces collisions, `max_passes`, or the budget ends.
  void build(const Budget& budget, int max_passes);
  // The same in pieces (an online caller spreading the work over several steps): each call
  // continues the passes where the last one stopped; true once they are done, false when the
  // budget cut them (call again). finish() then sets the paths PIBT follows from the best pass
  // (a first pass cut short: what it has). build() is one such call and finish().
  bool build_some(const Budget& budget, int max_passes);
  void finish();

  int32_t preferred(int agent, int32_t cell) const override;

  int64_t initial_collisions() const { return initial_collisions_; }
  int64_t final_collisions() const { return final_collisions_; }
  int passes() const { return passes_; }

 private:
  bool plan(int agent, const CollisionCounter& table, Path& out, const Budget& budget);

  const Instance* instance_;
  DistanceTable* dist_;
  int margin_;
  uint64_t seed_;
  std::vector<std::vector<std::pair<int32_t, int32_t>>> next_;  // per agent: sorted (cell, next)
  // A* scratch, reused across agents.
  std::vector<int32_t> parent_;
  std::vector<uint32_t> closed_stamp_;
  uint32_t stamp_ = 0;
  // The passes' state between build_some() calls.
  bool started_ = false;
  bool done_ = false;
  bool shuffled_ = false;  // this pass's order is drawn
  size_t next_agent_ = 0;  // position in order_ of the next agent to re-plan
  std::vector<Path> paths_;
  std::optional<CollisionCounter> table_;
  std::optional<SplitMix64> rng_;
  std::vector<int> order_;
  std::vector<Path> best_;
  int64_t best_collisions_ = -1;
  int64_t last_ = -1;
  Path fresh_;
  int64_t initial_collisions_ = -1;
  int64_t final_collisions_ = -1;
  int passes_ = 0;
};

}  // namespace mapfbench::baselines
