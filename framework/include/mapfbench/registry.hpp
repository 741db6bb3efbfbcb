// Name -> factory registries, one per interface (planners, and each FHHF stage role). Each
// component registers itself with one MAPFBENCH_REGISTER line beside its class, and one class may
// be registered under several names with per-name defaults; the map is a function-local static,
// so registration order across files never matters.
#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/params.hpp"

namespace mapfbench {

// Per-run settings every component may need besides its parameters.
struct Context {
  uint64_t seed = 0;
  int threads = 1;
};

// Every Registry<I> enters itself here on first use, so `mapfbench list` and the docs can walk
// all roles without the framework knowing the FHHF stage interfaces.
struct RegistryIndex {
  using Describe = std::function<Json()>;
  struct Role {
    std::string role;
    Describe describe;
  };
  static std::vector<Role>& roles() {
    static std::vector<Role> all;
    return all;
  }
};

template <class Interface>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Interface>(Params&, const Context&)>;
  struct Entry {
    std::string doc;
    Factory factory;
    ParamDefaults defaults;  // this name's defaults, over the ones the class declares
  };

  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  bool add(const std::string& name, const std::string& doc, Factory factory,
           ParamDefaults defaults = {}) {
    if (!entries_.emplace(name, Entry{doc, std::move(factory), std::move(defaults)}).second)
      throw Error("duplicate registration of " + std::string(Interface::kRole) + " '" + name + "'");
    return true;
  }

  // Unregisters `name`; false when it was not registered. For components added at run time (the
  // Python bindings), which must leave before their interpreter does. Not while a planner is
  // being built from this registry.
  bool remove(const std::string& name) { return entries_.erase(name) > 0; }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
  }

  const std::string& doc(const std::string& name) const { return lookup(name).doc; }

  // Builds every component with default parameters and reports what each one declared; a
  // registered default for a key the component never reads is reported as an error.
  Json describe() const {
    Json out = Json::array();
    for (const auto& [name, e] : entries_) {
      Params p = Params::from_yaml(YAML::Node(), std::string(Interface::kRole) + " '" + name + "'");
      Json params = Json::array();
      try {
        p.set_defaults(e.defaults, defaults_source(name));
        auto obj = e.factory(p, Context{});
        if (const auto unused = p.unused_defaults(); !unused.empty())
          throw Error(defaults_source(name) + ": no parameter '" + unused.front() + "'");
        for (const auto& s : p.specs())
          params.push_back({{"key", s.key},
                            {"type", s.type},
                            {"default", s.default_value},
                            {"range", s.range},
                            {"doc", s.doc}});
      } catch (const std::exception& ex) {
        params = Json::array();
        params.push_back({{"key", "?"},
                          {"type", "?"},
                          {"default", "?"},
                          {"range", ""},
                          {"doc", std::string("cannot describe: ") + ex.what()}});
      }
      out.push_back({{"name", name}, {"doc", e.doc}, {"params", params}});
    }
    return out;
  }

  // Builds `name` from `params` (the caller calls params.finish() once the whole tree is built).
  std::unique_ptr<Interface> create(const std::string& name, Params& params,
                                    const Context& ctx) const {
    const Entry& e = lookup(name);
    params.set_defaults(e.defaults, defaults_source(name));
    return e.factory(params, ctx);
  }

 private:
  const Entry& lookup(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) {
      std::string list;
      for (const auto& [n, e] : entries_) list += (list.empty() ? "" : ", ") + n;
      throw Error("unknown " + std::string(Interface::kRole) + " '" + name +
                  "'; available: " + (list.empty() ? "(none)" : list));
    }
    return it->second;
  }
  static std::string defaults_source(const std::string& name) {
    return "the registered defaults of " + std::string(Interface::kRole) + " '" + name + "'";
  }
  Registry() {
    RegistryIndex::roles().push_back({Interface::kRole, [this] { return describe(); }});
  }
  std::map<std::string, Entry> entries_;
};

}  // namespace mapfbench

#define MAPFBENCH_CONCAT_INNER(a, b) a##b
#define MAPFBENCH_CONCAT(a, b) MAPFBENCH_CONCAT_INNER(a, b)

// MAPFBENCH_REGISTER(Interface, Class, "name", "one-line doc"[, {"key", "value"}...]): Class must
// have a constructor Class(mapfbench::Params&, const mapfbench::Context&) reading its parameters.
// The optional {key, value} pairs are this name's defaults (values written as for --set), used
// wherever the user gives no value; `mapfbench list` shows them. So one class serves several
// names, one line each:
//   MAPFBENCH_REGISTER(Planner, LacamPlanner, "lacam", "first solution")
//   MAPFBENCH_REGISTER(Planner, LacamPlanner, "lacam_star", "anytime", {"anytime", "true"})
#define MAPFBENCH_REGISTER(Interface, Class, name, doc, ...)                  \
  namespace {                                                                 \
  [[maybe_unused]] const bool MAPFBENCH_CONCAT(kRegistered_, __LINE__) =      \
      ::mapfbench::Registry<Interface>::instance().add(                       \
          name, doc,                                                          \
          [](::mapfbench::Params& p, const ::mapfbench::Context& c) {         \
            return std::unique_ptr<Interface>(std::make_unique<Class>(p, c)); \
          },                                                                  \
          ::mapfbench::ParamDefaults{__VA_ARGS__});                           \
  }
