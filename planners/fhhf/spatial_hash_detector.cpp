// The paper's conflict detector (FHHF stage 2): every (cell, offset) of every path goes into one
// open-addressing hash; a second occupant is a vertex conflict, and a move u -> v whose v-holder
// at k - 1 holds u at k is a swap. Linear in agents x H, no per-step allocation.
#include "mapfbench/kernels/space_time_hash.hpp"
#include "mapfbench/registry.hpp"
#include "planners/fhhf/conflict_detector.hpp"

namespace mapfbench::fhhf {
namespace {

class SpatialHashDetector final : public ConflictDetector {
 public:
  SpatialHashDetector(Params& /*params*/, const Context& /*ctx*/) {}

  void detect(const StageContext& ctx, std::span<const int> agents, const PathTable& paths,
              ConflictSet& out) override {
    const int H = ctx.horizon;
    out.pairs.clear();
    for (int a : agents) out.flagged[size_t(a)] = 0;
    hash_.reset(H, agents.size() * size_t(H + 1));
    auto conflict = [&](int a, int b) {
      out.flagged[size_t(a)] = 1;
      out.flagged[size_t(b)] = 1;
      out.pairs.emplace_back(std::min(a, b), std::max(a, b));
    };
    // Offset 0 is the current configuration (conflict-free); it is inserted for the swap test.
    for (int a : agents) {
      const auto p = paths.row(a);
      for (int k = 0; k <= H; ++k) {
        const int32_t prev = hash_.insert(p[size_t(k)], k, a);
        if (prev != kernels::SpaceTimeHash::kNone) conflict(prev, a);
      }
    }
    for (int a : agents) {
      const auto p = paths.row(a);
      for (int k = 1; k <= H; ++k) {
        const int32_t u = p[size_t(k - 1)], v = p[size_t(k)];
        if (u == v) continue;
        const int32_t b = hash_.get(v, k - 1);
        if (b != kernels::SpaceTimeHash::kNone && b != a && hash_.get(u, k) == b) conflict(a, b);
      }
    }
  }

 private:
  kernels::SpaceTimeHash hash_;
};

}  // namespace

MAPFBENCH_REGISTER(ConflictDetector, SpatialHashDetector, "spatial_hash",
                   "vertex and swap conflicts by hashing (cell, time) over the horizon")

}  // namespace mapfbench::fhhf
