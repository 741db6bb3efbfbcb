// The paper's grouper (FHHF stage 3): conflicting agents whose H-step reachable regions overlap
// share a group, transitively. Two balls of radius H overlap iff the agents are at most 2H
// apart; a multi-source BFS to depth H labels each cell with its nearest source, and every edge
// between cells of two labels whose depths add up to at most 2H - 1 joins the two (this covers
// every overlapping pair: along a shortest path between them, consecutive labels are joined).
#include <algorithm>
#include <vector>

#include "mapfbench/registry.hpp"
#include "planners/fhhf/grouper.hpp"
#include "planners/fhhf/union_find.hpp"

namespace mapfbench::fhhf {
namespace {

class ReachabilityGrouper final : public Grouper {
 public:
  ReachabilityGrouper(Params& params, const Context& /*ctx*/)
      : radius_(params.get<int>("radius", -1,
                                "reachability radius in steps; -1 = the planner's horizon",
                                at_least(-1))) {}

  void group(const StageContext& ctx, std::span<const int> agents,
             std::span<const std::pair<int, int>> conflicts, GroupList& out) override {
    const int m = int(agents.size());
    const int R = radius_ >= 0 ? radius_ : ctx.horizon;
    const size_t cells = size_t(ctx.grid->size());
    if (label_.size() != cells) {
      label_.assign(cells, -1);
      depth_.assign(cells, 0);
      stamp_.assign(cells, 0);
    }
    if (++epoch_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      epoch_ = 1;
    }
    uf_.reset(m);
    queue_.clear();
    for (int i = 0; i < m; ++i) {
      const int32_t c = ctx.current[size_t(agents[size_t(i)])];
      stamp_[size_t(c)] = epoch_;
      label_[size_t(c)] = i;
      depth_[size_t(c)] = 0;
      queue_.push_back(c);
    }
    // Once every agent is in one set nothing can change the groups (one, members ascending):
    // the rest of the BFS is skipped (on the small dense maps the sets merge long before it
    // covers the map).
    for (size_t head = 0; head < queue_.size() && uf_.sets() > 1; ++head) {
      const int32_t u = queue_[head];
      const int lu = label_[size_t(u)];
      const int du = depth_[size_t(u)];
      for (int32_t v : ctx.grid->neighbors(u)) {
        if (stamp_[size_t(v)] != epoch_) {
          if (du >= R) continue;
          stamp_[size_t(v)] = epoch_;
          label_[size_t(v)] = lu;
          depth_[size_t(v)] = du + 1;
          queue_.push_back(v);
        } else if (label_[size_t(v)] != lu && du + depth_[size_t(v)] + 1 <= 2 * R) {
          uf_.unite(lu, label_[size_t(v)]);
        }
      }
    }
    // Conflicting pairs always overlap; joined explicitly so a custom radius cannot split them.
    uf_.unite_conflicts(agents, conflicts);
    out.assign(agents, [&](int i) { return uf_.find(i); });
  }

 private:
  int radius_;
  std::vector<int> label_, depth_;
  std::vector<uint32_t> stamp_;
  uint32_t epoch_ = 0;
  std::vector<int32_t> queue_;
  UnionFind uf_;
};

}  // namespace

MAPFBENCH_REGISTER(
    Grouper, ReachabilityGrouper, "reachability",
    "groups agents whose H-step reachable regions overlap, transitively (the paper's)")

}  // namespace mapfbench::fhhf
