// The paper's FHHF has no guide: every step's window is planned by stages 1-5.
#include "mapfbench/registry.hpp"
#include "planners/fhhf/plan_guide.hpp"

namespace mapfbench::fhhf {
namespace {

class NoGuide final : public PlanGuide {
 public:
  NoGuide(Params& /*params*/, const Context& /*ctx*/) {}
  bool window(const StageContext& /*ctx*/, PathTable& /*paths*/,
              const Budget& /*budget*/) override {
    return false;
  }
};

}  // namespace

MAPFBENCH_REGISTER(PlanGuide, NoGuide, "none",
                   "no guide: stages 1-5 plan every step's window (the paper's)")

}  // namespace mapfbench::fhhf
