// Where lifelong instances come from: League of Robot Runners problems (the JSON and the map,
// agents and tasks files it names), and random task streams on any MovingAI map.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "mapfbench/lifelong_instance.hpp"

namespace mapfbench {

// Reads a League of Robot Runners problem ("2026 LoRR" format): `mapFile`, `agentFile` and
// `taskFile` relative to the JSON's folder, `teamSize` agents (the first ones of the agents
// file; `agents` > 0 takes that many instead), numTasksReveal x team size tasks open at once.
// Cells are linear indices (row x width + column), as in our cell ids. Every error names the
// file and line. What the model does not simulate (the start kit's turning action model with
// `agentCounter` ticks per move, `delayConfig` delays, `agentSize`, 'E' emitter cells read as
// free ones, keys we do not know) is listed in the instance's notes, never dropped silently.
LifelongInstance load_lorr_problem(const std::string& json_path, int agents = 0);

// A map as League of Robot Runners problems give it: a MovingAI map whose 'E' (emitter) cells
// are read as free cells, as the start kit treats them; `had_emitters` says whether it had any.
Grid load_lorr_map(const std::string& path, bool& had_emitters);

// A random lifelong instance on `grid`: `agents` distinct random starts and `tasks` tasks of
// `errands` random errands each, all in the map's largest connected component, a pure function
// of `seed`; floor(reveal x agents) tasks open at once (at least 1).
struct LifelongGeneratorSpec {
  int agents = 0;
  uint64_t seed = 0;
  int errands = 1;
  int tasks = 0;  // 0: 10 x agents
  double reveal = 1.5;
};
LifelongInstance generate_lifelong(std::shared_ptr<const Grid> grid, const std::string& map_path,
                                   const LifelongGeneratorSpec& spec);

}  // namespace mapfbench
