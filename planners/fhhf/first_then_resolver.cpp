// FHHF stage-4 resolver `first_then`: tries one resolver on a group, and a second one when the
// first fails (fhhf_plus: prioritized space-time A*, whose plans take fewer detours, then the
// paper's adapted PIBT, which succeeds in crowds where prioritized planning finds no order).
#include <memory>
#include <string>

#include "mapfbench/registry.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/stage_reserve.hpp"

namespace mapfbench::fhhf {
namespace {

class FirstThenResolver final : public ConflictResolver {
 public:
  FirstThenResolver(Params& params, const Context& ctx)
      : first_(make(params, ctx, "first", "prioritized", "resolver tried first")),
        second_(make(params, ctx, "second", "pibt", "resolver tried when the first fails")) {}

  bool resolve(const StageContext& ctx, std::span<const int> group,
               const kernels::HorizonReservationTable& committed, PathTable& paths) override {
    if (first_->resolve(ctx, group, committed, paths)) return true;
    // The first may have failed because the step's time is up: then the second is not started
    // (under a step time limit the failed group goes to the fallback, which must still fit).
    if (ctx.budget != nullptr && ctx.budget->has_step_time_limit() &&
        stage_should_stop(*ctx.budget))
      return false;
    return second_->resolve(ctx, group, committed, paths);
  }

 private:
  static std::unique_ptr<ConflictResolver> make(Params& params, const Context& ctx,
                                                const char* role, const char* def,
                                                const char* doc) {
    const std::string name = params.component(role, def, doc);
    Params child = params.child(role);
    return Registry<ConflictResolver>::instance().create(name, child, ctx);
  }

  std::unique_ptr<ConflictResolver> first_;
  std::unique_ptr<ConflictResolver> second_;
};

}  // namespace

MAPFBENCH_REGISTER(ConflictResolver, FirstThenResolver, "first_then",
                   "one resolver, then another when it fails (default prioritized, then pibt)")

}  // namespace mapfbench::fhhf
