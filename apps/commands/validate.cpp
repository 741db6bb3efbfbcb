// `mapfbench validate`: checks a LaCAM-format solution against the instance alone (the planner
// that wrote it is never trusted). Exit 0 and the metrics when valid, 1 and the first violation
// when not, 2 when an input file is bad.
#include <fmt/format.h>

#include <iostream>

#include "apps/commands/command.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench::cli {
namespace {

struct ValidateOptions {
  std::string map, scen, solution;
  int agents = 0;
  bool json = false;
};

std::string agents_of(const Violation& v) {
  if (v.agent < 0) return "";
  if (v.other < 0) return fmt::format(", agent {}", v.agent);
  return fmt::format(", agents {} and {}", v.agent, v.other);
}

const bool kRegistered = register_command(
    "validate", "Check a LaCAM-format solution against an instance; print its metrics", 20,
    [](CLI::App& sub) {
      auto o = std::make_shared<ValidateOptions>();
      sub.add_option("--map", o->map, "MovingAI .map file")->required();
      sub.add_option("--scen", o->scen, "MovingAI .scen file")->required();
      sub.add_option("--agents,-N", o->agents, "number of agents (the first N of the scenario)")
          ->required()
          ->transform(within<int>(at_least(1)));
      sub.add_option("--solution,-s", o->solution,
                     "solution in LaCAM format (solve --output), or bare 't:(x,y),...' lines")
          ->required();
      sub.add_flag("--json", o->json, "print the verdict as one JSON object");
      return [o]() {
        const Instance inst = Instance::load(o->map, o->scen, o->agents);
        const LacamResult r = load_lacam(o->solution, *inst.grid);
        if (const auto v = validate(inst, r.solution)) {
          if (o->json) {
            std::cout << Json{{"valid", false},          {"violation", to_string(v->kind)},
                              {"timestep", v->timestep}, {"agent", v->agent},
                              {"other", v->other},       {"message", v->message}}
                             .dump()
                      << "\n";
          } else {
            std::cout << fmt::format("invalid: {} at t={}{}: {}\n", to_string(v->kind), v->timestep,
                                     agents_of(*v), v->message);
          }
          return 1;
        }
        const Metrics m = compute_metrics(inst, r.solution);
        // A file whose own header disagrees with the recomputed metrics was edited or written
        // by a buggy tool: worth a warning, but the solution itself is valid.
        if (r.soc != 0 && r.soc != m.soc)
          std::cerr << fmt::format("warning: {} says soc={}, recomputed {}\n", o->solution, r.soc,
                                   m.soc);
        if (r.makespan != 0 && r.makespan != m.makespan)
          std::cerr << fmt::format("warning: {} says makespan={}, recomputed {}\n", o->solution,
                                   r.makespan, m.makespan);
        if (o->json) {
          std::cout << Json{{"valid", true},
                            {"agents", inst.num_agents()},
                            {"soc", m.soc},
                            {"soc_lb", m.soc_lb},
                            {"makespan", m.makespan},
                            {"makespan_lb", m.makespan_lb},
                            {"sub_optimality", m.sub_optimality()}}
                           .dump()
                    << "\n";
        } else {
          std::cout << fmt::format(
              "valid: agents={} soc={} soc_lb={} makespan={} makespan_lb={} "
              "sub_optimality={:.4f}\n",
              inst.num_agents(), m.soc, m.soc_lb, m.makespan, m.makespan_lb, m.sub_optimality());
        }
        return 0;
      };
    });

}  // namespace
}  // namespace mapfbench::cli
