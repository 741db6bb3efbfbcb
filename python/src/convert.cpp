// Conversions between mapfbench's JSON, YAML parameters and cell arrays and Python objects.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "bindings.hpp"
#include "mapfbench/error.hpp"

namespace mapfbench::python {

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
    case Json::value_t::discarded:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<uint64_t>());
    case Json::value_t::number_float:
      return py::float_(j.get<double>());
    case Json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return out;
    }
    case Json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    case Json::value_t::binary:
      break;
  }
  throw Error("internal: a JSON value of an unsupported kind");
}

namespace {

py::object borrow(py::handle h) { return py::reinterpret_borrow<py::object>(h); }

bool is_integral(py::handle obj) {
  static const py::object integral = py::module_::import("numbers").attr("Integral");
  return py::isinstance(obj, integral);
}

bool is_real(py::handle obj) {
  static const py::object real = py::module_::import("numbers").attr("Real");
  return py::isinstance(obj, real);
}

bool is_bool(py::handle obj) {
  if (py::isinstance<py::bool_>(obj)) return true;
  // numpy.bool_ is neither bool nor numbers.Integral.
  const std::string type = py::str(py::type::handle_of(obj).attr("__name__"));
  return type == "bool_";
}

}  // namespace

Json to_json(py::handle obj, const std::string& what) {
  if (obj.is_none()) return nullptr;
  if (is_bool(obj)) return obj.cast<bool>();
  if (is_integral(obj)) return py::int_(borrow(obj)).cast<int64_t>();
  if (is_real(obj)) return py::float_(borrow(obj)).cast<double>();
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  if (py::isinstance<py::dict>(obj)) {
    Json out = Json::object();
    for (const auto& [k, v] : obj.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw Error(
            fmt::format("{}: keys must be strings, got {}", what, std::string(py::repr(k))));
      const std::string key = k.cast<std::string>();
      out[key] = to_json(v, what + "['" + key + "']");
    }
    return out;
  }
  if (py::isinstance<py::sequence>(obj) || py::hasattr(obj, "tolist")) {
    py::object seq =
        py::hasattr(obj, "tolist") ? obj.attr("tolist")() : py::reinterpret_borrow<py::object>(obj);
    if (!py::isinstance<py::sequence>(seq)) return to_json(seq, what);
    Json out = Json::array();
    size_t i = 0;
    for (const auto& v : seq) out.push_back(to_json(v, fmt::format("{}[{}]", what, i++)));
    return out;
  }
  throw Error(fmt::format("{}: cannot be written as JSON ({})", what,
                          std::string(py::str(py::type::handle_of(obj).attr("__name__")))));
}

namespace {

std::string scalar_text(py::handle v, const std::string& source) {
  if (is_bool(v)) return v.cast<bool>() ? "true" : "false";
  if (is_integral(v)) return py::str(py::int_(borrow(v))).cast<std::string>();
  if (is_real(v)) {
    const double d = py::float_(borrow(v)).cast<double>();
    // repr() is the shortest text that reads back as the same double; YAML spells infinity
    // and NaN its own way.
    if (std::isnan(d)) return ".nan";
    if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
    return py::repr(py::float_(d)).cast<std::string>();
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw Error(
      fmt::format("{}: a parameter value must be a bool, int, float, str or a list of them, "
                  "got {}",
                  source, std::string(py::str(py::type::handle_of(v).attr("__name__")))));
}

YAML::Node yaml_value(py::handle v, const std::string& source) {
  if (v.is_none()) throw Error(source + ": None is not a parameter value (leave the key out)");
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& item : v) seq.push_back(YAML::Node(scalar_text(item, source)));
    return seq;
  }
  // A string is kept as written; `--set` parses its text as YAML, and the Params reader does
  // the same for a scalar node, so "10" and 10 read alike as an int.
  return YAML::Node(scalar_text(v, source));
}

void flatten(py::handle obj, const std::string& prefix,
             std::vector<std::pair<std::string, YAML::Node>>& out,
             std::vector<std::string>& sources) {
  for (const auto& [k, v] : obj.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k))
      throw Error(fmt::format("params: keys must be strings, got {}", std::string(py::repr(k))));
    const std::string key = prefix + k.cast<std::string>();
    if (py::isinstance<py::dict>(v)) {
      flatten(v, key + ".", out, sources);
      continue;
    }
    const std::string source = "params['" + key + "']";
    out.emplace_back(key, yaml_value(v, source));
    sources.push_back(source);
  }
}

}  // namespace

void params_from_python(py::handle params, std::vector<std::pair<std::string, YAML::Node>>& out,
                        std::vector<std::string>& sources) {
  if (params.is_none()) return;
  if (!py::isinstance<py::dict>(params))
    throw Error(fmt::format("params must be a dict, got {}",
                            std::string(py::str(py::type::handle_of(params).attr("__name__")))));
  flatten(params, "", out, sources);
}

py::array_t<int32_t> xy_array(const Grid& grid, const Config& cells) {
  py::array_t<int32_t> out({py::ssize_t(cells.size()), py::ssize_t(2)});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < cells.size(); ++i) {
    a(py::ssize_t(i), 0) = grid.x(cells[i]);
    a(py::ssize_t(i), 1) = grid.y(cells[i]);
  }
  return out;
}

py::array_t<int32_t> solution_array(const Grid& grid, const Solution& solution) {
  const py::ssize_t n = solution.empty() ? 0 : py::ssize_t(solution[0].size());
  py::array_t<int32_t> out({py::ssize_t(solution.size()), n, py::ssize_t(2)});
  auto a = out.mutable_unchecked<3>();
  for (size_t t = 0; t < solution.size(); ++t)
    for (py::ssize_t i = 0; i < n; ++i) {
      const int32_t c = solution[t][size_t(i)];
      a(py::ssize_t(t), i, 0) = grid.x(c);
      a(py::ssize_t(t), i, 1) = grid.y(c);
    }
  return out;
}

namespace {

using IntArray = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

IntArray as_int_array(py::handle obj, const std::string& what) {
  const py::object np = py::module_::import("numpy");
  py::object arr = np.attr("asarray")(obj);
  const std::string kind = py::str(arr.attr("dtype").attr("kind"));
  if (kind != "i" && kind != "u" && !(kind == "f" && py::int_(arr.attr("size")).cast<int>() == 0))
    throw Error(fmt::format("{}: expected integer cells or coordinates, got an array of dtype {}",
                            what, std::string(py::str(arr.attr("dtype")))));
  return arr.cast<IntArray>();
}

int32_t checked_cell(const Grid& grid, int64_t x, int64_t y, const std::string& what) {
  if (!grid.inside(int(x), int(y)) || x != int64_t(int(x)) || y != int64_t(int(y)))
    throw Error(fmt::format("{}: cell ({},{}) is outside the {}x{} map", what, x, y, grid.width(),
                            grid.height()));
  return grid.id(int(x), int(y));
}

int32_t checked_id(const Grid& grid, int64_t c, const std::string& what) {
  if (c < 0 || c >= grid.size())
    throw Error(fmt::format("{}: cell id {} is outside the {}x{} map", what, c, grid.width(),
                            grid.height()));
  return int32_t(c);
}

}  // namespace

Config cells_from_python(const Grid& grid, py::handle obj, const std::string& what) {
  const IntArray a = as_int_array(obj, what);
  Config out;
  if (a.ndim() == 1) {
    auto v = a.unchecked<1>();
    out.resize(size_t(v.shape(0)));
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
      out[size_t(i)] = checked_id(grid, v(i), fmt::format("{}[{}]", what, i));
    return out;
  }
  if (a.ndim() == 2 && a.shape(1) == 2) {
    auto v = a.unchecked<2>();
    out.resize(size_t(v.shape(0)));
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
      out[size_t(i)] = checked_cell(grid, v(i, 0), v(i, 1), fmt::format("{}[{}]", what, i));
    return out;
  }
  throw Error(fmt::format("{}: expected shape (N,) of cell ids or (N, 2) of (x, y), got {}", what,
                          std::string(py::str(a.attr("shape")))));
}

Solution solution_from_python(const Grid& grid, py::handle obj) {
  const IntArray a = as_int_array(obj, "solution");
  Solution out;
  if (a.ndim() == 3 && a.shape(2) == 2) {
    auto v = a.unchecked<3>();
    out.assign(size_t(v.shape(0)), Config(size_t(v.shape(1))));
    for (py::ssize_t t = 0; t < v.shape(0); ++t)
      for (py::ssize_t i = 0; i < v.shape(1); ++i)
        out[size_t(t)][size_t(i)] =
            checked_cell(grid, v(t, i, 0), v(t, i, 1), fmt::format("solution[{}, {}]", t, i));
    return out;
  }
  if (a.ndim() == 2) {
    auto v = a.unchecked<2>();
    out.assign(size_t(v.shape(0)), Config(size_t(v.shape(1))));
    for (py::ssize_t t = 0; t < v.shape(0); ++t)
      for (py::ssize_t i = 0; i < v.shape(1); ++i)
        out[size_t(t)][size_t(i)] =
            checked_id(grid, v(t, i), fmt::format("solution[{}, {}]", t, i));
    return out;
  }
  throw Error(
      fmt::format("solution: expected shape (T, N, 2) of (x, y) or (T, N) of cell ids, got {}",
                  std::string(py::str(a.attr("shape")))));
}

}  // namespace mapfbench::python
