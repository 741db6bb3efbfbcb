// PIBT's priority rule (Okumura, Machida, Défago, Tamura, "Priority Inheritance with Backtracking
// for Iterative Multi-agent Path Finding", AIJ 2022), written once for every planner that orders
// agents by it: a priority grows by one for every step its agent spends away from its goal and
// drops back to its fractional part, a tie-breaker that persists, when the agent is on its goal.
// Agents that have waited longest win conflicts, so no agent is held back forever.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "mapfbench/rng.hpp"

namespace mapfbench::kernels {

// The rule for one agent and one step.
template <class Real>
Real next_pibt_priority(Real p, bool at_goal) {
  return at_goal ? p - std::floor(p) : p + Real(1);
}

// Sorts `order` (agent ids) by decreasing priority; agents of equal priority keep their order in
// `order` (so from 0, 1, 2, ... ties go to the lower id).
template <class Real>
void sort_by_priority(std::span<int> order, std::span<const Real> priority) {
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return priority[size_t(a)] > priority[size_t(b)]; });
}

// One priority per agent. `Real` is the caller's precision: double for PIBT and FHHF; LaCAM keeps
// one vector per search node and uses float, as the published planner does.
template <class Real>
class BasicPibtPriorities {
 public:
  // PIBT's start: every agent's priority is the hashed fraction in [0, 1) of (seed, agent).
  void reset(int agents, uint64_t seed) {
    values_.resize(size_t(agents));
    for (int i = 0; i < agents; ++i)
      values_[size_t(i)] =
          Real(hash_to_unit(counter_hash(seed, uint64_t(i), 0, RngPurpose::priority)));
  }
  // `agents` priorities of 0, for a caller that sets its own start values.
  void resize(int agents) { values_.assign(size_t(agents), Real(0)); }

  int size() const { return int(values_.size()); }
  Real operator[](int agent) const { return values_[size_t(agent)]; }
  void set(int agent, Real value) { values_[size_t(agent)] = value; }
  std::span<const Real> values() const { return values_; }

  // One step of the rule for one agent.
  void advance(int agent, bool at_goal) {
    Real& p = values_[size_t(agent)];
    p = next_pibt_priority(p, at_goal);
  }
  // One step for every agent: agent i is at cells[i], its goal is goals[i].
  void advance(std::span<const int32_t> cells, std::span<const int32_t> goals) {
    for (size_t i = 0; i < values_.size(); ++i) advance(int(i), cells[i] == goals[i]);
  }

  // Highest priority first; see sort_by_priority.
  void sort(std::span<int> order) const { sort_by_priority<Real>(order, values_); }

 private:
  std::vector<Real> values_;
};

using PibtPriorities = BasicPibtPriorities<double>;

}  // namespace mapfbench::kernels
