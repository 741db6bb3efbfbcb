// Runs from Python through the harness the CLI uses: one run (run_one, so the record is the one
// `mapfbench solve` prints), the component catalogue, and sweeps with a progress callback.
// The GIL is released while C++ plans; Python components take it back for their calls.
#include "mapfbench/harness/run.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/harness/component_catalog.hpp"
#include "mapfbench/harness/sweep_config.hpp"
#include "mapfbench/harness/sweep_plan.hpp"
#include "mapfbench/harness/sweep_runner.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench::python {

namespace {

std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

// The CLI's checks of --agents, --threads, --time-limit, --step-time-limit, said the same way.
template <class T>
void check_option(const char* name, T value, const ParamRange<T>& range) {
  if (!range.contains(value))
    throw Error(fmt::format("{}: expects {}, got {}", name, range.expects(), value));
}

py::tuple solve(py::handle map, py::handle scen, int agents, const std::string& planner,
                py::handle params, uint64_t seed, int threads, double time_limit,
                std::optional<double> step_time_limit, const std::string& label,
                std::optional<InstanceView> instance, bool warm_up) {
  check_option<int>("agents", agents, at_least(1));
  check_option<int>("threads", threads, at_least(1));
  check_option<double>("time_limit", time_limit, greater_than(0.0));
  if (step_time_limit) check_option<double>("step_time_limit", *step_time_limit, greater_than(0.0));
  RunSpec spec;
  spec.planner = planner;
  spec.label = label;
  params_from_python(params, spec.params, spec.param_sources);
  spec.seed = seed;
  spec.threads = threads;
  spec.time_limit_s = time_limit;
  spec.step_time_limit_ms = step_time_limit;
  spec.warm_up = warm_up;  // as `mapfbench solve` (and --no-warmup), so the times compare
  std::shared_ptr<const Instance> inst;
  if (instance) {
    inst = instance->instance;
    spec.map_path = inst->map_path;
    spec.scen_path = inst->scen_path;
    spec.agents = inst->num_agents();
  } else {
    spec.map_path = path_text(map);
    spec.scen_path = path_text(scen);
    spec.agents = agents;
  }
  RunOutcome out;
  {
    ActiveRun active;
    py::gil_scoped_release release;
    out = run_one(spec, inst);
  }
  py::object solution = py::none();
  if (!out.solution.empty()) solution = solution_array(*out.instance->grid, out.solution);
  return py::make_tuple(to_python(out.record), solution, InstanceView{std::move(out.instance)});
}

// A sweep configuration, expanded on demand.
struct SweepHandle {
  SweepConfig config;

  std::string default_out() const {
    return "results/" + (config.name.empty() ? std::filesystem::path(config.source).stem().string()
                                             : config.name);
  }
};

py::list plan_records(const SweepPlan& plan) {
  py::list out;
  for (const auto& r : plan.runs) {
    Json j = Json::object();
    j["run_id"] = r.run_id;
    j["unit"] = r.unit;
    j["label"] = r.spec.label;
    j["planner"] = r.spec.planner;
    j["map_name"] = r.map_name;
    j["map"] = r.spec.map_path;
    j["scen"] = r.spec.scen_path;
    j["agents"] = r.spec.agents;
    j["seed"] = r.spec.seed;
    j["horizon"] = r.horizon ? Json(*r.horizon) : Json(nullptr);
    j["threads"] = r.spec.threads;
    j["time_limit_s"] = r.spec.time_limit_s;
    j["matched_run_id"] = r.matched ? Json(plan.runs[*r.matched].run_id) : Json(nullptr);
    out.append(to_python(j));
  }
  return out;
}

// A forked child (isolation: process) cannot safely take the GIL of its parent's interpreter:
// another Python thread may have held it at the fork.
void refuse_python_in_children(const SweepConfig& cfg, const SweepPlan& plan) {
  if (cfg.isolation != "process") return;
  for (const auto& v : plan.variants) {
    const auto& entry = cfg.planners[size_t(v.entry)];
    std::vector<std::string> names = {entry.planner};
    for (const auto& [role, name] : v.components.items())
      if (name.is_string()) names.push_back(name.get<std::string>());
    for (const auto& name : names)
      for (const char* role : {"planner", "grouper", "resolver", "congestion"})
        if (registered_from_python(role, name))
          throw Error(fmt::format(
              "{}: planner entry '{}' uses the Python component '{}', which cannot run under "
              "isolation: process (a forked child cannot re-enter the interpreter); use "
              "isolation: none",
              entry.where, entry.label.empty() ? entry.planner : entry.label, name));
  }
}

py::dict run_sweep_py(SweepHandle& h, py::handle out_dir, int jobs, bool resume, int shard_index,
                      int shard_count, py::object progress, bool show_progress) {
  const std::string out = out_dir.is_none() ? h.default_out() : path_text(out_dir);
  if (jobs < 1) throw Error(fmt::format("jobs must be at least 1, got {}", jobs));
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw Error(fmt::format("shard {}/{}: need 0 <= index < count", shard_index, shard_count));
  SweepPlan plan;
  {
    ActiveRun active;
    py::gil_scoped_release release;
    plan = expand_sweep(h.config, out);
  }
  refuse_python_in_children(h.config, plan);
  SweepOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.resume = resume;
  o.shard_index = shard_index;
  o.shard_count = shard_count;
  o.progress = show_progress;
  o.command_line =
      fmt::format("mapfbench.Sweep('{}').run(out='{}', jobs={}{}{})", h.config.source, out, jobs,
                  shard_count > 1 ? fmt::format(", shard=({}, {})", shard_index, shard_count) : "",
                  resume ? ", resume=True" : "");
  std::mutex callback_mutex;
  if (!progress.is_none()) {
    o.on_record = [&progress, &callback_mutex](const Json& record, size_t done, size_t total) {
      // Workers call in from several threads when jobs > 1: one call at a time, in the GIL.
      std::lock_guard<std::mutex> lock(callback_mutex);
      py::gil_scoped_acquire gil;
      // Ctrl-C in a notebook or a terminal: stops the sweep after this record (it is stored).
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      progress(to_python(record), done, total);
    };
  }
  SweepSummary s;
  {
    ActiveRun active;
    py::gil_scoped_release release;
    s = run_sweep(h.config, plan, o);
  }
  py::dict summary;
  summary["out"] = out;
  summary["planned"] = s.planned;
  summary["skipped"] = s.skipped;
  summary["ran"] = s.ran;
  summary["failed"] = s.failed;
  summary["seconds"] = s.seconds;
  summary["results"] = (std::filesystem::path(out) / "results.jsonl").string();
  return summary;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_solve", &solve, py::arg("map"), py::arg("scen"), py::arg("agents"), py::arg("planner"),
        py::arg("params"), py::arg("seed"), py::arg("threads"), py::arg("time_limit"),
        py::arg("step_time_limit"), py::arg("label"), py::arg("instance"),
        py::arg("warmup") = true);
  m.def("_catalog", [] { return to_python(component_catalog()); });
  m.def(
      "git_revision", [] { return std::string(git_revision()); },
      "the source revision the extension was built from");
  m.def("build_type", [] { return std::string(build_type()); });

  py::class_<SweepHandle>(m, "_Sweep")
      .def_static(
          "load", [](py::handle path) { return SweepHandle{load_sweep_config(path_text(path))}; },
          py::arg("path"))
      .def_static(
          "parse",
          [](const std::string& text, const std::string& source, py::handle base_dir) {
            return SweepHandle{parse_sweep_config(text, source, path_text(base_dir))};
          },
          py::arg("text"), py::arg("source"), py::arg("base_dir"))
      .def_property_readonly("name", [](const SweepHandle& h) { return h.config.name; })
      .def_property_readonly("source", [](const SweepHandle& h) { return h.config.source; })
      .def_property_readonly("default_out", &SweepHandle::default_out)
      .def(
          "plan",
          [](const SweepHandle& h, py::handle out_dir) {
            const std::string out = out_dir.is_none() ? h.default_out() : path_text(out_dir);
            SweepPlan plan;
            {
              ActiveRun active;
              py::gil_scoped_release release;
              plan = expand_sweep(h.config, out);
            }
            return plan_records(plan);
          },
          py::arg("out"))
      .def("run", &run_sweep_py, py::arg("out"), py::arg("jobs"), py::arg("resume"),
           py::arg("shard_index"), py::arg("shard_count"), py::arg("progress"),
           py::arg("show_progress"));
}

}  // namespace mapfbench::python
