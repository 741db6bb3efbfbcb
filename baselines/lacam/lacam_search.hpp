// The search shared by `lacam` and `lacam_star`:
//   Okumura, "LaCAM: Search-Based Algorithm for Quick Multi-Agent Pathfinding", AAAI-23
//     (depth-first search over configurations; each node lazily enumerates constraints through a
//     breadth-first low-level tree; successors come from one PIBT step obeying the constraints);
//   Okumura, "Improving LaCAM for Scalable Eventually Optimal Multi-Agent Pathfinding", IJCAI-23
//     (LaCAM*: g-values, rewiring of known configurations, pruning by the incumbent);
//   Okumura, "Engineering LaCAM*", AAMAS-24 (swap in PIBT, Monte-Carlo configuration generation,
//     random node insertion, LNS refinement), each a LacamOptions switch.
// The cost is the sum of loss (an agent pays for every step unless it stays on its goal), the
// objective of LaCAM*; the incumbent reported is the solution's true SOC.
//
// A second, windowed mode serves online planners (FHHF's `lacam` group resolver): the same
// search over configurations at most `depth` steps ahead, with space-time obstacles that every
// successor (its constraints and its PIBT step) respects; see LacamWindow.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "baselines/lacam/lacam_options.hpp"
#include "baselines/lacam/lns_refiner.hpp"
#include "baselines/lacam/scatter.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/distances.hpp"
#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/planner.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench::baselines {

// The windowed mode. Nodes are (configuration, depth) pairs: the obstacles depend on time, so
// one configuration at two depths is two nodes, and nodes at `depth` are leaves. Their window
// cost is g (the sum of loss over the window) plus the summed goal distance at `depth`; the
// search keeps the cheapest leaf as its incumbent, prunes nodes whose g + goal distances cannot
// beat it, and stops early when a leaf meets the lower bound (the start's summed distance: every
// agent at its best reachable cell toward its goal). The result is the leaf's path, depth + 1
// configurations, or failure when the budget ends (or the space is exhausted) without a leaf.
// Anytime (LaCAM*'s two-way rewiring), scatter and LNS refinement are off in this mode.
struct LacamWindow {
  int depth = 1;
  // Moves arriving at offsets 1..depth must respect it (nullptr: no obstacles). Not owned.
  const kernels::HorizonReservationTable* obstacles = nullptr;
  // Goal distances indexed by the instance's agents (required). Not owned.
  Distances* dist = nullptr;
  // The agents' PIBT priorities at the root (higher first; empty: LaCAM's own, the start
  // distances). An online caller passes its persistent priorities, which rise while an agent
  // waits: a search that starts each step from the distances alone lets the same agents yield
  // step after step, and the group can circle forever.
  std::span<const double> priority;
  // PIBT kernels to reuse across searches on one grid, at least pibt_runs (empty: the search
  // makes its own; a kernel holds two grid-sized arrays).
  std::span<kernels::PibtKernel> kernels;
};

class LacamSearch {
 public:
  // `dist` may be shared (benchmarks, or a caller that already built the tables); it is
  // completed on run() if it is not yet.
  LacamSearch(const Instance& instance, const LacamOptions& options, uint64_t seed,
              std::shared_ptr<DistanceTable> dist = nullptr);
  // The windowed mode (see LacamWindow).
  LacamSearch(const Instance& instance, const LacamOptions& options, uint64_t seed,
              const LacamWindow& window);
  // Every node expansion and every refinement subset counts against budget.max_nodes(); under a
  // node cap the result is a pure function of the seed, whatever the thread count.
  PlanResult run(const Budget& budget, Observer& obs);

  // The resumable form, for an online caller that spreads one search over several steps: each
  // call continues the search where the last one stopped (its open list, explored set, incumbent,
  // counters, and a scatter build cut short), until budget.max_nodes() counted over all calls so
  // far (nodes_used()), the budget's deadline, or the search's end. True while it can go on (not
  // exhausted, and not stopped at its first solution or its window's bound). The preparation too
  // (distance tables, scatter) continues from call to call; the search starts once it is done.
  // Given the same node caps call by call, the result does not depend on how the calls were cut
  // by time only where no deadline cut them.
  bool advance(const Budget& budget, Observer& obs);
  // The best solution found so far (empty before the first).
  const Solution& incumbent() const { return best_; }
  int64_t nodes_used() const { return iterations_ + refine_iterations_; }

 private:
  struct LNode {
    int32_t parent;  // -1 for the root (no constraint)
    int32_t who;
    int32_t where;
    int32_t depth;
  };
  struct HNode {
    int32_t depth = 0;  // steps from the root along the creating parent (windowed mode's time)
    // The windowed mode's dead-end bookkeeping (see give_up): failed generations and children
    // given up, the agent the last failure could not place, the agent already rescued here.
    int32_t failures = 0;
    int32_t trapped = -1;
    int32_t rescued = -1;
    Config config;
    int parent = -1;
    int64_t g = 0, h = 0, f = 0;
    kernels::BasicPibtPriorities<float> priority;
    std::vector<int32_t> order;      // agents by decreasing priority
    std::vector<int32_t> neighbors;  // known successors (LaCAM* rewiring)
    std::vector<int32_t> ltree;      // low-level queue of LNode ids; [lhead, size) open
    size_t lhead = 0;
    uint64_t hash = 0;
    int chain = -1;  // next node with the same hash bucket key
  };

  // The search, as run() and advance() share it; `resumable`: a scatter build the budget cut is
  // continued by the next call (run() uses what it has, as it always did).
  bool search(const Budget& budget, Observer& obs, bool resumable);
  bool prepare(const Budget& budget, bool resumable);
  bool windowed() const { return window_.dist != nullptr; }
  int32_t dist(int agent, int32_t cell) {
    return windowed() ? window_.dist->get(agent, cell) : dist_->get(agent, cell);
  }
  // The configuration's key: its hash, and in the windowed mode also its depth.
  uint64_t key(const Config& c, int depth) const;
  int find(const Config& c, uint64_t hash, int depth) const;
  void init_kernels();
  int create(Config&& c, int parent);
  // The search graph's edge cost: LaCAM*'s sum of loss when anytime; otherwise 1, LaCAM2's
  // default objective (none), under which g is a depth and h is 0.
  int64_t edge_cost(const Config& a, const Config& b) const;
  int64_t sum_of_loss(const Config& a, const Config& b) const;
  int64_t heuristic(const Config& c);
  // Pops the next low-level node of `h`, appending its children; -1 when exhausted.
  int next_lnode(int h);
  bool generate(int h, int l, Config& out);
  void rewrite(int from, int to);
  Solution backtrack(int h) const;
  PlanResult window_result(bool capped) const;
  // The windowed mode's dead ends (an obstacle traps an agent whatever the others do) would have
  // the constraint tree enumerate up to 5^N constraints. A node whose generations keep failing
  // is given up instead, and its parent first tries the trapped agent's other moves, so the
  // depth-first search backtracks to where the trap can still be avoided. (This gives up
  // LaCAM's completeness inside the window; the resolver's caller falls back when it fails.)
  void give_up(int hid, bool at_front);
  void check_goal_improved(Observer& obs);
  void consider(Solution&& sol, Observer& obs);
  void refine_round(const Budget& budget, Observer& obs);
  void inject(const Solution& sol);
  bool out_of_nodes(const Budget& budget) const {
    return budget.node_cap_reached(iterations_ + refine_iterations_);
  }

  const Instance* instance_;
  LacamOptions opt_;
  uint64_t seed_;
  int n_;
  std::shared_ptr<DistanceTable> dist_ptr_;
  DistanceTable* dist_ = nullptr;  // null in the windowed mode
  LacamWindow window_;
  int64_t window_bound_ = 0;  // the windowed mode's lower bound on a leaf's cost
  std::vector<kernels::PibtKernel> own_kernels_;
  std::span<kernels::PibtKernel> kernels_;  // one per parallel PIBT run (own or the window's)
  std::vector<Config> candidates_;
  // The windowed mode's retries of a failed PIBT step (see generate): its constraints, and one
  // pair of priority orders per PIBT run.
  static constexpr int kWindowRetries = 3;
  static constexpr int kTakenPenalty = 2;    // see generate
  static constexpr int kWindowDeadEnd = 16;  // failed generations before a node is given up
  Config window_constraints_;
  std::vector<std::vector<int>> window_orders_, window_orders_next_;
  std::vector<int> window_trapped_;
  std::vector<LnsRefiner> refiners_;
  std::unique_ptr<Scatter> scatter_;
  bool scatter_ready_ = false;  // scatter_'s paths steer the PIBT kernels

  // The search loop's state, kept between advance() calls.
  SplitMix64 rng_{0};
  int64_t since_refine_ = 0;
  bool capped_ = false;    // the last call stopped at the node cap
  bool finished_ = false;  // stopped at its first solution or the window's bound, or exhausted

  std::deque<HNode> nodes_;  // stable addresses; ids are indices
  std::vector<LNode> lnodes_;
  std::unordered_map<uint64_t, int> explored_;  // hash -> first node of its chain
  std::deque<int> open_;
  int init_ = -1;
  int goal_ = -1;
  int64_t goal_g_reported_ = -1;

  Solution best_;
  int64_t best_soc_ = -1;

  int64_t iterations_ = 0;
  int64_t generated_ = 0;
  int64_t pibt_failures_ = 0;
  int64_t rewires_ = 0;
  int64_t refine_rounds_ = 0;
  int64_t refine_iterations_ = 0;
  int64_t refine_accepted_ = 0;
  int64_t refine_improvements_ = 0;
};

}  // namespace mapfbench::baselines
