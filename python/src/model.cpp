// The MAPF model in Python: maps, scenarios, instances, the independent validator and the
// metrics. Coordinates are (x, y) = (column, row), as in MovingAI files and the LaCAM format.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <filesystem>

#include "bindings.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/metrics.hpp"
#include "mapfbench/scenario.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench::python {

namespace {

std::string path_text(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)); }

MapView load_map(py::handle path) {
  const std::string p = path_text(path);
  return MapView{std::make_shared<const Grid>(Grid::load(p)), p};
}

py::array_t<bool> passable_array(const Grid& g) {
  py::array_t<bool> out({py::ssize_t(g.height()), py::ssize_t(g.width())});
  auto a = out.mutable_unchecked<2>();
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) a(y, x) = g.passable(g.id(x, y));
  return out;
}

int32_t cell_of(const Grid& g, int x, int y) {
  if (!g.inside(x, y))
    throw Error(fmt::format("cell ({},{}) is outside the {}x{} map", x, y, g.width(), g.height()));
  return g.id(x, y);
}

void check_id(const Grid& g, int32_t c) {
  if (c < 0 || c >= g.size())
    throw Error(fmt::format("cell id {} is outside the {}x{} map", c, g.width(), g.height()));
}

py::array_t<int32_t> entries_xy(const Scenario& s, bool goals) {
  py::array_t<int32_t> out({py::ssize_t(s.entries.size()), py::ssize_t(2)});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < s.entries.size(); ++i) {
    const auto& e = s.entries[i];
    a(py::ssize_t(i), 0) = goals ? e.gx : e.sx;
    a(py::ssize_t(i), 1) = goals ? e.gy : e.sy;
  }
  return out;
}

InstanceView make_instance(py::handle map, py::handle scen, int agents) {
  MapView mv = py::isinstance<MapView>(map) ? map.cast<MapView>() : load_map(map);
  Scenario sc =
      py::isinstance<Scenario>(scen) ? scen.cast<Scenario>() : Scenario::load(path_text(scen));
  Instance inst = Instance::from_scenario(mv.grid, sc, agents);
  inst.map_path = mv.path;
  return InstanceView{std::make_shared<const Instance>(std::move(inst))};
}

py::array_t<int32_t> cell_array(const Config& c) {
  py::array_t<int32_t> out(py::ssize_t(c.size()));
  std::copy(c.begin(), c.end(), out.mutable_data());
  return out;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<MapView>(m, "Map", "A MovingAI grid map (load_map). Cells are ids y * width + x.")
      .def_property_readonly("width", [](const MapView& v) { return v.grid->width(); })
      .def_property_readonly("height", [](const MapView& v) { return v.grid->height(); })
      .def_property_readonly(
          "name", [](const MapView& v) { return v.grid->name(); },
          "the file's stem, e.g. 'random-32-32-10'")
      .def_property_readonly("path", [](const MapView& v) { return v.path; })
      .def_property_readonly("num_cells", [](const MapView& v) { return v.grid->size(); })
      .def_property_readonly("num_passable",
                             [](const MapView& v) { return v.grid->num_passable(); })
      .def_property_readonly(
          "passable", [](const MapView& v) { return passable_array(*v.grid); },
          "bool array (height, width): passable[y, x]")
      .def(
          "cell", [](const MapView& v, int x, int y) { return cell_of(*v.grid, x, y); },
          py::arg("x"), py::arg("y"), "the id of cell (x, y)")
      .def(
          "xy",
          [](const MapView& v, int32_t c) {
            check_id(*v.grid, c);
            return py::make_tuple(v.grid->x(c), v.grid->y(c));
          },
          py::arg("cell"), "(x, y) of a cell id")
      .def(
          "is_passable",
          [](const MapView& v, int32_t c) {
            check_id(*v.grid, c);
            return v.grid->passable(c);
          },
          py::arg("cell"))
      .def(
          "neighbors",
          [](const MapView& v, int32_t c) {
            check_id(*v.grid, c);
            const auto n = v.grid->neighbors(c);
            return std::vector<int32_t>(n.begin(), n.end());
          },
          py::arg("cell"), "passable 4-neighbours of a cell id (up, left, right, down)")
      .def(
          "cells",
          [](const MapView& v, py::handle xy) {
            return cell_array(cells_from_python(*v.grid, xy, "xy"));
          },
          py::arg("xy"), "(n, 2) array of (x, y) -> (n,) array of cell ids")
      .def(
          "coords",
          [](const MapView& v, py::handle cells) {
            return xy_array(*v.grid, cells_from_python(*v.grid, cells, "cells"));
          },
          py::arg("cells"), "(n,) array of cell ids -> (n, 2) array of (x, y)")
      .def("__repr__", [](const MapView& v) {
        return fmt::format("<mapfbench.Map '{}' {}x{}>", v.grid->name(), v.grid->width(),
                           v.grid->height());
      });

  py::class_<Scenario>(m, "Scenario", "A MovingAI .scen file (load_scenario)")
      .def_property_readonly("path", [](const Scenario& s) { return s.source; })
      .def("__len__", [](const Scenario& s) { return s.entries.size(); })
      .def_property_readonly(
          "starts", [](const Scenario& s) { return entries_xy(s, false); },
          "(K, 2) array of start (x, y)")
      .def_property_readonly(
          "goals", [](const Scenario& s) { return entries_xy(s, true); },
          "(K, 2) array of goal (x, y)")
      .def_property_readonly("optimal",
                             [](const Scenario& s) {
                               std::vector<double> v;
                               for (const auto& e : s.entries) v.push_back(e.optimal);
                               return v;
                             })
      .def_property_readonly(
          "map_name",
          [](const Scenario& s) { return s.entries.empty() ? std::string() : s.entries[0].map; })
      .def("__repr__", [](const Scenario& s) {
        return fmt::format("<mapfbench.Scenario '{}' {} agents>", s.source, s.entries.size());
      });

  py::class_<InstanceView>(m, "Instance",
                           "A MAPF instance: a map and the first `agents` lines of a scenario")
      .def(py::init(&make_instance), py::arg("map"), py::arg("scen"), py::arg("agents"),
           "map: a Map or a .map path; scen: a Scenario or a .scen path")
      .def_property_readonly("map",
                             [](const InstanceView& v) {
                               return MapView{v.instance->grid, v.instance->map_path};
                             })
      .def_property_readonly("map_path", [](const InstanceView& v) { return v.instance->map_path; })
      .def_property_readonly("scen_path",
                             [](const InstanceView& v) { return v.instance->scen_path; })
      .def_property_readonly("num_agents",
                             [](const InstanceView& v) { return v.instance->num_agents(); })
      .def("__len__", [](const InstanceView& v) { return v.instance->num_agents(); })
      .def_property_readonly(
          "starts",
          [](const InstanceView& v) { return xy_array(*v.instance->grid, v.instance->starts); },
          "(N, 2) array of start (x, y)")
      .def_property_readonly(
          "goals",
          [](const InstanceView& v) { return xy_array(*v.instance->grid, v.instance->goals); },
          "(N, 2) array of goal (x, y)")
      .def_property_readonly("start_cells",
                             [](const InstanceView& v) { return cell_array(v.instance->starts); })
      .def_property_readonly("goal_cells",
                             [](const InstanceView& v) { return cell_array(v.instance->goals); })
      .def("__repr__", [](const InstanceView& v) {
        return fmt::format("<mapfbench.Instance '{}' '{}' {} agents>", v.instance->grid->name(),
                           std::filesystem::path(v.instance->scen_path).filename().string(),
                           v.instance->num_agents());
      });

  py::class_<Violation>(m, "Violation", "The first violation the validator found, in time order")
      .def_property_readonly(
          "kind", [](const Violation& v) { return to_string(v.kind); },
          "vertex_conflict, swap_conflict, jump, blocked_cell, wrong_start, ...")
      .def_readonly("timestep", &Violation::timestep)
      .def_readonly("agent", &Violation::agent)
      .def_readonly("other", &Violation::other, "the second agent of a conflict, else -1")
      .def_readonly("message", &Violation::message)
      .def("__repr__", [](const Violation& v) {
        return fmt::format("<mapfbench.Violation {} at t={}: {}>", to_string(v.kind), v.timestep,
                           v.message);
      });

  m.def("load_map", &load_map, py::arg("path"), "Reads a MovingAI .map file");
  m.def(
      "load_scenario", [](py::handle path) { return Scenario::load(path_text(path)); },
      py::arg("path"), "Reads a MovingAI .scen file");

  m.def(
      "_find_violation",
      [](const InstanceView& v, py::handle solution) -> std::optional<Violation> {
        const Solution s = solution_from_python(*v.instance->grid, solution);
        return validate(*v.instance, s);
      },
      py::arg("instance"), py::arg("solution"));
  m.def(
      "_metrics",
      [](const InstanceView& v, py::handle solution) {
        const Solution s = solution_from_python(*v.instance->grid, solution);
        const Metrics mt = compute_metrics(*v.instance, s);
        py::dict out;
        out["soc"] = mt.soc;
        out["soc_lb"] = mt.soc_lb;
        out["makespan"] = mt.makespan;
        out["makespan_lb"] = mt.makespan_lb;
        out["sub_optimality"] = mt.sub_optimality();
        return out;
      },
      py::arg("instance"), py::arg("solution"));
}

}  // namespace mapfbench::python
