// LaCAM / LaCAM* search (AAAI-23, IJCAI-23) with the Engineering LaCAM* options (AAMAS-24).
#include "baselines/lacam/lacam_search.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "mapfbench/error.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/parallel.hpp"
#include "mapfbench/rng.hpp"

namespace mapfbench::baselines {
namespace {

uint64_t hash_config(const Config& c) {
  uint64_t h = 0x84222325cbf29ce4ULL;
  for (int32_t v : c) h = (h ^ uint64_t(uint32_t(v))) * 0x100000001b3ULL + (h >> 29);
  return mix64(h);
}

// The windowed mode's space-time obstacles, as PibtKernel::step takes them: moves arriving at
// offset k.
struct WindowObstacles {
  const kernels::HorizonReservationTable* table;
  int k;
  bool allowed(int /*agent*/, int32_t from, int32_t to) const {
    return table == nullptr || table->move_allowed(from, to, k);
  }
  // True when the obstacles take `cell` at k + 1: an agent arriving there cannot wait there.
  bool taken_next(int32_t cell) const {
    return table != nullptr && k < table->horizon() &&
           table->occupant(cell, k + 1) != kernels::kNoAgent;
  }
};

}  // namespace

LacamSearch::LacamSearch(const Instance& instance, const LacamOptions& options, uint64_t seed,
                         std::shared_ptr<DistanceTable> dist)
    : instance_(&instance),
      opt_(options),
      seed_(seed),
      n_(instance.num_agents()),
      dist_ptr_(dist ? std::move(dist)
                     : std::make_shared<DistanceTable>(*instance.grid, instance.goals)),
      dist_(dist_ptr_.get()) {
  init_kernels();
}

LacamSearch::LacamSearch(const Instance& instance, const LacamOptions& options, uint64_t seed,
                         const LacamWindow& window)
    : instance_(&instance), opt_(options), seed_(seed), n_(instance.num_agents()), window_(window) {
  if (window_.dist == nullptr) throw Error("LacamSearch: the windowed mode needs distances");
  if (window_.depth < 1) throw Error("LacamSearch: the window depth must be at least 1");
  // Leaves are compared by window cost, so g is the sum of loss; the rest is offline-only.
  opt_.anytime = false;
  opt_.scatter = false;
  opt_.refine = false;
  init_kernels();
}

void LacamSearch::init_kernels() {
  if (int(window_.kernels.size()) >= opt_.pibt_runs) {
    kernels_ = window_.kernels.first(size_t(opt_.pibt_runs));
  } else {
    own_kernels_.reserve(size_t(opt_.pibt_runs));
    for (int k = 0; k < opt_.pibt_runs; ++k) own_kernels_.emplace_back(*instance_->grid);
    kernels_ = own_kernels_;
  }
  for (auto& k : kernels_) {
    k.set_preferences(nullptr);
    if (opt_.swap) {
      k.set_swap(instance_->goals);
    } else {
      k.set_swap({});
    }
  }
  candidates_.assign(size_t(opt_.pibt_runs), Config(static_cast<size_t>(n_)));
  if (windowed()) {
    window_orders_.resize(size_t(opt_.pibt_runs));
    window_orders_next_.resize(size_t(opt_.pibt_runs));
    window_trapped_.assign(size_t(opt_.pibt_runs), -1);
  }
  lnodes_.push_back({-1, -1, -1, 0});  // the shared root: no constraint
  rng_ = SplitMix64(counter_hash(seed_, 0, 0, RngPurpose::lacam, 3));
}

uint64_t LacamSearch::key(const Config& c, int depth) const {
  const uint64_t h = hash_config(c);
  return windowed() ? mix64(h ^ (uint64_t(uint32_t(depth)) * 0x9e3779b97f4a7c15ULL)) : h;
}

int LacamSearch::find(const Config& c, uint64_t hash, int depth) const {
  auto it = explored_.find(hash);
  if (it == explored_.end()) return -1;
  for (int k = it->second; k != -1; k = nodes_[size_t(k)].chain) {
    const HNode& node = nodes_[size_t(k)];
    if (node.config == c && (!windowed() || node.depth == depth)) return k;
  }
  return -1;
}

int64_t LacamSearch::edge_cost(const Config& a, const Config& b) const {
  return opt_.anytime || windowed() ? sum_of_loss(a, b) : 1;
}

int64_t LacamSearch::sum_of_loss(const Config& a, const Config& b) const {
  int64_t cost = 0;
  for (int i = 0; i < n_; ++i) {
    const int32_t g = instance_->goals[size_t(i)];
    cost += (a[size_t(i)] != g || b[size_t(i)] != g) ? 1 : 0;
  }
  return cost;
}

int64_t LacamSearch::heuristic(const Config& c) {
  if (!opt_.anytime && !windowed()) return 0;  // only these searches prune by f
  int64_t h = 0;
  for (int i = 0; i < n_; ++i) h += dist(i, c[size_t(i)]);
  return h;
}

int LacamSearch::create(Config&& c, int parent) {
  const int id = int(nodes_.size());
  nodes_.emplace_back();
  HNode& h = nodes_.back();
  h.depth = parent == -1 ? 0 : nodes_[size_t(parent)].depth + 1;
  h.hash = key(c, h.depth);
  h.config = std::move(c);
  h.parent = parent;
  h.h = heuristic(h.config);
  // PIBT's priority rule, each node one step on from its parent. The initial priorities are the
  // start distances divided as in the published planners (LaCAM2 by N, LaCAM3 by 10000), so
  // farther agents go first.
  if (parent == -1 && !window_.priority.empty()) {
    h.priority.resize(n_);
    for (int i = 0; i < n_; ++i) h.priority.set(i, float(window_.priority[size_t(i)]));
  } else if (parent == -1) {
    const float divisor = float(opt_.priority_divisor > 0 ? opt_.priority_divisor : n_);
    h.priority.resize(n_);
    for (int i = 0; i < n_; ++i) h.priority.set(i, float(dist(i, h.config[size_t(i)])) / divisor);
  } else {
    h.priority = nodes_[size_t(parent)].priority;
    for (int i = 0; i < n_; ++i) h.priority.advance(i, dist(i, h.config[size_t(i)]) == 0);
  }
  h.order.resize(static_cast<size_t>(n_));
  std::iota(h.order.begin(), h.order.end(), 0);
  h.priority.sort(h.order);  // ties by agent id
  h.ltree.push_back(0);
  if (parent != -1) {
    HNode& p = nodes_[size_t(parent)];
    h.g = p.g + edge_cost(p.config, h.config);
    // Known successors, for rewiring: LaCAM2 keeps parent -> child edges, LaCAM* both ways.
    p.neighbors.push_back(id);
    if (opt_.anytime) h.neighbors.push_back(parent);
  }
  h.f = h.g + h.h;
  auto [it, fresh] = explored_.emplace(h.hash, id);
  if (!fresh) {
    h.chain = it->second;
    it->second = id;
  }
  return id;
}

int LacamSearch::next_lnode(int hid) {
  HNode& h = nodes_[size_t(hid)];
  if (h.lhead == h.ltree.size()) return -1;
  const int l = h.ltree[h.lhead++];
  if (h.lhead > 64 && 2 * h.lhead > h.ltree.size()) {  // keep the queue compact
    h.ltree.erase(h.ltree.begin(), h.ltree.begin() + long(h.lhead));
    h.lhead = 0;
  }
  const LNode L = lnodes_[size_t(l)];
  if (L.depth < n_) {
    const int i = h.order[size_t(L.depth)];
    const int32_t here = h.config[size_t(i)];
    std::array<int32_t, 5> cells;
    int m = 0;
    // The windowed mode constrains only to moves the obstacles allow (arriving at depth + 1).
    const WindowObstacles obstacles{window_.obstacles, h.depth + 1};
    for (int32_t u : instance_->grid->neighbors(here))
      if (obstacles.allowed(i, here, u)) cells[size_t(m++)] = u;
    if (obstacles.allowed(i, here, here)) cells[size_t(m++)] = here;
    SplitMix64 rng(counter_hash(seed_, uint64_t(hid), uint64_t(l), RngPurpose::lacam, 1));
    std::shuffle(cells.begin(), cells.begin() + m, rng);
    for (int k = 0; k < m; ++k) {
      h.ltree.push_back(int32_t(lnodes_.size()));
      lnodes_.push_back({l, i, cells[size_t(k)], L.depth + 1});
    }
  }
  return l;
}

bool LacamSearch::generate(int hid, int l, Config& out) {
  const HNode& h = nodes_[size_t(hid)];
  Config& first = candidates_[0];
  std::fill(first.begin(), first.end(), kernels::PibtKernel::kUndecided);
  for (int k = l; lnodes_[size_t(k)].parent != -1; k = lnodes_[size_t(k)].parent)
    first[size_t(lnodes_[size_t(k)].who)] = lnodes_[size_t(k)].where;
  if (!kernels_[0].constraints_consistent(h.config, first)) return false;
  for (int k = 1; k < opt_.pibt_runs; ++k) candidates_[size_t(k)] = first;
  if (windowed()) window_constraints_ = first;

  std::vector<int64_t> score(size_t(opt_.pibt_runs), std::numeric_limits<int64_t>::max());
  const int t = int(iterations_ & 0x3fffffff);
  auto run = [&](int k) {
    // In the windowed mode PIBT ranks a cell the obstacles take next step as if it were farther
    // from the goal: PIBT looks one step ahead only, and a greedy step into a cell about to be
    // taken is how it traps itself; the cell stays usable when nothing better is free.
    const WindowObstacles obstacles{window_.obstacles, h.depth + 1};
    auto d = [&](int i, int32_t c) {
      const int32_t base = dist(i, c);
      return windowed() && obstacles.taken_next(c) ? base + kTakenPenalty : base;
    };
    Config& to = candidates_[size_t(k)];
    const uint64_t s = counter_hash(seed_, uint64_t(k), uint64_t(hid), RngPurpose::lacam, 2);
    bool stepped = false;
    if (!windowed()) {
      stepped = kernels_[size_t(k)].step(h.config, to, h.order, d, s, t);
    } else {
      // Obstacles make PIBT steps fail where the classic setting cannot; before leaving it to
      // the constraint tree, retry a few times with the agents it could not place moved first.
      std::vector<int>& order = window_orders_[size_t(k)];
      std::vector<int>& next_order = window_orders_next_[size_t(k)];
      order.assign(h.order.begin(), h.order.end());
      for (int attempt = 0; attempt <= kWindowRetries; ++attempt) {
        if (attempt > 0) {
          next_order.clear();
          for (int i : order)
            if (to[size_t(i)] == kernels::PibtKernel::kUndecided) next_order.push_back(i);
          for (int i : order)
            if (to[size_t(i)] != kernels::PibtKernel::kUndecided) next_order.push_back(i);
          std::swap(order, next_order);
          to = window_constraints_;
        }
        stepped = kernels_[size_t(k)].step(h.config, to, order, d, s, t, obstacles);
        if (stepped) break;
      }
      if (!stepped) {  // the agent it could not place: see give_up
        window_trapped_[size_t(k)] = -1;
        for (int i : order)
          if (to[size_t(i)] == kernels::PibtKernel::kUndecided) {
            window_trapped_[size_t(k)] = i;
            break;
          }
      }
    }
    if (!stepped) return;
    // One run needs no score; several compare edge cost + heuristic, as the published planner.
    if (opt_.pibt_runs == 1) {
      score[size_t(k)] = 0;
      return;
    }
    int64_t sc = sum_of_loss(h.config, to);
    for (int i = 0; i < n_; ++i) sc += dist(i, to[size_t(i)]);
    score[size_t(k)] = sc;
  };
  if (opt_.pibt_runs == 1) {
    run(0);
  } else {
    parallel_for(0, opt_.pibt_runs, run);
  }
  int best = -1;
  for (int k = 0; k < opt_.pibt_runs; ++k) {
    if (score[size_t(k)] == std::numeric_limits<int64_t>::max()) {
      ++pibt_failures_;
      continue;
    }
    ++generated_;
    if (best == -1 || score[size_t(k)] < score[size_t(best)]) best = k;
  }
  if (best == -1) {
    if (windowed()) nodes_[size_t(hid)].trapped = window_trapped_[0];
    return false;
  }
  out = candidates_[size_t(best)];
  return true;
}

void LacamSearch::rewrite(int from, int to) {
  ++rewires_;
  HNode& a = nodes_[size_t(from)];
  if (std::find(a.neighbors.begin(), a.neighbors.end(), to) == a.neighbors.end())
    a.neighbors.push_back(to);
  // Dijkstra-style propagation of the cheaper g (unit-cost queue order suffices: LaCAM*).
  std::deque<int> queue{from};
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop_front();
    const HNode& hu = nodes_[size_t(u)];
    for (int v : hu.neighbors) {
      HNode& hv = nodes_[size_t(v)];
      const int64_t g = hu.g + edge_cost(hu.config, hv.config);
      if (g < hv.g) {
        hv.g = g;
        hv.f = g + hv.h;
        hv.parent = u;
        queue.push_back(v);
        if (goal_ != -1 && hv.f < nodes_[size_t(goal_)].f) open_.push_front(v);
      }
    }
  }
}

PlanResult LacamSearch::window_result(bool capped) const {
  PlanResult result;
  result.stats["iterations"] = iterations_;
  result.stats["hnodes"] = int64_t(nodes_.size());
  result.stats["pibt_failures"] = pibt_failures_;
  if (goal_ != -1) {
    const HNode& leaf = nodes_[size_t(goal_)];
    result.status = Status::solved;
    result.stats["window_cost"] = leaf.f;
    result.stats["window_bound"] = window_bound_;
    result.solution = backtrack(goal_);
  } else if (open_.empty() && init_ != -1) {
    // Not a proof of infeasibility: dead-end nodes are given up before they are exhausted.
    result.status = Status::failed;
    result.message = "search ended without a " + std::to_string(window_.depth) + "-step plan";
  } else {
    result.status = capped ? Status::failed : Status::timeout;
    result.message = "budget ended before a " + std::to_string(window_.depth) + "-step plan";
  }
  return result;
}

void LacamSearch::give_up(int hid, bool at_front) {
  if (at_front) open_.pop_front();
  const HNode& h = nodes_[size_t(hid)];
  if (h.parent == -1) return;
  HNode& p = nodes_[size_t(h.parent)];
  ++p.failures;
  const int x = h.trapped;
  if (x == -1 || x == p.rescued) return;
  // The parent tries the trapped agent's other moves first, ahead of its queued constraints.
  p.rescued = x;
  p.trapped = x;
  const int32_t here = p.config[size_t(x)];
  const WindowObstacles obstacles{window_.obstacles, p.depth + 1};
  std::array<int32_t, 5> cells;
  int m = 0;
  for (int32_t u : instance_->grid->neighbors(here)) cells[size_t(m++)] = u;
  cells[size_t(m++)] = here;
  std::vector<int32_t> fresh;
  for (int k = 0; k < m; ++k) {
    const int32_t c = cells[size_t(k)];
    if (c == h.config[size_t(x)] || !obstacles.allowed(x, here, c)) continue;
    fresh.push_back(int32_t(lnodes_.size()));
    lnodes_.push_back({0, x, c, 1});
  }
  p.ltree.insert(p.ltree.begin() + std::ptrdiff_t(p.lhead), fresh.begin(), fresh.end());
}

Solution LacamSearch::backtrack(int h) const {
  Solution sol;
  for (int k = h; k != -1; k = nodes_[size_t(k)].parent) sol.push_back(nodes_[size_t(k)].config);
  std::reverse(sol.begin(), sol.end());
  return sol;
}

void LacamSearch::consider(Solution&& sol, Observer& obs) {
  const int64_t soc = sum_of_costs(*instance_, sol);
  if (best_soc_ != -1 && soc >= best_soc_) return;
  best_soc_ = soc;
  best_ = std::move(sol);
  obs.improved(soc);
}

void LacamSearch::check_goal_improved(Observer& obs) {
  if (goal_ == -1) return;
  const int64_t g = nodes_[size_t(goal_)].g;
  if (goal_g_reported_ != -1 && g >= goal_g_reported_) return;
  goal_g_reported_ = g;
  consider(backtrack(goal_), obs);
}

void LacamSearch::inject(const Solution& sol) {
  // Forcibly adds the refined solution's configurations to the search graph, so the search
  // rewires through them (and its incumbent g drops to the refined cost).
  int from = find(sol[0], key(sol[0], 0), 0);
  if (from == -1) return;
  for (size_t t = 1; t < sol.size(); ++t) {
    const uint64_t hash = key(sol[t], int(t));
    int to = find(sol[t], hash, int(t));
    if (to != -1) {
      rewrite(from, to);
    } else {
      to = create(Config(sol[t]), from);
      open_.push_front(to);
    }
    from = to;
  }
}

void LacamSearch::refine_round(const Budget& budget, Observer& obs) {
  const int64_t used = iterations_ + refine_iterations_;
  const int64_t allowance = budget.max_nodes() == std::numeric_limits<int64_t>::max()
                                ? std::numeric_limits<int64_t>::max()
                                : (budget.max_nodes() - used) / opt_.refiners;
  if (allowance <= 0) return;
  ++refine_rounds_;
  const std::vector<Path> base = LnsRefiner::to_paths(*instance_, best_);
  std::vector<LnsRefiner::Outcome> outcomes(size_t(opt_.refiners));
  parallel_for(0, opt_.refiners, [&](int r) {
    const uint64_t s =
        counter_hash(seed_, uint64_t(r), uint64_t(refine_rounds_), RngPurpose::refine);
    outcomes[size_t(r)] = refiners_[size_t(r)].refine(base, s, allowance, opt_.refine_max_subset,
                                                      budget, opt_.refine_max_expansions);
  });
  int best = 0;
  for (int r = 0; r < opt_.refiners; ++r) {
    refine_iterations_ += outcomes[size_t(r)].iterations;
    refine_accepted_ += outcomes[size_t(r)].accepted;
    if (outcomes[size_t(r)].soc < outcomes[size_t(best)].soc) best = r;
  }
  if (outcomes[size_t(best)].soc >= best_soc_) return;
  ++refine_improvements_;
  Solution sol = LnsRefiner::to_solution(outcomes[size_t(best)].paths);
  if (opt_.anytime) inject(sol);
  consider(std::move(sol), obs);
  // The injection may also have lowered the search's own goal g; keep both in step.
  if (goal_ != -1) goal_g_reported_ = std::min(goal_g_reported_, nodes_[size_t(goal_)].g);
}

bool LacamSearch::prepare(const Budget& budget, bool resumable) {
  if (init_ != -1) return true;
  // Every table is needed by the first PIBT step anyway: build them all in parallel, which also
  // makes them read-only, as the parallel PIBT runs and refiners require.
  if (!windowed()) dist_->complete_all([&] { return budget.expired(); });
  if (opt_.scatter && !scatter_ready_ && !budget.expired()) {
    // Half of what is left at most, as the published planner: the search needs the rest.
    Budget half = budget;
    if (budget.deadline()) half = budget.combined(Budget::milliseconds(budget.remaining_ms() / 2));
    if (!scatter_)
      scatter_ = std::make_unique<Scatter>(*instance_, *dist_, opt_.scatter_margin, seed_);
    if (scatter_->build_some(half, 16) || !resumable) {
      scatter_->finish();
      for (auto& k : kernels_) k.set_preferences(scatter_.get());
      scatter_ready_ = true;
    }
  }
  if (opt_.refine && opt_.anytime && refiners_.empty())
    for (int r = 0; r < opt_.refiners; ++r) refiners_.emplace_back(*instance_, *dist_);
  // Tables the deadline cut short would be filled lazily, one by one, by the first node.
  if (budget.expired() || (opt_.scatter && !scatter_ready_)) return false;
  init_ = create(Config(instance_->starts), -1);
  open_.push_back(init_);
  window_bound_ = nodes_[size_t(init_)].h;
  return true;
}

bool LacamSearch::search(const Budget& budget, Observer& obs, bool resumable) {
  capped_ = false;
  if (finished_ || !prepare(budget, resumable)) return !finished_;
  Config next(static_cast<size_t>(n_));
  while (!open_.empty()) {
    if (budget.expired()) break;
    if (out_of_nodes(budget)) {
      capped_ = true;
      break;
    }
    if (goal_ != -1 && !refiners_.empty() && ++since_refine_ > opt_.search_iters_per_refine) {
      since_refine_ = 0;
      refine_round(budget, obs);
      continue;
    }
    ++iterations_;
    int hid = open_.front();
    bool at_front = true;
    if (goal_ != -1 && opt_.random_insert_prob > 0 && rng_.unit() < opt_.random_insert_prob) {
      hid = open_[size_t(rng_.below(open_.size()))];
      at_front = false;
    }
    HNode* h = &nodes_[size_t(hid)];
    if (goal_ != -1 && h->f >= nodes_[size_t(goal_)].f) {  // cannot beat the incumbent
      if (at_front) open_.pop_front();
      continue;
    }
    if (windowed() && h->failures >= kWindowDeadEnd) {
      give_up(hid, at_front);
      continue;
    }
    if (windowed() && h->depth >= window_.depth) {  // a leaf, cheaper than the incumbent
      goal_ = hid;
      if (at_front) open_.pop_front();
      if (h->f <= window_bound_) {  // no leaf can be cheaper
        finished_ = true;
        break;
      }
      continue;
    }
    if (!windowed() && goal_ == -1 && h->config == instance_->goals) {
      goal_ = hid;
      check_goal_improved(obs);
      if (!opt_.anytime) {
        finished_ = true;
        break;
      }
      continue;
    }
    const int l = next_lnode(hid);
    if (l == -1) {
      if (windowed()) {
        give_up(hid, at_front);
      } else if (at_front) {
        open_.pop_front();
      }
      continue;
    }
    if (!generate(hid, l, next)) {
      if (windowed()) ++h->failures;
      continue;
    }
    const uint64_t hash = key(next, h->depth + 1);
    const int known = find(next, hash, h->depth + 1);
    if (known != -1) {
      // Also before the first solution and without `anytime` (as LaCAM2 always does): the
      // solution is traced back along the cheapest parents known, here the fewest steps.
      rewrite(hid, known);
      if (opt_.anytime) check_goal_improved(obs);
      open_.push_front(rng_.unit() < opt_.restart_prob ? init_ : known);
    } else {
      open_.push_front(create(Config(next), hid));
    }
  }
  if (open_.empty()) finished_ = true;  // exhausted
  if (!windowed()) check_goal_improved(obs);
  return !finished_;
}

bool LacamSearch::advance(const Budget& budget, Observer& obs) {
  return search(budget, obs, /*resumable=*/true);
}

PlanResult LacamSearch::run(const Budget& budget, Observer& obs) {
  PlanResult result;
  search(budget, obs, /*resumable=*/false);
  if (windowed()) return window_result(capped_);
  // One last look at what the search graph holds (rewiring may have improved the goal).
  check_goal_improved(obs);

  const bool exhausted = open_.empty() && init_ != -1;
  result.stats["iterations"] = iterations_;
  result.stats["hnodes"] = int64_t(nodes_.size());
  result.stats["lnodes"] = int64_t(lnodes_.size());
  result.stats["configs_generated"] = generated_;
  result.stats["pibt_failures"] = pibt_failures_;
  result.stats["rewires"] = rewires_;
  result.stats["refine_rounds"] = refine_rounds_;
  result.stats["refine_iterations"] = refine_iterations_;
  result.stats["refine_accepted"] = refine_accepted_;
  result.stats["refine_improvements"] = refine_improvements_;
  result.stats["search_exhausted"] = exhausted;
  if (scatter_) {
    result.stats["scatter_passes"] = scatter_->passes();
    result.stats["scatter_collisions_first_pass"] = scatter_->initial_collisions();
    result.stats["scatter_collisions"] = scatter_->final_collisions();
  }
  if (!best_.empty()) {
    result.status = Status::solved;
    result.stats["soc"] = best_soc_;
    result.solution = std::move(best_);
  } else if (exhausted) {
    result.status = Status::infeasible;
    result.message = "search space exhausted: no solution";
  } else if (capped_) {
    result.status = Status::failed;
    result.message = "node cap " + std::to_string(budget.max_nodes()) + " reached";
  } else {
    result.status = Status::timeout;
    result.message = "time limit reached after " + std::to_string(iterations_) + " iterations";
  }
  return result;
}

}  // namespace mapfbench::baselines
