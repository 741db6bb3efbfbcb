// `mapfbench render`: a map and a LaCAM-format solution (or a bare one) as a replay page that
// opens offline in any browser, and/or a PNG of one timestep for papers. With the scenario,
// or the starts and goals the file carries, the solution is validated first and the first
// violation is highlighted. Exit 0 when valid, 1 when invalid (the files are written anyway),
// 2 on bad input.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/harness/lifelong_problem.hpp"
#include "mapfbench/harness/replay.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench::cli {
namespace {

struct RenderOptions {
  std::string map, scen, solution, output, png, title;
  int agents = 0;
  int time = -1;
  int cell = 0;
};

// Without goals only the moves can be checked: blocked cells, jumps, vertex and swap conflicts.
std::optional<Violation> check_moves(const Grid& grid, const Solution& sol) {
  TransitionChecker checker(grid);
  for (size_t t = 0; t + 1 < sol.size(); ++t)
    if (auto v = checker.check(sol[t], sol[t + 1], int(t))) return v;
  return std::nullopt;
}

std::string agents_of(const Violation& v) {
  if (v.agent < 0) return "";
  if (v.other < 0) return fmt::format(", agent {}", v.agent);
  return fmt::format(", agents {} and {}", v.agent, v.other);
}

// Validates against the scenario when given, else against the file's own starts and goals,
// else checks the moves only; fills the replay's goals, violation and verdict.
void judge(const RenderOptions& o, const std::shared_ptr<const Grid>& grid, const LacamResult& lr,
           Replay& replay) {
  const int n = lr.solution.empty() ? lr.agents : int(lr.solution[0].size());
  std::optional<Instance> inst;
  if (lr.lifelong && o.scen.empty()) {
    // The goals line holds only the first goals; later ones came from the task stream and
    // are drawn from the goal_changes lines (files written before them show the first goals).
    if (lr.goals.size() == size_t(n)) {
      replay.goals = fixed_goals(lr.goals);
      for (const GoalChange& c : lr.goal_changes) {
        if (c.agent >= n || c.t >= int(lr.solution.size()))
          throw Error(
              fmt::format("{}: goal change of agent {} at timestep {}: the solution has "
                          "{} agents and {} timesteps",
                          o.solution, c.agent, c.t, n, lr.solution.size()));
        replay.goals.push_back(c);
      }
    }
    replay.violation = check_moves(*grid, lr.solution);
    if (!replay.violation && !lr.solution.empty() && lr.starts.size() == lr.solution[0].size())
      for (size_t a = 0; a < lr.starts.size() && !replay.violation; ++a)
        if (lr.solution[0][a] != lr.starts[a])
          replay.violation = Violation{ViolationKind::wrong_start, 0, int(a), -1,
                                       fmt::format("agent {} does not begin at its start", a)};
    replay.verdict = fmt::format(
        "moves valid: a lifelong run of {} agents over {} steps, {} goal changes (goals change "
        "as tasks are finished, so only the moves are checked)",
        n, lr.solution.empty() ? 0 : lr.solution.size() - 1, lr.goal_changes.size());
    return;
  }
  if (!o.scen.empty()) {
    inst = Instance::load(o.map, o.scen, o.agents > 0 ? o.agents : n);
  } else if (!lr.goals.empty() && lr.starts.size() == lr.goals.size()) {
    inst = Instance{grid, lr.starts, lr.goals, o.map, ""};
  }
  if (!inst) {
    replay.violation = check_moves(*grid, lr.solution);
    replay.verdict =
        "moves valid (no scenario and no goals in the file: whether agents reach their goals "
        "is not checked)";
    return;
  }
  replay.goals = fixed_goals(inst->goals);
  replay.violation = validate(*inst, lr.solution);
  if (!replay.violation) {
    const Metrics m = compute_metrics(*inst, lr.solution);
    replay.verdict = fmt::format("valid: agents={} soc={} soc_lb={} makespan={} makespan_lb={}",
                                 inst->num_agents(), m.soc, m.soc_lb, m.makespan, m.makespan_lb);
  }
}

const bool kRegistered = register_command(
    "render",
    "Replay a solution as one self-contained HTML page and/or a PNG of one timestep, "
    "highlighting the first violation",
    25, [](CLI::App& sub) {
      auto o = std::make_shared<RenderOptions>();
      sub.add_option("--map", o->map, "MovingAI .map file")->required();
      sub.add_option("--solution,-s", o->solution,
                     "solution in LaCAM format (solve --output, a sweep's solutions/), or bare "
                     "'t:(x,y),...' lines")
          ->required();
      sub.add_option("--scen", o->scen, "MovingAI .scen file to validate against (optional)");
      sub.add_option("--agents,-N", o->agents,
                     "agents of the scenario (default: as many as the solution has)")
          ->check(CLI::PositiveNumber);
      sub.add_option("--output,-o", o->output, "the HTML replay to write");
      sub.add_option("--png", o->png, "a PNG image of one timestep to write");
      sub.add_option("--time,-t", o->time, "timestep of the PNG (default: the violation's, else 0)")
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--cell", o->cell, "pixels per cell of the PNG (default: ~1600 px across)")
          ->check(CLI::PositiveNumber);
      sub.add_option("--title", o->title, "title of the page (default: solver, map, agents)");
      return [o]() {
        if (o->output.empty() && o->png.empty())
          throw Error("render: give --output FILE.html and/or --png FILE.png");
        // League of Robot Runners maps may hold 'E' (emitter) cells: read as free, as the
        // lifelong runs that wrote the solution read them.
        bool emitters = false;
        auto grid = std::make_shared<const Grid>(load_lorr_map(o->map, emitters));
        const LacamResult lr = load_lacam(o->solution, *grid);
        Replay replay;
        replay.grid = grid;
        replay.configs = lr.solution;
        judge(*o, grid, lr, replay);
        replay.title =
            !o->title.empty()
                ? o->title
                : fmt::format("{}{} agents on {}, {} timesteps",
                              lr.solver.empty() ? "" : lr.solver + ": ", replay.num_agents(),
                              std::filesystem::path(o->map).filename().string(),
                              lr.solution.empty() ? 0 : lr.solution.size() - 1);
        if (!o->output.empty()) {
          std::ofstream out(o->output, std::ios::binary | std::ios::trunc);
          if (!out) throw Error(o->output + ": cannot write the replay");
          out << render_html(replay);
          if (!out) throw Error(o->output + ": write failed");
          std::cout << "wrote " << o->output << "\n";
        }
        if (!o->png.empty()) {
          int t = o->time;
          if (t < 0) t = replay.violation ? std::max(0, replay.violation->timestep) : 0;
          const int px = o->cell > 0 ? o->cell : default_cell_px(*grid);
          save_png(o->png, render_image(replay, t, px));
          std::cout << fmt::format("wrote {} (t={}, {} px per cell)\n", o->png,
                                   std::min<int>(t, int(replay.configs.size()) - 1), px);
        }
        if (const auto& v = replay.violation) {
          std::cout << fmt::format("invalid: {} at t={}{}: {}\n", to_string(v->kind), v->timestep,
                                   agents_of(*v), v->message);
          return 1;
        }
        std::cout << replay.verdict << "\n";
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
