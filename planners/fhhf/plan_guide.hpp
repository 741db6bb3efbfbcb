// FHHF's guide, before stage 1 (not in the paper): a plan of whole stretches, past the horizon,
// kept from step to step. On a step where it has one it gives the joint H-step window (mutually
// conflict-free, row[0] = C_t) and stages 1-5 are skipped; without one (`none`, both planners'
// default, or a guide that did not fit its budget) the stages plan as usual. A guide may also
// give a window it kept from an earlier step (while its search runs over several steps).
#pragma once

#include "mapfbench/budget.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/json.hpp"
#include "planners/fhhf/path_table.hpp"
#include "planners/fhhf/stage_context.hpp"

namespace mapfbench::fhhf {

class PlanGuide {
 public:
  static constexpr const char* kRole = "guide";
  virtual ~PlanGuide() = default;
  // Called once per run (reset()) before any window().
  virtual void begin_run(const Instance& /*instance*/) {}
  // Fills `paths` (ctx.horizon steps, row[0] = C_t) with a mutually conflict-free joint plan and
  // returns true, or returns false and leaves the step to the stages. The result must be a pure
  // function of the inputs and the guide's own counted budget; `budget`'s deadline (the step's,
  // under a per-step time limit) only cuts it short. Called only at the full horizon.
  virtual bool window(const StageContext& ctx, PathTable& paths, const Budget& budget) = 0;
  // After the stages planned a step at the full horizon with every agent committed, before its
  // first step is executed: `paths` is the step's final joint window (conflict-free, row[0] =
  // C_t), `budget` what is left of the step. A guide whose search spans several steps starts it
  // here, from the end of that window (lacam_guide.cpp). The same purity rule as window().
  virtual void planned(const StageContext& /*ctx*/, const PathTable& /*paths*/,
                       const Budget& /*budget*/) {}
  // Statistics since begin_run(), for the planner's record.
  virtual Json stats() const { return Json::object(); }
};

}  // namespace mapfbench::fhhf
