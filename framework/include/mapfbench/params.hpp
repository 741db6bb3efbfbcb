// Typed parameters of a planner or component, read from YAML or `--set key=value`.
//
// Keys are flat and dotted: a nested YAML map {congestion: {name: enlarge, max_rounds: 3}} and
// the pair `congestion=enlarge`, `congestion.max_rounds=3` are the same parameters. A component
// reads its own keys with get<T>(key, default, doc[, range]), selects sub-components with
// component(), and hands them child(role). finish() then rejects every key nobody read, naming
// the component and the keys it accepts. Every value read, defaults included, is recorded for the
// result, and every parameter's type, default, range and doc for `mapfbench list`.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "mapfbench/error.hpp"
#include "mapfbench/json.hpp"
#include "mapfbench/param_range.hpp"

namespace mapfbench {

struct ParamSpec {
  std::string key;   // full dotted key
  std::string type;  // int | float | bool | string | component:<role>
  std::string default_value;
  std::string doc;
  std::string range;  // ">= 1", "in [0, 1]", ...; empty when every value of the type is accepted
};

// Per-name defaults a registration gives (key -> value, values written as for `--set`).
using ParamDefaults = std::vector<std::pair<std::string, std::string>>;

class Params {
 public:
  Params();  // empty: every get() returns its default
  // `owner` names the planner/component in messages (e.g. "planner 'fhhf'").
  static Params from_yaml(const YAML::Node& map, const std::string& owner,
                          const std::string& source = "");
  // Adds/overrides one value from `key=value` (value parsed as a YAML scalar).
  void set(const std::string& key, const std::string& value, const std::string& source = "--set");
  void set_node(const std::string& key, const YAML::Node& value, const std::string& source);

  template <class T>
  T get(const std::string& key, const T& default_value, const std::string& doc);
  // An int or float parameter that must lie in `range` (at_least(1), in_range(0.0, 1.0), ...);
  // a value outside it is an error naming the component, the key, the range and the source.
  template <class T>
  T get(const std::string& key, const T& default_value, const std::string& doc,
        const std::type_identity_t<ParamRange<T>>& range);
  // Like get<std::string> but the value names a component for `role`; recorded in components().
  std::string component(const std::string& role, const std::string& default_name,
                        const std::string& doc);
  // The sub-parameters of a role: keys "role.xxx" seen as "xxx", sharing this object's records.
  Params child(const std::string& role) const;

  // Replaces the defaults the code passes to get()/component() for these keys (relative to this
  // object's prefix) wherever no value is given; how one class is registered under several names.
  // The first default set for a key wins, so a planner's registered "grouper.radius" beats the
  // grouper's own registered defaults.
  void set_defaults(const ParamDefaults& defaults, const std::string& source);
  // Registered defaults that no get()/component() asked for (a misspelt key in a registration).
  std::vector<std::string> unused_defaults() const;

  // Throws Error for any key that no get()/component()/child() consumed.
  void finish() const;

  bool has(const std::string& key) const;
  const std::string& owner() const { return state_->owner; }
  // Resolved values (defaults included), flat dotted keys, in declaration order.
  Json resolved() const;
  // role -> component name, for every component() call.
  Json components() const;
  const std::vector<ParamSpec>& specs() const { return state_->specs; }

 private:
  struct Entry {
    YAML::Node value;
    std::string source;  // "file:line" or "--set"
    bool used = false;
  };
  struct State {
    std::string owner;
    std::map<std::string, Entry> values;
    std::map<std::string, Entry> defaults;  // registered per-name defaults, by full key
    std::vector<ParamSpec> specs;
    Json resolved = Json::object();
    Json components = Json::object();
  };
  std::string full(const std::string& key) const { return prefix_ + key; }
  Entry* find(const std::string& full_key) const;
  Entry* find_default(const std::string& full_key) const;
  template <class T>
  T read(const std::string& key, const T& default_value, const std::string& doc,
         const ParamRange<T>* range);
  template <class T>
  T convert(const std::string& full_key, const Entry& e, const ParamRange<T>* range) const;
  void record(const std::string& full_key, const std::string& type, const std::string& def,
              const std::string& doc, const std::string& range, const Json& value);
  [[noreturn]] void type_error(const std::string& full_key, const Entry& e,
                               const std::string& type) const;

  std::shared_ptr<State> state_;
  std::string prefix_;  // "" or "role." for children
};

// Flattens a YAML map into dotted keys (helper shared by the sweep).
void flatten_yaml(const YAML::Node& node, const std::string& prefix,
                  std::vector<std::pair<std::string, YAML::Node>>& out);

}  // namespace mapfbench
