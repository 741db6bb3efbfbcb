// The `greedy` task scheduler of lifelong MAPF: each free agent, in the order agents became
// free, takes the open task whose first errand is nearest (Manhattan distance; ties to the
// older task). With whole_task, the distance runs on through the task's errands, so the agent
// takes the task it can finish soonest, as the League of Robot Runners start kit's default
// scheduler does with exact distances.
//
// The open tasks are bucketed by their first errand on a coarse grid, and each agent searches
// the buckets ring by ring around itself until no farther bucket can hold a task as near: the
// same picks as comparing every task with every free agent, without its free x open cost (a
// thousand free agents and thousands of open tasks per step on large warehouses).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "mapfbench/registry.hpp"
#include "mapfbench/task_scheduler.hpp"

namespace mapfbench {
namespace {

class GreedyScheduler final : public TaskScheduler {
 public:
  GreedyScheduler(Params& params, const Context& /*ctx*/)
      : whole_task_(params.get<bool>(
            "whole_task", false,
            "measure to the task's last errand through all of them, not to its first")) {}

  void assign(const SchedulingState& state, std::vector<TaskAssignment>& out) override {
    const Grid& g = *state.grid;
    const size_t m = state.open_tasks.size();
    if (m == 0 || state.free_agents.empty()) return;
    index_tasks(g, state.open_tasks);
    size_t left = m;
    for (const int a : state.free_agents) {
      if (left == 0) break;
      const int32_t here = state.positions[size_t(a)];
      const int pick = nearest(g.x(here), g.y(here));
      take(pick);
      --left;
      out.push_back(TaskAssignment{a, pick});
    }
  }

 private:
  static int32_t manhattan(const Grid& g, int32_t a, int32_t b) {
    return std::abs(g.x(a) - g.x(b)) + std::abs(g.y(a) - g.y(b));
  }

  // Buckets of side_ x side_ cells, about one open task each; every task in its first errand's
  // bucket. A bucket's live tasks are members_[start_[b], start_[b] + live_[b]) in any order.
  void index_tasks(const Grid& g, std::span<const OpenTask> tasks) {
    const size_t m = tasks.size();
    const double area = double(g.width()) * double(g.height());
    side_ = std::max(4, int(std::ceil(std::sqrt(area / double(m)))));
    bw_ = (g.width() + side_ - 1) / side_;
    bh_ = (g.height() + side_ - 1) / side_;
    const size_t nb = size_t(bw_) * size_t(bh_);
    x_.resize(m);
    y_.resize(m);
    chain_.resize(m);
    bucket_.resize(m);
    slot_.resize(m);
    start_.assign(nb + 1, 0);
    live_.assign(nb, 0);
    for (size_t k = 0; k < m; ++k) {
      const auto errands = tasks[k].errands;
      x_[k] = g.x(errands[0]);
      y_[k] = g.y(errands[0]);
      int32_t chain = 0;
      if (whole_task_)
        for (size_t e = 1; e < errands.size(); ++e)
          chain += manhattan(g, errands[e - 1], errands[e]);
      chain_[k] = chain;
      bucket_[k] = int32_t((y_[k] / side_) * bw_ + x_[k] / side_);
      ++live_[size_t(bucket_[k])];
    }
    for (size_t b = 0; b < nb; ++b) start_[b + 1] = start_[b] + live_[b];
    members_.resize(m);
    std::fill(live_.begin(), live_.end(), 0);
    for (size_t k = 0; k < m; ++k) {
      const size_t b = size_t(bucket_[k]);
      slot_[k] = start_[b] + live_[b]++;
      members_[size_t(slot_[k])] = int32_t(k);
    }
  }

  // The untaken task with the least (distance, index) from (ax, ay). A bucket r rings away
  // (Chebyshev, in buckets) is at least (r - 1) x side_ + 1 cells away, and a task's distance
  // is at least its first errand's, so the search stops at the first ring beyond the best
  // distance (a ring at exactly the best distance may still hold an older task).
  int nearest(int ax, int ay) const {
    const int cx = ax / side_, cy = ay / side_;
    const int rings = std::max(bw_, bh_);
    int32_t best = std::numeric_limits<int32_t>::max();
    int pick = -1;
    auto scan = [&](int bx, int by) {
      const size_t b = size_t(by) * size_t(bw_) + size_t(bx);
      for (int32_t s = start_[b], e = start_[b] + live_[b]; s < e; ++s) {
        const int32_t k = members_[size_t(s)];
        const int32_t d =
            std::abs(x_[size_t(k)] - ax) + std::abs(y_[size_t(k)] - ay) + chain_[size_t(k)];
        if (d < best || (d == best && k < pick)) {
          best = d;
          pick = k;
        }
      }
    };
    for (int r = 0; r <= rings; ++r) {
      if (pick >= 0 && int64_t(r - 1) * side_ + 1 > best) break;
      const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
      for (int bx = std::max(0, x0); bx <= std::min(bw_ - 1, x1); ++bx) {
        if (y0 >= 0) scan(bx, y0);
        if (r > 0 && y1 < bh_) scan(bx, y1);
      }
      for (int by = std::max(0, y0 + 1); by <= std::min(bh_ - 1, y1 - 1); ++by) {
        if (x0 >= 0) scan(x0, by);
        if (r > 0 && x1 < bw_) scan(x1, by);
      }
    }
    return pick;
  }

  // Removes task k from its bucket (the bucket's last live task takes its slot).
  void take(int k) {
    const size_t b = size_t(bucket_[size_t(k)]);
    const int32_t last = start_[b] + --live_[b];
    const int32_t moved = members_[size_t(last)];
    members_[size_t(slot_[size_t(k)])] = moved;
    slot_[size_t(moved)] = slot_[size_t(k)];
  }

  bool whole_task_;
  int side_ = 4, bw_ = 0, bh_ = 0;
  // Per open task, reused between steps: first errand, errand chain, bucket, slot in members_.
  std::vector<int32_t> x_, y_, chain_, bucket_, slot_;
  std::vector<int32_t> start_, live_, members_;  // per bucket: first slot, live count; slots
};

}  // namespace

MAPFBENCH_REGISTER(TaskScheduler, GreedyScheduler, "greedy",
                   "each free agent takes the open task with the nearest first errand")

}  // namespace mapfbench
