// What `mapfbench render` draws: a map, one configuration per timestep, the agents' goals (with
// optional changes over time, so lifelong MAPF can replay its own runs), and the validator's
// verdict. Turned into one self-contained HTML page (inline JS and canvas, no network) or a
// static PNG of one timestep.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/harness/goal_change.hpp"
#include "mapfbench/harness/png.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench {

struct Replay {
  std::shared_ptr<const Grid> grid;
  std::vector<Config> configs;    // one per timestep, configs[0] the starts
  std::vector<GoalChange> goals;  // in time order; none: no goals drawn
  std::optional<Violation> violation;
  std::string verdict;  // shown when there is no violation, e.g. "valid: soc=120 makespan=17"
  std::string title;

  int num_agents() const { return configs.empty() ? 0 : int(configs[0].size()); }
  // Every agent's goal at `t` (-1 where none is known).
  Config goals_at(int t) const;
};

// The initial goals of `goals` as GoalChanges at t = 0.
std::vector<GoalChange> fixed_goals(const Config& goals);

// Agent i's colour: evenly spread hues, alternating lightness, so neighbours differ.
Rgb agent_colour(int agent);

// The page: play/pause, a time slider, step buttons, `#t=5` (and `&cell=PX`) in the URL, a JS
// hook `window.mapfbench.setTime(t)`, and the violation highlighted at its timestep.
std::string render_html(const Replay& replay);

// Timestep `t` (clamped to the replay) at `cell_px` pixels per cell.
Image render_image(const Replay& replay, int t, int cell_px);

// The default pixels per cell of a static image: about 1600 pixels across, 2 to 24 per cell.
int default_cell_px(const Grid& grid);

}  // namespace mapfbench
