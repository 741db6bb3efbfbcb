// The replay's goals over time, its palette, and the static image of one timestep.
#include "mapfbench/harness/replay.hpp"

#include <algorithm>
#include <cmath>

namespace mapfbench {

namespace {

constexpr Rgb kFloor{246, 246, 246};
constexpr Rgb kWall{60, 60, 60};
constexpr Rgb kGridLine{222, 222, 222};
constexpr Rgb kViolation{230, 0, 0};

Rgb hsl(double h, double s, double l) {
  // HSL to RGB (h in [0, 1)).
  const double c = (1 - std::abs(2 * l - 1)) * s;
  const double hp = h * 6;
  const double x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1)
    r = c, g = x;
  else if (hp < 2)
    r = x, g = c;
  else if (hp < 3)
    g = c, b = x;
  else if (hp < 4)
    g = x, b = c;
  else if (hp < 5)
    r = x, b = c;
  else
    r = c, b = x;
  const double m = l - c / 2;
  auto byte = [m](double v) { return uint8_t(std::clamp(std::lround((v + m) * 255), 0L, 255L)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace

Config Replay::goals_at(int t) const {
  Config g(size_t(num_agents()), -1);
  for (const GoalChange& c : goals) {
    if (c.t > t) break;
    if (c.agent >= 0 && c.agent < num_agents()) g[size_t(c.agent)] = c.cell;
  }
  return g;
}

std::vector<GoalChange> fixed_goals(const Config& goals) {
  std::vector<GoalChange> out;
  out.reserve(goals.size());
  for (size_t i = 0; i < goals.size(); ++i) out.push_back({0, int(i), goals[i]});
  return out;
}

Rgb agent_colour(int agent) {
  // Golden-ratio hue steps spread any number of agents evenly; two lightness levels tell
  // agents of close hue apart. Saturation keeps every colour away from the greys of the map.
  const double h = std::fmod(double(agent) * 0.6180339887498949, 1.0);
  return hsl(h, 0.75, agent % 2 == 0 ? 0.45 : 0.62);
}

int default_cell_px(const Grid& grid) {
  return std::clamp(1600 / std::max(1, std::max(grid.width(), grid.height())), 2, 24);
}

Image render_image(const Replay& replay, int t, int cell_px) {
  const Grid& g = *replay.grid;
  const int px = std::max(1, cell_px);
  Image img(g.width() * px, g.height() * px, kFloor);
  const bool lines = px >= 8;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (!g.passable(g.id(x, y))) {
        img.fill_rect(x * px, y * px, (x + 1) * px, (y + 1) * px, kWall);
      } else if (lines) {
        img.fill_rect(x * px, y * px, (x + 1) * px, y * px + 1, kGridLine);
        img.fill_rect(x * px, y * px, x * px + 1, (y + 1) * px, kGridLine);
      }
    }
  if (replay.configs.empty()) return img;
  t = std::clamp(t, 0, int(replay.configs.size()) - 1);
  const Config goals = replay.goals_at(t);
  const int frame = std::max(1, px / 8);
  for (size_t i = 0; i < goals.size(); ++i) {
    if (goals[i] < 0) continue;
    const int x = g.x(goals[i]), y = g.y(goals[i]);
    const int inset = px >= 6 ? 1 : 0;
    img.frame_rect(x * px + inset, y * px + inset, (x + 1) * px - inset, (y + 1) * px - inset,
                   frame, agent_colour(int(i)));
  }
  const Config& at = replay.configs[size_t(t)];
  for (size_t i = 0; i < at.size(); ++i) {
    if (at[i] < 0 || at[i] >= g.size()) continue;
    img.fill_disc((g.x(at[i]) + 0.5) * px, (g.y(at[i]) + 0.5) * px, 0.38 * px,
                  agent_colour(int(i)));
  }
  if (replay.violation && replay.violation->timestep == t) {
    for (int a : {replay.violation->agent, replay.violation->other}) {
      if (a < 0 || a >= int(at.size()) || at[size_t(a)] < 0 || at[size_t(a)] >= g.size()) continue;
      const int32_t c = at[size_t(a)];
      img.ring((g.x(c) + 0.5) * px, (g.y(c) + 0.5) * px, 0.42 * px, 0.5 * px + frame, kViolation);
    }
  }
  return img;
}

}  // namespace mapfbench
