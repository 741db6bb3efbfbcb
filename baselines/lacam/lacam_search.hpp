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
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <unordered_map>
#include <vector>

#include "baselines/lacam/lacam_options.hpp"
#include "baselines/lacam/lns_refiner.hpp"
#include "baselines/lacam/scatter.hpp"
#include "mapfbench/distance_table.hpp"
#include "mapfbench/kernels/pibt_kernel.hpp"
#include "mapfbench/kernels/pibt_priorities.hpp"
#include "mapfbench/planner.hpp"

namespace mapfbench::baselines {

class LacamSearch {
 public:
  // `dist` may be shared (benchmarks, or a caller that already built the tables); it is
  // completed on run() if it is not yet.
  LacamSearch(const Instance& instance, const LacamOptions& options, uint64_t seed,
              std::shared_ptr<DistanceTable> dist = nullptr);
  // Every node expansion and every refinement subset counts against budget.max_nodes(); under a
  // node cap the result is a pure function of the seed, whatever the thread count.
  PlanResult run(const Budget& budget, Observer& obs);

 private:
  struct LNode {
    int32_t parent;  // -1 for the root (no constraint)
    int32_t who;
    int32_t where;
    int32_t depth;
  };
  struct HNode {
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

  int find(const Config& c, uint64_t hash) const;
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
  DistanceTable& dist_;
  std::vector<kernels::PibtKernel> kernels_;  // one per parallel PIBT run
  std::vector<Config> candidates_;
  std::vector<LnsRefiner> refiners_;
  std::unique_ptr<Scatter> scatter_;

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
