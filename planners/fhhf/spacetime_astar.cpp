// An alternative individual planner for FHHF: A* in space-time (cell, offset) H steps deep
// around the reservation table (as in Silver's windowed cooperative A*, AIIDE 2005). Cost: one
// per step except waiting on the goal; the leaf at offset H adds its exact goal distance, which
// is also the (consistent) heuristic.
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <vector>

#include "mapfbench/registry.hpp"
#include "mapfbench/rng.hpp"
#include "planners/fhhf/individual_planner.hpp"
#include "planners/fhhf/spacetime_hash.hpp"

namespace mapfbench::fhhf {
namespace {

class SpacetimeAstar final : public IndividualPlanner {
 public:
  SpacetimeAstar(Params& params, const Context& /*ctx*/)
      : max_expansions_(params.get<int>("max_expansions", 4000,
                                        "node cap per search; beyond it the search fails",
                                        at_least(1))) {}

  bool plan(const StageContext& ctx, int agent, const SpaceTimeObstacles& obstacles,
            std::span<int32_t> path) override {
    Scratch& s = scratch_.local();
    const int H = ctx.horizon;
    const int32_t goal = ctx.goals[size_t(agent)];
    s.nodes.clear();
    s.open.clear();
    s.seen.reset(H, 256);
    auto h = [&](int32_t c) { return ctx.dist->get(agent, c); };
    auto push = [&](int32_t cell, int k, int32_t g, int32_t parent) {
      const int32_t id = int32_t(s.nodes.size());
      s.nodes.push_back({cell, k, g, parent});
      const uint64_t tie = counter_hash(ctx.seed, uint64_t(agent), uint64_t(ctx.t + k),
                                        RngPurpose::tie_break, uint64_t(cell));
      s.open.push_back({g + h(cell), k, tie, id});
      std::push_heap(s.open.begin(), s.open.end(), Later{});
    };
    const int32_t start = ctx.current[size_t(agent)];
    push(start, 0, 0, -1);
    int expansions = 0;
    while (!s.open.empty() && expansions < max_expansions_) {
      std::pop_heap(s.open.begin(), s.open.end(), Later{});
      const Open o = s.open.back();
      s.open.pop_back();
      const Node n = s.nodes[size_t(o.node)];
      if (s.seen.insert(n.cell, n.k, 0) != SpaceTimeHash::kNone) continue;  // closed on pop
      if (n.k == H) {
        int32_t id = o.node;
        for (int k = H; k >= 0; --k) {
          path[size_t(k)] = s.nodes[size_t(id)].cell;
          id = s.nodes[size_t(id)].parent;
        }
        return true;
      }
      ++expansions;
      auto try_move = [&](int32_t to) {
        if (!obstacles.allowed(n.cell, to, n.k + 1)) return;
        if (s.seen.get(to, n.k + 1) != SpaceTimeHash::kNone) return;
        const int32_t step = (n.cell == goal && to == goal) ? 0 : 1;
        push(to, n.k + 1, n.g + step, o.node);
      };
      for (int32_t c : ctx.grid->neighbors(n.cell)) try_move(c);
      try_move(n.cell);
    }
    if (!obstacles.empty()) return false;
    // Only a node cap below H can get here; the contract says plain planning always succeeds.
    int32_t c = start;
    path[0] = c;
    for (int k = 1; k <= H; ++k) {
      int32_t best = c;
      for (int32_t n : ctx.grid->neighbors(c))
        if (h(n) < h(best)) best = n;
      path[size_t(k)] = c = best;
    }
    return true;
  }

 private:
  struct Node {
    int32_t cell;
    int k;
    int32_t g;
    int32_t parent;
  };
  struct Open {
    int32_t f;
    int k;
    uint64_t tie;
    int32_t node;
  };
  // Smallest f, then the deepest offset (commits to one of many equal paths), then the hash.
  struct Later {
    bool operator()(const Open& a, const Open& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.k != b.k) return a.k < b.k;
      return a.tie > b.tie;
    }
  };
  struct Scratch {
    std::vector<Node> nodes;
    std::vector<Open> open;
    SpaceTimeHash seen;
  };

  int max_expansions_;
  tbb::enumerable_thread_specific<Scratch> scratch_;
};

}  // namespace

MAPFBENCH_REGISTER(IndividualPlanner, SpacetimeAstar, "spacetime_astar",
                   "A* in space-time, H steps deep, around the reservation table")

}  // namespace mapfbench::fhhf
