// A goal that changes during a run (lifelong MAPF): what `mapfbench lifelong --output` writes,
// the LaCAM-format reader reads back and `mapfbench render` replays.
#pragma once

#include <cstdint>

namespace mapfbench {

// From timestep `t` on, agent `agent`'s goal is `cell` (the planner got it to plan the move
// from timestep t).
struct GoalChange {
  int t = 0;
  int agent = 0;
  int32_t cell = 0;

  bool operator==(const GoalChange&) const = default;
};

}  // namespace mapfbench
