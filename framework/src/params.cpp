// Typed parameter access over flat dotted keys, with unknown-key, wrong-type and out-of-range
// errors, and the per-name defaults of registrations.
#include "mapfbench/params.hpp"

#include <cstdint>
#include <type_traits>

namespace mapfbench {

namespace {

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "bool";
  else if constexpr (std::is_integral_v<T>)
    return "int";
  else if constexpr (std::is_floating_point_v<T>)
    return "float";
  else
    return "string";
}

// The type as an error message says it is expected: "an int", "a bool".
template <class T>
std::string expected_type() {
  const std::string t = type_name<T>();
  return (t == "int" ? "an " : "a ") + t;
}

std::string mark_of(const YAML::Node& node, const std::string& source) {
  if (source.empty()) return "";
  const auto m = node.Mark();
  return m.line >= 0 ? source + ":" + std::to_string(m.line + 1) : source;
}

template <class T>
std::string repr(const T& v) {
  if constexpr (std::is_same_v<T, bool>)
    return v ? "true" : "false";
  else if constexpr (std::is_arithmetic_v<T>)
    return Json(v).dump();
  else
    return v;
}

// A value from --set or a registration is a YAML scalar written as text.
YAML::Node scalar_node(const std::string& value) {
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception&) {
    node = YAML::Node(value);  // not YAML: keep it as a plain string
  }
  if (!node.IsDefined() || node.IsNull()) node = YAML::Node(value);
  return node;
}

}  // namespace

void flatten_yaml(const YAML::Node& node, const std::string& prefix,
                  std::vector<std::pair<std::string, YAML::Node>>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      flatten_yaml(kv.second, key + ".", out);
    } else {
      out.emplace_back(key, kv.second);
    }
  }
}

Params::Params() : state_(std::make_shared<State>()) { state_->owner = "parameters"; }

Params Params::from_yaml(const YAML::Node& map, const std::string& owner,
                         const std::string& source) {
  Params p;
  p.state_->owner = owner;
  if (!map || map.IsNull()) return p;
  if (!map.IsMap()) throw Error(mark_of(map, source) + ": " + owner + ": parameters must be a map");
  std::vector<std::pair<std::string, YAML::Node>> flat;
  flatten_yaml(map, "", flat);
  for (auto& [k, v] : flat) p.set_node(k, v, mark_of(v, source));
  return p;
}

void Params::set(const std::string& key, const std::string& value, const std::string& source) {
  set_node(key, scalar_node(value), source);
}

void Params::set_node(const std::string& key, const YAML::Node& value, const std::string& source) {
  // A nested component given as a map under its role: {name: x, k: v} means role=x, role.k=v.
  const std::string k = prefix_ + key;
  if (k.size() > 5 && k.compare(k.size() - 5, 5, ".name") == 0) {
    const std::string role = k.substr(0, k.size() - 5);
    if (state_->values.count(role))
      throw Error((source.empty() ? "" : source + ": ") + state_->owner + ": component '" + role +
                  "' given twice ('" + role + "' and '" + k + "')");
    state_->values[role] = Entry{value, source, false};
    return;
  }
  state_->values[k] = Entry{value, source, false};
}

Params::Entry* Params::find(const std::string& full_key) const {
  auto it = state_->values.find(full_key);
  return it == state_->values.end() ? nullptr : &it->second;
}

Params::Entry* Params::find_default(const std::string& full_key) const {
  auto it = state_->defaults.find(full_key);
  return it == state_->defaults.end() ? nullptr : &it->second;
}

void Params::set_defaults(const ParamDefaults& defaults, const std::string& source) {
  for (const auto& [key, value] : defaults)
    state_->defaults.emplace(full(key), Entry{scalar_node(value), source, false});
}

std::vector<std::string> Params::unused_defaults() const {
  std::vector<std::string> out;
  for (const auto& [k, e] : state_->defaults)
    if (!e.used) out.push_back(k);
  return out;
}

bool Params::has(const std::string& key) const { return find(full(key)) != nullptr; }

void Params::record(const std::string& full_key, const std::string& type, const std::string& def,
                    const std::string& doc, const std::string& range, const Json& value) {
  bool seen = false;
  for (auto& s : state_->specs)
    if (s.key == full_key) seen = true;
  if (!seen) state_->specs.push_back(ParamSpec{full_key, type, def, doc, range});
  state_->resolved[full_key] = value;
}

void Params::type_error(const std::string& full_key, const Entry& e,
                        const std::string& type) const {
  std::string got;
  if (e.value.IsScalar())
    got = "'" + e.value.Scalar() + "'";
  else if (e.value.IsSequence())
    got = "a list";
  else if (e.value.IsMap())
    got = "a map";
  else
    got = "nothing";
  throw Error((e.source.empty() ? "" : e.source + ": ") + state_->owner + ": parameter '" +
              full_key + "' expects " + type + ", got " + got);
}

template <class T>
T Params::convert(const std::string& full_key, const Entry& e, const ParamRange<T>* range) const {
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    const ParamRange<T> r = range ? *range : ParamRange<T>{};
    if (!e.value.IsScalar()) type_error(full_key, e, r.expects());
    const ParsedNumber<T> n = parse_number<T>(e.value.Scalar(), r);
    if (!n.error.empty())
      throw Error((e.source.empty() ? "" : e.source + ": ") + state_->owner + ": parameter '" +
                  full_key + "' " + n.error);
    return n.value;
  } else {
    if (!e.value.IsScalar()) type_error(full_key, e, expected_type<T>());
    try {
      return e.value.as<T>();
    } catch (const YAML::Exception&) {
      type_error(full_key, e, expected_type<T>());
    }
  }
}

template <class T>
T Params::read(const std::string& key, const T& code_default, const std::string& doc,
               const ParamRange<T>* range) {
  const std::string k = full(key);
  T default_value = code_default;
  if (Entry* d = find_default(k)) {
    d->used = true;
    default_value = convert<T>(k, *d, range);
  } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    // A default outside its own range is a bug in the component, reported like bad input.
    if (range && !range->contains(default_value))
      throw Error(state_->owner + ": the default of parameter '" + k + "' (" + repr(default_value) +
                  ") is outside its declared range (" + range->bounds() + ")");
  }
  T value = default_value;
  if (Entry* e = find(k)) {
    e->used = true;
    value = convert<T>(k, *e, range);
  }
  std::string bounds;
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
    if (range) bounds = range->bounds();
  record(k, type_name<T>(), repr(default_value), doc, bounds, Json(value));
  return value;
}

template <class T>
T Params::get(const std::string& key, const T& default_value, const std::string& doc) {
  return read<T>(key, default_value, doc, nullptr);
}

template <class T>
T Params::get(const std::string& key, const T& default_value, const std::string& doc,
              const std::type_identity_t<ParamRange<T>>& range) {
  return read<T>(key, default_value, doc, &range);
}

template bool Params::get<bool>(const std::string&, const bool&, const std::string&);
template int Params::get<int>(const std::string&, const int&, const std::string&);
template int64_t Params::get<int64_t>(const std::string&, const int64_t&, const std::string&);
template uint64_t Params::get<uint64_t>(const std::string&, const uint64_t&, const std::string&);
template double Params::get<double>(const std::string&, const double&, const std::string&);
template std::string Params::get<std::string>(const std::string&, const std::string&,
                                              const std::string&);
template int Params::get<int>(const std::string&, const int&, const std::string&,
                              const ParamRange<int>&);
template int64_t Params::get<int64_t>(const std::string&, const int64_t&, const std::string&,
                                      const ParamRange<int64_t>&);
template uint64_t Params::get<uint64_t>(const std::string&, const uint64_t&, const std::string&,
                                        const ParamRange<uint64_t>&);
template double Params::get<double>(const std::string&, const double&, const std::string&,
                                    const ParamRange<double>&);

std::string Params::component(const std::string& role, const std::string& default_name,
                              const std::string& doc) {
  const std::string k = full(role);
  std::string def = default_name;
  if (Entry* d = find_default(k)) {
    d->used = true;
    if (!d->value.IsScalar()) type_error(k, *d, "a component name");
    def = d->value.Scalar();
  }
  std::string name = def;
  if (Entry* e = find(k)) {
    e->used = true;
    if (!e->value.IsScalar()) type_error(k, *e, "a component name");
    name = e->value.Scalar();
  }
  record(k, "component:" + role, def, doc, "", Json(name));
  state_->components[k] = name;
  return name;
}

Params Params::child(const std::string& role) const {
  Params c = *this;
  c.prefix_ = prefix_ + role + ".";
  return c;
}

void Params::finish() const {
  std::string unknown, where;
  for (const auto& [k, e] : state_->values) {
    if (e.used) continue;
    if (unknown.empty()) where = e.source;
    unknown += (unknown.empty() ? "'" : ", '") + k + "'";
  }
  if (unknown.empty()) return;
  std::string accepted;
  for (const auto& s : state_->specs) accepted += (accepted.empty() ? "" : ", ") + s.key;
  throw Error((where.empty() ? "" : where + ": ") + state_->owner + ": unknown parameter " +
              unknown + "; accepted: " + (accepted.empty() ? "(none)" : accepted));
}

Json Params::resolved() const { return state_->resolved; }
Json Params::components() const { return state_->components; }

}  // namespace mapfbench
