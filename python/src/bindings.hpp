// What the binding files of the `mapfbench._core` extension share: conversions between JSON,
// YAML parameters and Python objects, the Python views of maps and instances, and the hooks each
// file uses to add its part of the module.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mapfbench/grid.hpp"
#include "mapfbench/instance.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/solution.hpp"

namespace mapfbench::python {

namespace py = pybind11;

// JSON <-> Python (dict, list, int, float, bool, str, None). Numbers keep their kind, so a
// record converted here equals json.loads() of the line the CLI prints.
py::object to_python(const Json& j);
Json to_json(py::handle obj, const std::string& what);

// {key: value, role: {name: ..., key: value}} -> flat dotted keys with YAML scalars, as the CLI's
// `--set key=value` gives them; `sources` names each value for messages ("params['horizon']").
void params_from_python(py::handle params, std::vector<std::pair<std::string, YAML::Node>>& out,
                        std::vector<std::string>& sources);

// A map as Python sees it: the grid (shared with the instances built on it) and its path.
struct MapView {
  std::shared_ptr<const Grid> grid;
  std::string path;
};

struct InstanceView {
  std::shared_ptr<const Instance> instance;
};

// cells -> (n, 2) int32 array of (x, y); a solution -> (T, N, 2).
py::array_t<int32_t> xy_array(const Grid& grid, const Config& cells);
py::array_t<int32_t> solution_array(const Grid& grid, const Solution& solution);
// An array of cell ids (n,) or of (x, y) pairs (n, 2) -> cell ids; `what` names it in errors.
// Coordinates outside the map are an Error; blocked cells are left for the validator.
Config cells_from_python(const Grid& grid, py::handle obj, const std::string& what);
// (T, N, 2) coordinates or (T, N) cell ids -> a Solution.
Solution solution_from_python(const Grid& grid, py::handle obj);

// Solves and sweeps in progress (register/unregister refuse to change a registry under them).
std::atomic<int>& active_runs();
struct ActiveRun {
  ActiveRun() { ++active_runs(); }
  ~ActiveRun() { --active_runs(); }
  ActiveRun(const ActiveRun&) = delete;
  ActiveRun& operator=(const ActiveRun&) = delete;
};

// True when `name` of `role` was registered from Python (and not yet removed).
bool registered_from_python(const std::string& role, const std::string& name);

void bind_model(py::module_& m);
void bind_run(py::module_& m);
void bind_lifelong(py::module_& m);
void bind_components(py::module_& m);

}  // namespace mapfbench::python
