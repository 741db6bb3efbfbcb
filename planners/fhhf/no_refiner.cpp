// The paper's FHHF has no refinement stage: the plans of stages 1-5 are executed as they are.
#include "mapfbench/registry.hpp"
#include "planners/fhhf/plan_refiner.hpp"

namespace mapfbench::fhhf {
namespace {

class NoRefiner final : public PlanRefiner {
 public:
  NoRefiner(Params& /*params*/, const Context& /*ctx*/) {}
  void refine(const StageContext& /*ctx*/, PathTable& /*paths*/,
              const Budget& /*budget*/) override {}
};

}  // namespace

MAPFBENCH_REGISTER(PlanRefiner, NoRefiner, "none",
                   "no refinement: the plans of stages 1-5 are executed as they are (the paper's)")

}  // namespace mapfbench::fhhf
