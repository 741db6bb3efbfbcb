// FHHF's refinement stage, between congestion (stage 5) and execution (stage 6): improves the joint
// H-step plan of all agents with the step's remaining budget, keeping it conflict-free. The paper
// has no such stage (`none`, fhhf's default); fhhf_plus uses windowed LNS (`window_lns`).
#pragma once

#include "mapfbench/budget.hpp"
#include "mapfbench/json.hpp"
#include "planners/fhhf/path_table.hpp"
#include "planners/fhhf/stage_context.hpp"

namespace mapfbench::fhhf {

class PlanRefiner {
 public:
  static constexpr const char* kRole = "refiner";
  virtual ~PlanRefiner() = default;
  // Called once per run before any refine().
  virtual void begin_run(int /*agents*/, int /*horizon*/) {}
  // `paths` holds every agent's plan for this step (row[0] = C_t), mutually conflict-free; on
  // return it still is, with the same row[0]. Called only on steps whose stages 1-5 committed
  // every agent (never on a fallback step). The result must be a pure function of the inputs and
  // the refiner's own deterministic cap; `budget`'s deadline (the step's end, when the run has a
  // per-step time limit) is only the safety net, and a refiner reports when it was hit.
  virtual void refine(const StageContext& ctx, PathTable& paths, const Budget& budget) = 0;
  // Statistics since begin_run(), for the planner's record.
  virtual Json stats() const { return Json::object(); }
};

}  // namespace mapfbench::fhhf
