// The paper's congestion module (FHHF stage 5): a group that could not be replanned gets the
// committed agents around it released into it, within a radius that grows each round, so the
// retry can move them out of the way; bounded by max_rounds.
#include <algorithm>
#include <cmath>
#include <vector>

#include "mapfbench/registry.hpp"
#include "planners/fhhf/congestion_module.hpp"

namespace mapfbench::fhhf {
namespace {

class EnlargeCongestion final : public CongestionModule {
 public:
  EnlargeCongestion(Params& params, const Context& /*ctx*/)
      : max_rounds_(params.get<int>("max_rounds", 3, "enlarge-and-retry rounds before the fallback",
                                    at_least(0))),
        radius_(params.get<int>("radius", 2, "release radius (grid steps) of the first round",
                                at_least(1))),
        growth_(
            params.get<double>("growth", 2.0, "radius factor per further round", at_least(1.0))) {}

  bool enlarge(const StageContext& ctx, int round, std::vector<int>& group,
               std::span<const uint8_t> committed, const PathTable& paths) override {
    if (round >= max_rounds_) return false;
    const int r = int(std::lround(radius_ * std::pow(growth_, round)));
    const size_t cells = size_t(ctx.grid->size());
    if (stamp_.size() != cells) {
      stamp_.assign(cells, 0);
      depth_.assign(cells, 0);
    }
    if (++epoch_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      epoch_ = 1;
    }
    // The region: every cell within r steps of a member's current cell.
    queue_.clear();
    for (int a : group) {
      const int32_t c = ctx.current[size_t(a)];
      if (stamp_[size_t(c)] == epoch_) continue;
      stamp_[size_t(c)] = epoch_;
      depth_[size_t(c)] = 0;
      queue_.push_back(c);
    }
    for (size_t h = 0; h < queue_.size(); ++h) {
      const int32_t u = queue_[h];
      if (depth_[size_t(u)] >= r) continue;
      for (int32_t v : ctx.grid->neighbors(u)) {
        if (stamp_[size_t(v)] == epoch_) continue;
        stamp_[size_t(v)] = epoch_;
        depth_[size_t(v)] = depth_[size_t(u)] + 1;
        queue_.push_back(v);
      }
    }
    // Released: committed agents now in the region or entering it at the next step.
    const size_t before = group.size();
    const int n = int(committed.size());
    for (int a = 0; a < n; ++a) {
      if (!committed[size_t(a)]) continue;
      const auto p = paths.row(a);
      if (stamp_[size_t(p[0])] == epoch_ || stamp_[size_t(p[1])] == epoch_) group.push_back(a);
    }
    std::inplace_merge(group.begin(), group.begin() + std::ptrdiff_t(before), group.end());
    return true;
  }

 private:
  int max_rounds_;
  int radius_;
  double growth_;
  std::vector<uint32_t> stamp_;
  std::vector<int> depth_;
  uint32_t epoch_ = 0;
  std::vector<int32_t> queue_;
};

}  // namespace

MAPFBENCH_REGISTER(
    CongestionModule, EnlargeCongestion, "enlarge",
    "release committed agents near a failed group, widening each round (the paper's)")

}  // namespace mapfbench::fhhf
