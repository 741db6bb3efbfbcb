// Lifelong MAPF from Python through run_lifelong, the function `mapfbench lifelong` calls, so the
// record is the one the CLI prints for the same run; with the executed solution and the errand
// events when asked. The GIL is released while C++ plans.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/lifelong_run.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench::python {

namespace {

std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

template <class T>
void check_option(const char* name, T value, const ParamRange<T>& range) {
  if (!range.contains(value))
    throw Error(fmt::format("{}: expects {}, got {}", name, range.expects(), value));
}

py::tuple lifelong(py::handle problem, py::handle map, int agents, uint64_t tasks_seed, int errands,
                   int tasks, double reveal, const std::string& planner, py::handle params,
                   const std::string& scheduler, py::handle scheduler_params, int steps,
                   uint64_t seed, int threads, double time_limit,
                   std::optional<double> step_time_limit, const std::string& label,
                   bool keep_solution) {
  // The CLI's checks, said the same way.
  check_option<int>("steps", steps, at_least(1));
  check_option<int>("threads", threads, at_least(1));
  check_option<double>("time_limit", time_limit, greater_than(0.0));
  if (step_time_limit) check_option<double>("step_time_limit", *step_time_limit, greater_than(0.0));
  if (problem.is_none() == map.is_none())
    throw Error("lifelong: give a LoRR problem file, or a map with agents");
  if (!map.is_none()) {
    check_option<int>("agents", agents, at_least(1));
    check_option<int>("errands", errands, at_least(1));
    check_option<int>("tasks", tasks, at_least(0));
    check_option<double>("reveal", reveal, greater_than(0.0));
  } else if (agents != 0) {
    check_option<int>("agents", agents, at_least(1));
  }
  RunSpec spec;
  spec.planner = planner;
  spec.label = label;
  params_from_python(params, spec.params, spec.param_sources);
  spec.map_path = map.is_none() ? std::string() : path_text(map);
  spec.seed = seed;
  spec.threads = threads;
  spec.time_limit_s = time_limit;
  spec.step_time_limit_ms = step_time_limit;
  LifelongSpec l;
  l.problem = problem.is_none() ? std::string() : path_text(problem);
  l.agents = problem.is_none() ? 0 : agents;
  l.generator.agents = agents;
  l.generator.seed = tasks_seed;
  l.generator.errands = errands;
  l.generator.tasks = tasks;
  l.generator.reveal = reveal;
  l.steps = steps;
  l.scheduler = scheduler;
  std::vector<std::string> sources;
  params_from_python(scheduler_params, l.scheduler_params, sources);
  for (auto& s : sources) s = "scheduler_" + s;
  l.scheduler_param_sources = std::move(sources);
  l.keep_solution = keep_solution;
  spec.lifelong = l;
  LifelongOutcome out;
  {
    ActiveRun active;
    py::gil_scoped_release release;
    out = run_lifelong(spec);
  }
  py::object solution = py::none(), events = py::none();
  if (keep_solution && !out.solution.empty()) {
    const Grid& g = *out.instance->grid;
    solution = solution_array(g, out.solution);
    // One row per finished errand: t, agent, task, errand, x, y (as the CLI's --events).
    py::array_t<int32_t> ev({py::ssize_t(out.events.size()), py::ssize_t(6)});
    auto e = ev.mutable_unchecked<2>();
    for (size_t i = 0; i < out.events.size(); ++i) {
      const auto& x = out.events[i];
      const int32_t cell = out.instance->task(x.task % out.instance->num_tasks())[size_t(x.errand)];
      const int32_t row[6] = {x.t, x.agent, x.task, x.errand, g.x(cell), g.y(cell)};
      for (py::ssize_t k = 0; k < 6; ++k) e(py::ssize_t(i), k) = row[k];
    }
    events = ev;
  }
  return py::make_tuple(to_python(out.record), solution, events);
}

}  // namespace

void bind_lifelong(py::module_& m) {
  m.def("_lifelong", &lifelong, py::arg("problem"), py::arg("map"), py::arg("agents"),
        py::arg("tasks_seed"), py::arg("errands"), py::arg("tasks"), py::arg("reveal"),
        py::arg("planner"), py::arg("params"), py::arg("scheduler"), py::arg("scheduler_params"),
        py::arg("steps"), py::arg("seed"), py::arg("threads"), py::arg("time_limit"),
        py::arg("step_time_limit"), py::arg("label"), py::arg("keep_solution"));
}

}  // namespace mapfbench::python
