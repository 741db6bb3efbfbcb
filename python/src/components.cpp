// Components written in Python: an FHHF grouper, resolver or congestion module, or an online
// planner, registered at run time under a name and then chosen like any C++ component (params,
// sweeps, the record's `components`).
//
// Threads: FHHF calls its resolver concurrently for disjoint groups on TBB workers. Every call
// into a Python component takes that component object's mutex first and the GIL second, so its
// calls never overlap, not even across the interpreter's thread switches; the mutex is always
// taken without the GIL, so the order cannot deadlock. A component whose result depends only on
// its arguments (as every FHHF stage must, for the thread-count determinism) gives the same
// solution at any thread count. Python exceptions become mapfbench errors naming the component.
//
// Lifetime: the registry keeps the Python factory; every registration from Python is removed
// before the interpreter finalizes (mapfbench/__init__.py registers _unregister_all at exit).
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "bindings.hpp"
#include "mapfbench/error.hpp"
#include "mapfbench/online_planner.hpp"
#include "mapfbench/param_range.hpp"
#include "mapfbench/params.hpp"
#include "mapfbench/registry.hpp"
#include "planners/fhhf/conflict_resolver.hpp"
#include "planners/fhhf/congestion_module.hpp"
#include "planners/fhhf/grouper.hpp"

namespace mapfbench::python {

namespace {

PyObject* g_error_type = nullptr;  // mapfbench.Error, set by bind_components

// A Python object that C++ may hold and drop on any thread: it takes the GIL to let go.
class PyRef {
 public:
  explicit PyRef(py::object o) : o_(std::move(o)) {}
  ~PyRef() {
    if (!o_) return;
    if (!Py_IsInitialized()) {
      o_.release();  // the interpreter is gone: leak rather than touch it
      return;
    }
    py::gil_scoped_acquire gil;
    o_ = py::object();
  }
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;
  const py::object& get() const { return o_; }

 private:
  py::object o_;
};

// A mapfbench.Error raised by the component keeps its own message (it is the component's
// message to the user, as a C++ component's Error is); anything else is named with its type
// and traceback.
[[noreturn]] void rethrow(const std::string& what, const py::error_already_set& e) {
  if (g_error_type != nullptr && e.matches(g_error_type))
    throw Error(py::str(e.value()).cast<std::string>());
  throw Error(what + ": " + e.what());
}

// One Python component object and the serialization of its calls.
class PyComponent {
 public:
  PyComponent(py::object obj, std::string what)
      : obj_(std::make_unique<PyRef>(std::move(obj))), what_(std::move(what)) {}

  template <class F>
  void call(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    py::gil_scoped_acquire gil;
    try {
      f(obj_->get());
    } catch (const py::error_already_set& e) {
      rethrow(what_, e);
    } catch (const py::cast_error& e) {
      throw Error(what_ + ": " + e.what());
    }
  }
  const std::string& what() const { return what_; }

 private:
  std::unique_ptr<PyRef> obj_;
  std::string what_;
  std::mutex mutex_;
};

// ---------------------------------------------------------------------------------------------
// Views handed to Python for the length of one call. They point into the planner's state, so
// they go dead when the call returns; a component that keeps one gets an error, not a crash.

[[noreturn]] void dead_view(const char* what) {
  throw Error(
      fmt::format("this {} was valid only during the call that received it (copy what "
                  "you need to keep)",
                  what));
}

py::array_t<int32_t> int_array(std::span<const int32_t> v) {
  py::array_t<int32_t> out(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

struct StageView {
  const fhhf::StageContext* ctx = nullptr;
  std::shared_ptr<const Grid>* grid_cache = nullptr;  // the component's copy of the map

  const fhhf::StageContext& get() const {
    if (ctx == nullptr) dead_view("stage context");
    return *ctx;
  }
};

struct ReservationView {
  const kernels::HorizonReservationTable* table = nullptr;
  const kernels::HorizonReservationTable& get() const {
    if (table == nullptr) dead_view("reservation table");
    return *table;
  }
};

// Makes the view objects of one call and kills them when it ends.
class CallViews {
 public:
  CallViews(const fhhf::StageContext& ctx, std::shared_ptr<const Grid>& grid_cache) {
    stage_ = py::cast(StageView{&ctx, &grid_cache});
  }
  py::object reservations(const kernels::HorizonReservationTable& table) {
    reservations_ = py::cast(ReservationView{&table});
    return reservations_;
  }
  const py::object& stage() const { return stage_; }
  ~CallViews() {
    if (stage_) stage_.cast<StageView*>()->ctx = nullptr;
    if (reservations_) reservations_.cast<ReservationView*>()->table = nullptr;
  }
  CallViews(const CallViews&) = delete;
  CallViews& operator=(const CallViews&) = delete;

 private:
  py::object stage_, reservations_;
};

int32_t dist_of(const fhhf::StageContext& ctx, int agent, int32_t cell) {
  if (agent < 0 || size_t(agent) >= ctx.goals.size())
    throw Error(fmt::format("agent {} out of range (0..{})", agent, ctx.goals.size() - 1));
  if (cell < 0 || cell >= ctx.grid->size())
    throw Error(fmt::format("cell id {} is outside the {}x{} map", cell, ctx.grid->width(),
                            ctx.grid->height()));
  return ctx.dist->get(agent, cell);
}

// ---------------------------------------------------------------------------------------------
// Results from Python, checked before FHHF uses them.

using Cells = py::array_t<int32_t, py::array::c_style | py::array::forcecast>;

Cells as_cells(const py::object& obj, const std::string& what, const char* method) {
  try {
    return obj.cast<Cells>();
  } catch (const py::cast_error&) {
    throw Error(fmt::format("{}: {}() must return an array of cell ids, got {}", what, method,
                            std::string(py::str(py::type::handle_of(obj).attr("__name__")))));
  }
}

class GrouperAdapter final : public fhhf::Grouper {
 public:
  explicit GrouperAdapter(std::unique_ptr<PyComponent> py) : py_(std::move(py)) {}

  void group(const fhhf::StageContext& ctx, std::span<const int> agents,
             std::span<const std::pair<int, int>> conflicts, fhhf::GroupList& out) override {
    if (agents.empty()) {  // most timesteps once the agents spread out: no call needed
      out.clear();
      return;
    }
    members_.clear();
    offsets_.clear();
    py_->call([&](const py::object& obj) {
      CallViews views(ctx, grid_);
      py::array_t<int32_t> a(py::ssize_t(agents.size()));
      std::copy(agents.begin(), agents.end(), a.mutable_data());
      py::array_t<int32_t> c({py::ssize_t(conflicts.size()), py::ssize_t(2)});
      auto cv = c.mutable_unchecked<2>();
      for (size_t i = 0; i < conflicts.size(); ++i) {
        cv(py::ssize_t(i), 0) = conflicts[i].first;
        cv(py::ssize_t(i), 1) = conflicts[i].second;
      }
      py::tuple r = obj.attr("_mapfbench_group")(views.stage(), a, c);
      const Cells members = as_cells(r[0], py_->what(), "group");
      const Cells offsets = as_cells(r[1], py_->what(), "group");
      members_.assign(members.data(), members.data() + members.size());
      offsets_.assign(offsets.data(), offsets.data() + offsets.size());
    });
    check_and_write(agents, out);
  }

 private:
  // The groups must partition `agents`; they are written in the order every grouper promises
  // (members ascending, groups by smallest member), whatever order Python gave.
  void check_and_write(std::span<const int> agents, fhhf::GroupList& out) {
    const std::string& what = py_->what();
    if (offsets_.empty() || offsets_.front() != 0 || offsets_.back() != int32_t(members_.size()))
      throw Error(what + ": internal: malformed group offsets");
    std::unordered_map<int32_t, int> index;  // agent -> group
    for (size_t g = 0; g + 1 < offsets_.size(); ++g) {
      if (offsets_[g + 1] <= offsets_[g]) throw Error(what + ": group() returned an empty group");
      for (int32_t i = offsets_[g]; i < offsets_[g + 1]; ++i) {
        const int32_t a = members_[size_t(i)];
        if (!std::binary_search(agents.begin(), agents.end(), a))
          throw Error(
              fmt::format("{}: group() returned agent {}, which is not among the agents "
                          "to group",
                          what, a));
        if (!index.emplace(a, int(g)).second)
          throw Error(fmt::format("{}: group() put agent {} in two groups", what, a));
      }
    }
    if (index.size() != agents.size())
      for (int a : agents)
        if (!index.count(a))
          throw Error(fmt::format("{}: group() left agent {} out of every group", what, a));
    // Smallest member of each group, then groups in that order.
    std::vector<int> first(offsets_.size() - 1, std::numeric_limits<int>::max());
    for (int a : agents) first[size_t(index[a])] = std::min(first[size_t(index[a])], a);
    std::vector<int> order(first.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int x, int y) { return first[size_t(x)] < first[size_t(y)]; });
    std::vector<int> rank(order.size());
    for (size_t r = 0; r < order.size(); ++r) rank[size_t(order[r])] = int(r);
    out.assign(agents, [&](int i) { return rank[size_t(index[agents[size_t(i)]])]; });
  }

  std::unique_ptr<PyComponent> py_;
  std::shared_ptr<const Grid> grid_;
  std::vector<int32_t> members_, offsets_;
};

class ResolverAdapter final : public fhhf::ConflictResolver {
 public:
  explicit ResolverAdapter(std::unique_ptr<PyComponent> py) : py_(std::move(py)) {}

  bool resolve(const fhhf::StageContext& ctx, std::span<const int> group,
               const kernels::HorizonReservationTable& committed, fhhf::PathTable& paths) override {
    bool ok = false;
    py_->call([&](const py::object& obj) {
      CallViews views(ctx, grid_);
      py::array_t<int32_t> g(py::ssize_t(group.size()));
      std::copy(group.begin(), group.end(), g.mutable_data());
      py::object r =
          obj.attr("_mapfbench_resolve")(views.stage(), g, views.reservations(committed));
      if (r.is_none()) return;
      const Cells cells = as_cells(r, py_->what(), "resolve");
      check(ctx, group, committed, cells);
      auto v = cells.unchecked<2>();
      for (size_t i = 0; i < group.size(); ++i) {
        auto row = paths.row(group[i]);
        for (int k = 0; k <= ctx.horizon; ++k) row[size_t(k)] = v(py::ssize_t(i), k);
      }
      ok = true;
    });
    return ok;
  }

 private:
  // A resolver's paths must be what FHHF would commit: from the current cells, unit moves over
  // passable cells, no conflict with the committed agents or among the group. FHHF's final
  // step check would catch a bad path only as a fallback; here the author learns which.
  void check(const fhhf::StageContext& ctx, std::span<const int> group,
             const kernels::HorizonReservationTable& committed, const Cells& cells) const {
    const std::string& what = py_->what();
    const Grid& g = *ctx.grid;
    const int w = ctx.horizon + 1;
    if (cells.ndim() != 2 || cells.shape(0) != py::ssize_t(group.size()) || cells.shape(1) != w)
      throw Error(
          fmt::format("{}: resolve() must return shape ({}, {}) (one row of H + 1 cells "
                      "per group member), got {}",
                      what, group.size(), w, std::string(py::str(cells.attr("shape")))));
    auto v = cells.unchecked<2>();
    auto xy = [&](int32_t c) { return fmt::format("({},{})", g.x(c), g.y(c)); };
    for (size_t i = 0; i < group.size(); ++i) {
      const int a = group[i];
      if (v(py::ssize_t(i), 0) != ctx.current[size_t(a)])
        throw Error(
            fmt::format("{}: the path of agent {} starts at cell {}, not at its current "
                        "cell {}",
                        what, a, v(py::ssize_t(i), 0), ctx.current[size_t(a)]));
      for (int k = 1; k < w; ++k) {
        const int32_t from = v(py::ssize_t(i), k - 1), to = v(py::ssize_t(i), k);
        if (to < 0 || to >= g.size() || !g.passable(to))
          throw Error(fmt::format("{}: agent {} is on a blocked or out-of-map cell {} at offset {}",
                                  what, a, to, k));
        if (from != to && !g.adjacent(from, to))
          throw Error(fmt::format("{}: agent {} jumps from {} to {} at offset {}", what, a,
                                  xy(from), xy(to), k));
        if (!committed.move_allowed(from, to, k))
          throw Error(
              fmt::format("{}: agent {} moving {} -> {} at offset {} collides with a "
                          "committed agent",
                          what, a, xy(from), xy(to), k));
      }
    }
    std::unordered_map<int32_t, int> before, now;
    for (size_t i = 0; i < group.size(); ++i) before[v(py::ssize_t(i), 0)] = int(i);
    for (int k = 1; k < w; ++k) {
      now.clear();
      for (size_t i = 0; i < group.size(); ++i) {
        const int32_t to = v(py::ssize_t(i), k), from = v(py::ssize_t(i), k - 1);
        if (auto [it, fresh] = now.emplace(to, int(i)); !fresh)
          throw Error(fmt::format("{}: agents {} and {} are both at {} at offset {}", what,
                                  group[size_t(it->second)], group[i], xy(to), k));
        auto j = before.find(to);
        if (from != to && j != before.end() && j->second != int(i) &&
            v(py::ssize_t(j->second), k) == from)
          throw Error(fmt::format("{}: agents {} and {} swap {} <-> {} at offset {}", what,
                                  group[size_t(j->second)], group[i], xy(from), xy(to), k));
      }
      std::swap(before, now);
    }
  }

  std::unique_ptr<PyComponent> py_;
  std::shared_ptr<const Grid> grid_;
};

class CongestionAdapter final : public fhhf::CongestionModule {
 public:
  explicit CongestionAdapter(std::unique_ptr<PyComponent> py) : py_(std::move(py)) {}

  bool enlarge(const fhhf::StageContext& ctx, int round, std::vector<int>& group,
               std::span<const uint8_t> committed, const fhhf::PathTable& paths) override {
    bool ok = false;
    py_->call([&](const py::object& obj) {
      CallViews views(ctx, grid_);
      py::array_t<int32_t> g(py::ssize_t(group.size()));
      std::copy(group.begin(), group.end(), g.mutable_data());
      py::array_t<bool> mask(py::ssize_t(committed.size()));
      std::copy(committed.begin(), committed.end(), mask.mutable_data());
      const int w = paths.horizon() + 1;
      py::array_t<int32_t> rows({py::ssize_t(paths.agents()), py::ssize_t(w)});
      for (int a = 0; a < paths.agents(); ++a)
        std::copy_n(paths.row(a).data(), w, rows.mutable_data(a, 0));
      py::object r = obj.attr("_mapfbench_enlarge")(views.stage(), round, g, mask, rows);
      if (r.is_none()) return;
      const Cells cells = as_cells(r, py_->what(), "enlarge");
      std::vector<int> grown(cells.data(), cells.data() + cells.size());
      check(group, grown, committed);
      group = std::move(grown);
      ok = true;
    });
    return ok;
  }

 private:
  void check(const std::vector<int>& group, const std::vector<int>& grown,
             std::span<const uint8_t> committed) const {
    const std::string& what = py_->what();
    for (size_t i = 0; i < grown.size(); ++i) {
      if (i > 0 && grown[i] <= grown[i - 1])
        throw Error(what + ": enlarge() must return the group in ascending order without repeats");
      if (grown[i] < 0 || size_t(grown[i]) >= committed.size())
        throw Error(fmt::format("{}: enlarge() returned agent {}, out of range", what, grown[i]));
    }
    for (int a : group)
      if (!std::binary_search(grown.begin(), grown.end(), a))
        throw Error(fmt::format("{}: enlarge() dropped agent {} from the group", what, a));
    for (int a : grown)
      if (!std::binary_search(group.begin(), group.end(), a) && !committed[size_t(a)])
        throw Error(fmt::format("{}: enlarge() added agent {}, which is not committed", what, a));
  }

  std::unique_ptr<PyComponent> py_;
  std::shared_ptr<const Grid> grid_;
};

class OnlinePlannerAdapter final : public OnlinePlanner {
 public:
  OnlinePlannerAdapter(std::unique_ptr<PyComponent> py, int max_steps, bool goal_changes)
      : py_(std::move(py)), max_steps_(max_steps), goal_changes_(goal_changes) {}

  // A Python planner that defines set_goals(goals) runs lifelong MAPF.
  Capabilities capabilities() const override {
    Capabilities c = OnlinePlanner::capabilities();
    c.goal_changes = goal_changes_;
    return c;
  }

  // Every agent's goal, changed or not, as (N,) cell ids: the Python side sees the same call the
  // harness makes to a C++ planner.
  void set_goals(std::span<const int32_t> goals) override {
    if (!goal_changes_) {
      OnlinePlanner::set_goals(goals);
      return;
    }
    if (goals.size() != goals_.size())
      throw Error(fmt::format("{}: set_goals() with {} goals for {} agents", py_->what(),
                              goals.size(), goals_.size()));
    goals_.assign(goals.begin(), goals.end());
    py_->call([&](const py::object& obj) { obj.attr("_mapfbench_set_goals")(int_array(goals)); });
  }

  void reset(const Instance& instance) override {
    grid_ = instance.grid;
    goals_ = instance.goals;
    current_ = instance.starts;
    t_ = 0;
    auto copy = std::make_shared<const Instance>(instance);
    py_->call([&](const py::object& obj) { obj.attr("_mapfbench_reset")(InstanceView{copy}); });
  }

  const Config& step(const Budget& budget) override {
    Config next;
    py_->call([&](const py::object& obj) {
      py::object r = obj.attr("_mapfbench_step")(budget.remaining_ms());
      next = cells_from_python(*grid_, r, fmt::format("{}: step() at t={}", py_->what(), t_));
    });
    if (next.size() != current_.size())
      throw Error(fmt::format("{}: step() at t={} returned {} cells for {} agents", py_->what(), t_,
                              next.size(), current_.size()));
    current_ = std::move(next);
    ++t_;
    return current_;
  }

  const Config& current() const override { return current_; }
  bool done() const override { return current_ == goals_; }
  int max_steps() const override { return max_steps_; }

  Json stats() const override {
    Json out = Json::object();
    py_->call([&](const py::object& obj) {
      out = to_json(obj.attr("_mapfbench_stats")(), py_->what() + ": stats()");
    });
    if (!out.is_object()) throw Error(py_->what() + ": stats() must return a dict");
    return out;
  }

 private:
  std::unique_ptr<PyComponent> py_;
  int max_steps_;
  bool goal_changes_;
  std::shared_ptr<const Grid> grid_;
  Config goals_, current_;
  int t_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Registration.

// What a Python factory sees of the parameters: get(key, default, doc) as a C++ component
// reads them, valid while the component is being built.
struct ParamsView {
  Params params;
  bool alive = true;

  Params& get() {
    if (!alive) dead_view("params object");
    return params;
  }
};

// A range from the keyword arguments of Params.get (at_least=, greater_than=, at_most=,
// less_than=), as a C++ component declares one.
template <class T>
std::optional<ParamRange<T>> range_of(const std::string& key, py::handle at_least,
                                      py::handle greater_than, py::handle at_most,
                                      py::handle less_than) {
  if (at_least.is_none() && greater_than.is_none() && at_most.is_none() && less_than.is_none())
    return std::nullopt;
  if (!at_least.is_none() && !greater_than.is_none())
    throw Error("parameter '" + key + "': give at_least or greater_than, not both");
  if (!at_most.is_none() && !less_than.is_none())
    throw Error("parameter '" + key + "': give at_most or less_than, not both");
  auto bound = [&](py::handle h) -> std::optional<T> {
    if (h.is_none()) return std::nullopt;
    return h.cast<T>();
  };
  const py::handle lo = at_least.is_none() ? greater_than : at_least;
  const py::handle hi = at_most.is_none() ? less_than : at_most;
  return ParamRange<T>::open(bound(lo), !greater_than.is_none(), bound(hi), !less_than.is_none());
}

py::object params_get(ParamsView& v, const std::string& key, py::handle def, const std::string& doc,
                      py::handle at_least, py::handle greater_than, py::handle at_most,
                      py::handle less_than) {
  Params& p = v.get();
  const bool ranged =
      !(at_least.is_none() && greater_than.is_none() && at_most.is_none() && less_than.is_none());
  if (py::isinstance<py::bool_>(def)) {
    if (ranged) throw Error(p.owner() + ": parameter '" + key + "': a bool takes no range");
    return py::bool_(p.get<bool>(key, def.cast<bool>(), doc));
  }
  if (py::isinstance<py::int_>(def)) {
    if (const auto r = range_of<int64_t>(key, at_least, greater_than, at_most, less_than))
      return py::int_(p.get<int64_t>(key, def.cast<int64_t>(), doc, *r));
    return py::int_(p.get<int64_t>(key, def.cast<int64_t>(), doc));
  }
  if (py::isinstance<py::float_>(def)) {
    if (const auto r = range_of<double>(key, at_least, greater_than, at_most, less_than))
      return py::float_(p.get<double>(key, def.cast<double>(), doc, *r));
    return py::float_(p.get<double>(key, def.cast<double>(), doc));
  }
  if (py::isinstance<py::str>(def)) {
    if (ranged) throw Error(p.owner() + ": parameter '" + key + "': a str takes no range");
    return py::str(p.get<std::string>(key, def.cast<std::string>(), doc));
  }
  throw Error(
      fmt::format("{}: the default of parameter '{}' must be a bool, int, float or str, "
                  "got {}",
                  p.owner(), key, std::string(py::str(py::type::handle_of(def).attr("__name__")))));
}

struct RegisteredKey {
  std::string role, name;
  bool operator<(const RegisteredKey& o) const {
    return std::tie(role, name) < std::tie(o.role, o.name);
  }
};

std::map<RegisteredKey, bool>& python_registrations() {
  static std::map<RegisteredKey, bool> all;
  return all;
}

template <class I, class Adapter>
typename Registry<I>::Factory make_factory(std::shared_ptr<PyRef> factory, std::string what) {
  return [factory, what](Params& params, const Context& ctx) -> std::unique_ptr<I> {
    py::gil_scoped_acquire gil;
    py::object view = py::cast(ParamsView{params});
    py::object obj;
    int max_steps = 0;
    bool goal_changes = false;
    try {
      obj = factory->get()(view, py::make_tuple(ctx.seed, ctx.threads));
      if constexpr (std::is_same_v<Adapter, OnlinePlannerAdapter>) {
        max_steps = obj.attr("_mapfbench_max_steps").cast<int>();
        goal_changes = obj.attr("_mapfbench_goal_changes").cast<bool>();
      }
    } catch (const py::error_already_set& e) {
      view.cast<ParamsView*>()->alive = false;
      rethrow(what, e);
    }
    view.cast<ParamsView*>()->alive = false;
    if constexpr (std::is_same_v<Adapter, OnlinePlannerAdapter>)
      return std::make_unique<Adapter>(std::make_unique<PyComponent>(obj, what), max_steps,
                                       goal_changes);
    else
      return std::make_unique<Adapter>(std::make_unique<PyComponent>(obj, what));
  };
}

void refuse_while_running(const std::string& verb) {
  if (active_runs() > 0)
    throw Error("cannot " + verb +
                " a component while a solve or a sweep is running in another thread");
}

template <class I, class Adapter>
void add(const std::string& role, const std::string& name, const std::string& doc,
         py::object factory) {
  auto ref = std::make_shared<PyRef>(std::move(factory));
  Registry<I>::instance().add(name, doc, make_factory<I, Adapter>(ref, role + " '" + name + "'"));
}

template <class I>
bool remove(const std::string& name) {
  return Registry<I>::instance().remove(name);
}

bool contains(const std::string& role, const std::string& name) {
  if (role == "planner") return Registry<Planner>::instance().contains(name);
  if (role == "grouper") return Registry<fhhf::Grouper>::instance().contains(name);
  if (role == "resolver") return Registry<fhhf::ConflictResolver>::instance().contains(name);
  if (role == "congestion") return Registry<fhhf::CongestionModule>::instance().contains(name);
  return false;
}

void check_role(const std::string& role) {
  if (role != "planner" && role != "grouper" && role != "resolver" && role != "congestion")
    throw Error("unknown role '" + role +
                "' for a Python component; available: congestion, grouper, planner, resolver");
}

void register_component(const std::string& role, const std::string& name, const std::string& doc,
                        py::object factory) {
  check_role(role);
  refuse_while_running("register");
  if (name.empty()) throw Error("a component needs a name");
  if (contains(role, name))
    throw Error(fmt::format("{} '{}' is already registered{}", role, name,
                            registered_from_python(role, name)
                                ? " (from Python; unregister it first, or pass replace=True)"
                                : " (a built-in component; choose another name)"));
  if (role == "planner")
    add<Planner, OnlinePlannerAdapter>(role, name, doc, std::move(factory));
  else if (role == "grouper")
    add<fhhf::Grouper, GrouperAdapter>(role, name, doc, std::move(factory));
  else if (role == "resolver")
    add<fhhf::ConflictResolver, ResolverAdapter>(role, name, doc, std::move(factory));
  else
    add<fhhf::CongestionModule, CongestionAdapter>(role, name, doc, std::move(factory));
  python_registrations()[{role, name}] = true;
}

bool unregister_component(const std::string& role, const std::string& name) {
  check_role(role);
  if (!registered_from_python(role, name)) {
    if (contains(role, name))
      throw Error(
          fmt::format("{} '{}' is a built-in component; only components registered from "
                      "Python can be unregistered",
                      role, name));
    return false;
  }
  refuse_while_running("unregister");
  if (role == "planner")
    remove<Planner>(name);
  else if (role == "grouper")
    remove<fhhf::Grouper>(name);
  else if (role == "resolver")
    remove<fhhf::ConflictResolver>(name);
  else
    remove<fhhf::CongestionModule>(name);
  python_registrations().erase({role, name});
  return true;
}

}  // namespace

bool registered_from_python(const std::string& role, const std::string& name) {
  return python_registrations().count({role, name}) > 0;
}

void bind_components(py::module_& m) {
  g_error_type = py::register_exception<Error>(m, "Error").ptr();

  py::class_<StageView>(m, "StageContext",
                        "What an FHHF stage sees of the current timestep (valid during the call)")
      .def_property_readonly("t", [](const StageView& v) { return v.get().t; })
      .def_property_readonly("horizon", [](const StageView& v) { return v.get().horizon; })
      .def_property_readonly("seed", [](const StageView& v) { return v.get().seed; })
      .def_property_readonly("num_agents", [](const StageView& v) { return v.get().goals.size(); })
      .def_property_readonly(
          "current", [](const StageView& v) { return int_array(v.get().current); },
          "(N,) cell ids of every agent at t")
      .def_property_readonly(
          "goals", [](const StageView& v) { return int_array(v.get().goals); },
          "(N,) goal cell ids")
      .def_property_readonly(
          "priority",
          [](const StageView& v) {
            const auto p = v.get().priority;
            py::array_t<double> out(py::ssize_t(p.size()));
            std::copy(p.begin(), p.end(), out.mutable_data());
            return out;
          },
          "(N,) PIBT priorities (higher plans first)")
      .def_property_readonly(
          "map",
          [](const StageView& v) {
            const fhhf::StageContext& ctx = v.get();
            if (!*v.grid_cache || v.grid_cache->get()->size() != ctx.grid->size())
              *v.grid_cache = std::make_shared<const Grid>(*ctx.grid);
            return MapView{*v.grid_cache, ""};
          },
          "the map (a Map)")
      .def(
          "dist",
          [](const StageView& v, int agent, int32_t cell) { return dist_of(v.get(), agent, cell); },
          py::arg("agent"), py::arg("cell"), "exact distance from a cell id to the agent's goal")
      .def(
          "neighbors",
          [](const StageView& v, int32_t cell) {
            const Grid& g = *v.get().grid;
            if (cell < 0 || cell >= g.size())
              throw Error(fmt::format("cell id {} is outside the map", cell));
            const auto n = g.neighbors(cell);
            return std::vector<int32_t>(n.begin(), n.end());
          },
          py::arg("cell"), "passable 4-neighbours of a cell id");

  py::class_<ReservationView>(m, "ReservationTable",
                              "The committed agents' H-step paths (valid during the call)")
      .def(
          "move_allowed",
          [](const ReservationView& v, int32_t from, int32_t to, int k) {
            return v.get().move_allowed(from, to, k);
          },
          py::arg("from_cell"), py::arg("to_cell"), py::arg("k"),
          "may an agent move from -> to arriving at offset k (1..H)?")
      .def(
          "occupant",
          [](const ReservationView& v, int32_t cell, int k) { return v.get().occupant(cell, k); },
          py::arg("cell"), py::arg("k"), "the committed agent at cell at offset k, or -1");

  py::class_<ParamsView>(m, "Params", "A component's parameters while it is being built")
      .def("get", &params_get, py::arg("key"), py::arg("default"), py::arg("doc") = "",
           py::kw_only(), py::arg("at_least") = py::none(), py::arg("greater_than") = py::none(),
           py::arg("at_most") = py::none(), py::arg("less_than") = py::none(),
           "the value of `key` (its type is the default's), recorded with the run; an int or "
           "float may declare its range (at_least=1, less_than=1.0, ...)")
      .def(
          "has", [](ParamsView& v, const std::string& key) { return v.get().has(key); },
          py::arg("key"))
      .def_property_readonly(
          "owner", [](ParamsView& v) { return v.get().owner(); },
          "who the parameters belong to, for messages (e.g. \"planner 'fhhf'\")");

  m.def("_register", &register_component, py::arg("role"), py::arg("name"), py::arg("doc"),
        py::arg("factory"));
  m.def("_unregister", &unregister_component, py::arg("role"), py::arg("name"));
  m.def("_registered_from_python", [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [k, v] : python_registrations()) out.emplace_back(k.role, k.name);
    return out;
  });
  m.def("_unregister_all", [] {
    // At exit with a run still going in another thread, the registrations stay: their Python
    // objects are then let go without the interpreter (PyRef), never touched after it.
    if (active_runs() > 0) return;
    const auto all = python_registrations();
    for (const auto& [k, v] : all) unregister_component(k.role, k.name);
  });
}

}  // namespace mapfbench::python
