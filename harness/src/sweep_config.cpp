// Sweep configuration: include layering, strict key/type validation, ${VAR} expansion, globs.
#include "mapfbench/harness/sweep_config.hpp"

#include <fmt/format.h>
#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/line_reader.hpp"
#include "mapfbench/param_range.hpp"
#include "mapfbench/params.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      // Compare digit runs by value: strip leading zeros, then length, then digits.
      size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

namespace {

// The file a node was read from: every message names it with the node's line.
struct Where {
  std::string file;  // as shown in messages
  std::string dir;   // relative paths in this file resolve against it
};

std::string at(const Where& w, const YAML::Node& n) {
  const auto m = n.Mark();
  return m.line >= 0 ? fmt::format("{}:{}", w.file, m.line + 1) : w.file;
}

[[noreturn]] void fail(const Where& w, const YAML::Node& n, const std::string& msg) {
  throw Error(at(w, n) + ": " + msg);
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

[[noreturn]] void type_fail(const Where& w, const YAML::Node& n, const std::string& key,
                            const std::string& expected) {
  fail(w, n, fmt::format("'{}' expects {}, got {}", key, expected, describe(n)));
}

// A number in its declared range, parsed as planner parameters are (param_range.hpp): never
// truncated or wrapped (4294967296 is not 0, -1 is not 2^64 - 1), no .inf or .nan, and the
// message gives the range in words.
template <class T>
T number(const Where& w, const YAML::Node& n, const std::string& key, const ParamRange<T>& range) {
  if (!n.IsScalar()) type_fail(w, n, key, range.expects());
  const ParsedNumber<T> p = parse_number<T>(n.Scalar(), range);
  if (!p.error.empty()) fail(w, n, fmt::format("'{}' {}", key, p.error));
  return p.value;
}

int as_positive_int(const Where& w, const YAML::Node& n, const std::string& key) {
  return number<int>(w, n, key, at_least(1));
}

uint64_t as_seed(const Where& w, const YAML::Node& n, const std::string& key) {
  return number<uint64_t>(w, n, key, {});
}

// An axis of the product with more values than max_runs makes the sweep larger than that on its
// own: refused before its values are stored.
void check_axis(const Where& w, const YAML::Node& n, const std::string& what, uint64_t values,
                uint64_t max_runs) {
  if (values > max_runs)
    fail(w, n,
         fmt::format("{} has {} values, so the sweep would have more than max_runs ({}) runs; "
                     "raise max_runs (the key, or --max-runs) if you mean it",
                     what, values, max_runs));
}

std::string as_string(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) type_fail(w, n, key, "a string");
  return n.Scalar();
}

void check_keys(const Where& w, const YAML::Node& map, const std::string& what,
                const std::vector<std::string>& accepted) {
  for (const auto& kv : map) {
    const std::string k = kv.first.Scalar();
    if (std::find(accepted.begin(), accepted.end(), k) != accepted.end()) continue;
    std::string list;
    for (const auto& a : accepted) list += (list.empty() ? "" : ", ") + a;
    fail(w, kv.first, fmt::format("unknown key '{}' in {}; accepted: {}", k, what, list));
  }
}

YAML::Node require_map(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) type_fail(w, n, key, "a map");
  return n;
}

// A list that must not be empty (an empty list would make the product, and the sweep, empty).
YAML::Node require_list(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) type_fail(w, n, key, "a list");
  if (n.size() == 0)
    fail(w, n, fmt::format("'{}' is an empty list: the sweep would have no runs", key));
  return n;
}

// A list of positive ints, a single int, or an inclusive range {from, to, step}; a range's
// size is known before its values are stored.
std::vector<int> int_values(const Where& w, const YAML::Node& n, const std::string& key,
                            uint64_t max_runs) {
  std::vector<int> out;
  if (n.IsScalar()) {
    out.push_back(as_positive_int(w, n, key));
  } else if (n.IsMap()) {
    check_keys(w, n, "'" + key + "'", {"from", "to", "step"});
    if (!n["from"] || !n["to"]) fail(w, n, fmt::format("'{}' range needs 'from' and 'to'", key));
    const int from = as_positive_int(w, n["from"], key + ".from");
    const int to = as_positive_int(w, n["to"], key + ".to");
    const int step = n["step"] ? as_positive_int(w, n["step"], key + ".step") : 1;
    if (from > to)
      fail(w, n,
           fmt::format("'{}' range from {} to {} is empty: the sweep would have no runs", key, from,
                       to));
    // In 64 bits: from + k * step never passes `to`, so nothing overflows near INT_MAX.
    const uint64_t count = uint64_t(int64_t(to) - from) / uint64_t(step) + 1;
    check_axis(w, n, fmt::format("'{}' range from {} to {} step {}", key, from, to, step), count,
               max_runs);
    out.reserve(size_t(count));
    for (uint64_t k = 0; k < count; ++k) out.push_back(int(int64_t(from) + int64_t(k) * step));
  } else {
    require_list(w, n, key);
    check_axis(w, n, "'" + key + "'", n.size(), max_runs);
    for (size_t i = 0; i < n.size(); ++i)
      out.push_back(as_positive_int(w, n[i], fmt::format("{}[{}]", key, i)));
  }
  std::set<int> seen;
  for (int v : out)
    if (!seen.insert(v).second) fail(w, n, fmt::format("'{}' lists {} twice", key, v));
  return out;
}

std::string get_env_var(const Where& w, const YAML::Node& n, const std::string& key,
                        const std::string& var) {
  if (const char* v = std::getenv(var.c_str()); v && *v) return v;
  if (var == "MAPF_BENCH_DIR") {
    const std::string d = bench_dir();
    if (!d.empty()) return d;
    fail(w, n,
         fmt::format("'{}': ${{MAPF_BENCH_DIR}} is not set and no default benchmark folder "
                     "(../shared/mapf-bench next to the source tree or the working directory) "
                     "exists; set MAPF_BENCH_DIR to the folder holding maps/ and scen/",
                     key));
  }
  fail(w, n, fmt::format("'{}': environment variable {} is not set", key, var));
}

// Expands ${VAR} and resolves a relative result against the file's folder.
std::string expand_path(const Where& w, const YAML::Node& n, const std::string& key,
                        const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "${") == 0) {
      const size_t end = text.find('}', i);
      if (end == std::string::npos)
        fail(w, n, fmt::format("'{}': unterminated '${{' in '{}'", key, text));
      out += get_env_var(w, n, key, text.substr(i + 2, end - i - 2));
      i = end + 1;
    } else {
      out += text[i++];
    }
  }
  fs::path p(out);
  if (p.is_relative()) p = fs::path(w.dir) / p;
  return p.lexically_normal().string();
}

bool is_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

// Files matching `pattern` (or the one file it names), in natural order.
std::vector<std::string> match_files(const Where& w, const YAML::Node& n, const std::string& key,
                                     const std::string& pattern) {
  std::vector<std::string> out;
  if (is_glob(pattern)) {
    glob_t g{};
    if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
      for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (out.empty()) fail(w, n, fmt::format("'{}': '{}' matches no file", key, pattern));
  } else {
    std::error_code ec;
    if (!fs::is_regular_file(pattern, ec))
      fail(w, n, fmt::format("'{}': no such file '{}'", key, pattern));
    out.push_back(pattern);
  }
  std::sort(out.begin(), out.end(), natural_less);
  return out;
}

int scenario_agents(const std::string& path) {
  // Counted as Scenario::parse reads lines (any line ending), without keeping them.
  std::ifstream in(path, std::ios::binary);
  LineReader lines(in, path, size_t(1) << 16);
  std::string line;
  int n = -1;  // the header line
  while (lines.next(line))
    if (line.find_first_not_of(" \t") != std::string::npos) ++n;
  return std::max(0, n);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// ---- sections ---------------------------------------------------------------------------

struct ScenarioRule {
  Where where;
  YAML::Node node;
};

// `scenarios: {files: ...}`: the files matching the patterns ({map} is the map's name).
std::vector<SweepScenario> scenario_files_for(const ScenarioRule& rule, const SweepMap& map,
                                              int max_agents) {
  const Where& w = rule.where;
  const YAML::Node& n = rule.node;
  for (const char* k : {"count", "seed", "agents"})
    if (n[k]) fail(w, n[k], fmt::format("'scenarios.{}' only applies to 'generate'", k));
  std::vector<YAML::Node> patterns;
  const auto f = n["files"];
  if (f.IsScalar()) {
    patterns.push_back(f);
  } else {
    require_list(w, f, "scenarios.files");
    for (const auto& p : f) patterns.push_back(p);
  }
  std::vector<SweepScenario> out;
  std::set<std::string> seen;
  for (const auto& p : patterns) {
    const std::string pat = replace_all(as_string(w, p, "scenarios.files"), "{map}", map.name);
    const auto files = match_files(w, p, "scenarios.files (map '" + map.name + "')",
                                   expand_path(w, p, "scenarios.files", pat));
    for (const auto& file : files)
      if (seen.insert(file).second) out.push_back(SweepScenario{file, false, 0, 0});
  }
  if (n["first"]) {
    const int first = as_positive_int(w, n["first"], "scenarios.first");
    if (int(out.size()) < first)
      fail(w, n["first"],
           fmt::format("'scenarios.first' asks for {} scenarios of map '{}', "
                       "but only {} files match",
                       first, map.name, out.size()));
    out.resize(size_t(first));
  }
  for (const auto& s : out) {
    const int have = scenario_agents(s.path);
    if (have < max_agents)
      fail(w, n,
           fmt::format("map '{}': scenario '{}' has {} agents, but 'agents' asks for {}", map.name,
                       s.path, have, max_agents));
  }
  return out;
}

// `scenarios: {generate: random, ...}`: `count` scenarios the sweep writes itself.
std::vector<SweepScenario> generated_scenarios_for(const ScenarioRule& rule, const SweepMap& map,
                                                   int max_agents, uint64_t max_runs) {
  const Where& w = rule.where;
  const YAML::Node& n = rule.node;
  if (n["first"]) fail(w, n["first"], "'scenarios.first' only applies to 'files'");
  const std::string kind = as_string(w, n["generate"], "scenarios.generate");
  if (kind != "random")
    fail(w, n["generate"],
         fmt::format("'scenarios.generate': unknown generator '{}'; available: random", kind));
  const int count = n["count"] ? as_positive_int(w, n["count"], "scenarios.count") : 1;
  if (n["count"]) check_axis(w, n["count"], "'scenarios.count'", uint64_t(count), max_runs);
  const uint64_t seed = n["seed"] ? as_seed(w, n["seed"], "scenarios.seed") : 0;
  if (uint64_t(count) - 1 > std::numeric_limits<uint64_t>::max() - seed)
    fail(w, n["seed"],
         fmt::format("'scenarios.seed' {} with count {} goes past the largest seed {}", seed, count,
                     std::numeric_limits<uint64_t>::max()));
  const int agents = n["agents"] ? as_positive_int(w, n["agents"], "scenarios.agents") : max_agents;
  if (agents < max_agents)
    fail(w, n["agents"],
         fmt::format("'scenarios.agents' is {}, but 'agents' asks for {}", agents, max_agents));
  std::vector<SweepScenario> out;
  for (int k = 0; k < count; ++k) {
    const uint64_t s = seed + uint64_t(k);
    out.push_back(SweepScenario{fmt::format("scens/{}-gen-{}.scen", map.name, s), true, s, agents});
  }
  return out;
}

std::vector<SweepScenario> scenarios_for(const ScenarioRule& rule, const SweepMap& map,
                                         uint64_t max_runs) {
  const Where& w = rule.where;
  const YAML::Node& n = rule.node;
  require_map(w, n, "scenarios");
  check_keys(w, n, "'scenarios'", {"files", "first", "generate", "count", "seed", "agents"});
  const int max_agents = *std::max_element(map.agents.begin(), map.agents.end());
  if (n["files"] && n["generate"])
    fail(w, n, "'scenarios' takes either 'files' or 'generate', not both");
  if (n["files"]) return scenario_files_for(rule, map, max_agents);
  if (n["generate"]) return generated_scenarios_for(rule, map, max_agents, max_runs);
  fail(w, n, "'scenarios' needs 'files' (paths or globs) or 'generate: random'");
}

// A generated map must fit a Grid: checked here, before the sweep writes a single cell.
void check_map_size(const Where& w, const YAML::Node& n, const char* kind, int64_t width,
                    int64_t height) {
  if (width > Grid::kMaxCells || height > Grid::kMaxCells || width * height > Grid::kMaxCells)
    fail(w, n,
         fmt::format("a {} map of {} x {} cells is too large: at most {} cells", kind, width,
                     height, Grid::kMaxCells));
}

SweepGeneratedMap generator_of(const Where& w, const YAML::Node& n, std::string& name) {
  SweepGeneratedMap g;
  g.kind = as_string(w, n["generate"], "maps[].generate");
  const std::vector<std::string> common = {"generate", "name", "scenarios", "agents"};
  auto keys = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), common.begin(), common.end());
    return extra;
  };
  if (g.kind == "warehouse") {
    check_keys(
        w, n, "a warehouse map",
        keys({"shelf_cols", "shelf_rows", "shelf_length", "shelf_width", "corridor", "border"}));
    auto& s = g.warehouse;
    auto opt = [&](const char* k, int& field) {
      if (n[k]) field = as_positive_int(w, n[k], std::string("maps[].") + k);
    };
    opt("shelf_cols", s.shelf_cols);
    opt("shelf_rows", s.shelf_rows);
    opt("shelf_length", s.shelf_length);
    opt("shelf_width", s.shelf_width);
    opt("corridor", s.corridor);
    if (n["border"]) s.border = number<int>(w, n["border"], "maps[].border", at_least(0));
    check_map_size(w, n, "warehouse", s.width(), s.height());
    // MovingAI's naming: warehouse-<cols>-<rows>-<length>-<width>-<corridor>.
    if (name.empty())
      name = fmt::format("warehouse-{}-{}-{}-{}-{}", s.shelf_cols, s.shelf_rows, s.shelf_length,
                         s.shelf_width, s.corridor);
  } else if (g.kind == "random") {
    check_keys(w, n, "a random map", keys({"width", "height", "obstacle_ratio", "seed"}));
    for (const char* k : {"width", "height"})
      if (!n[k]) fail(w, n, fmt::format("a random map needs '{}'", k));
    g.width = as_positive_int(w, n["width"], "maps[].width");
    g.height = as_positive_int(w, n["height"], "maps[].height");
    check_map_size(w, n, "random", g.width, g.height);
    g.obstacle_ratio = n["obstacle_ratio"]
                           ? number<double>(w, n["obstacle_ratio"], "maps[].obstacle_ratio",
                                            in_half_open_range(0.0, 1.0))
                           : 0.1;
    if (n["seed"]) g.seed = as_seed(w, n["seed"], "maps[].seed");
    if (name.empty())
      name = fmt::format("random-{}-{}-{}", g.width, g.height,
                         int(std::lround(g.obstacle_ratio * 100)));
  } else {
    fail(w, n["generate"],
         fmt::format("'maps[].generate': unknown generator '{}'; available: warehouse, random",
                     g.kind));
  }
  return g;
}

void check_name(const Where& w, const YAML::Node& n, const std::string& name) {
  if (name.empty() || name.find_first_of("/\\ \t") != std::string::npos)
    fail(w, n, fmt::format("bad map name '{}': must be non-empty without '/' or spaces", name));
}

// `planners[i].params`: each key flat and dotted; a list is swept, a scalar is one value.
std::vector<SweepParam> entry_params(const Where& w, const YAML::Node& params,
                                     const std::string& key) {
  require_map(w, params, key + ".params");
  std::vector<std::pair<std::string, YAML::Node>> flat;
  flatten_yaml(params, "", flat);
  std::vector<SweepParam> out;
  for (auto& [k, v] : flat) {
    SweepParam p;
    p.key = k;
    p.where = at(w, v);
    if (v.IsSequence()) {
      const std::string pk = key + ".params." + k;
      require_list(w, v, pk);
      for (size_t j = 0; j < v.size(); ++j) {
        if (!v[j].IsScalar())
          type_fail(w, v[j], fmt::format("{}[{}]", pk, j), "a scalar (one swept value)");
        p.values.push_back(v[j]);
      }
      p.swept = true;
    } else {
      p.values.push_back(v);
    }
    out.push_back(std::move(p));
  }
  return out;
}

// `planners[i].budget: {match: LABEL, scale: X}`.
void entry_budget(const Where& w, const YAML::Node& budget, const std::string& key,
                  SweepPlannerEntry& e) {
  const auto b = require_map(w, budget, key + ".budget");
  check_keys(w, b, "'" + key + ".budget'", {"match", "scale"});
  if (!b["match"]) fail(w, b, fmt::format("'{}.budget' needs 'match: LABEL'", key));
  e.budget_match = as_string(w, b["match"], key + ".budget.match");
  e.budget_match_where = at(w, b["match"]);
  if (b["scale"])
    e.budget_scale = number(w, b["scale"], key + ".budget.scale",
                            ParamRange<double>::open(0.0, true, kMaxBudgetScale, false));
}

SweepPlannerEntry planner_entry(const Where& w, const YAML::Node& n, size_t i) {
  const std::string key = fmt::format("planners[{}]", i);
  require_map(w, n, key);
  check_keys(
      w, n, "'" + key + "'",
      {"planner", "label", "params", "budget", "time_limit_s", "step_time_limit_ms", "threads"});
  SweepPlannerEntry e;
  e.where = at(w, n);
  e.index = int(i);
  if (!n["planner"]) fail(w, n, fmt::format("'{}' needs 'planner' (a registered name)", key));
  e.planner = as_string(w, n["planner"], key + ".planner");
  e.label = n["label"] ? as_string(w, n["label"], key + ".label") : e.planner;
  if (e.label.empty()) fail(w, n["label"], fmt::format("'{}.label' is empty", key));
  if (n["params"] && !n["params"].IsNull()) e.params = entry_params(w, n["params"], key);
  if (n["budget"]) entry_budget(w, n["budget"], key, e);
  // With a budget, time_limit_s is the hard cap on the first solution.
  if (n["time_limit_s"])
    e.time_limit_s = number(w, n["time_limit_s"], key + ".time_limit_s", time_limit_s_range());
  if (n["step_time_limit_ms"])
    e.step_time_limit_ms =
        number(w, n["step_time_limit_ms"], key + ".step_time_limit_ms", step_time_limit_ms_range());
  if (n["threads"]) e.threads = number(w, n["threads"], key + ".threads", threads_range());
  return e;
}

// Labels name the series in results and are what budget.match refers to: unique.
void check_unique_labels(const Where& w, const YAML::Node& list,
                         const std::vector<SweepPlannerEntry>& entries) {
  for (size_t i = 0; i < entries.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (entries[i].label == entries[j].label)
        fail(w, list[i],
             fmt::format("planners[{}] and planners[{}] share the label '{}'; give "
                         "each entry its own 'label'",
                         j, i, entries[i].label));
}

// An entry whose runs may be labelled otherwise than its label as written: a {param} template,
// or a swept parameter appended to it.
bool expands_label(const SweepPlannerEntry& e) {
  if (e.label.find('{') != std::string::npos) return true;
  return std::any_of(e.params.begin(), e.params.end(), [](const auto& p) { return p.swept; });
}

// Every budget.match names another entry, and one with a fixed time limit. A match that names
// no entry's label as written may name an expanded label; expand_sweep checks those, once the
// labels are known.
void check_budget_matches(const Where& w, const YAML::Node& list,
                          const std::vector<SweepPlannerEntry>& entries) {
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    if (e.budget_match.empty()) continue;
    const YAML::Node m = list[i]["budget"]["match"];
    const auto it = std::find_if(entries.begin(), entries.end(),
                                 [&](const auto& o) { return o.label == e.budget_match; });
    if (it == entries.end() && std::any_of(entries.begin(), entries.end(), expands_label)) continue;
    if (it == entries.end()) {
      std::string labels;
      for (const auto& o : entries) labels += (labels.empty() ? "" : ", ") + o.label;
      fail(w, m,
           fmt::format("'planners[{}].budget.match': no planner entry labelled '{}'; "
                       "labels: {}",
                       i, e.budget_match, labels));
    }
    if (it->label == e.label) fail(w, m, fmt::format("'planners[{}]' matches its own budget", i));
    if (!it->budget_match.empty())
      fail(w, m,
           fmt::format("'planners[{}].budget.match': '{}' has a matched budget itself; "
                       "match a planner with a fixed time limit",
                       i, e.budget_match));
  }
}

std::vector<SweepPlannerEntry> planners_of(const Where& w, const YAML::Node& list) {
  require_list(w, list, "planners");
  std::vector<SweepPlannerEntry> out;
  for (size_t i = 0; i < list.size(); ++i) out.push_back(planner_entry(w, list[i], i));
  check_unique_labels(w, list, out);
  check_budget_matches(w, list, out);
  return out;
}

// The maps one entry of `maps` names: a path or glob, {path, name}, or {generate, ...}. Their
// agents and scenarios are filled in later (map_with_runs).
std::vector<SweepMap> maps_of_entry(const Where& w, const YAML::Node& n, const std::string& key) {
  std::vector<SweepMap> found;
  if (n.IsScalar()) {
    for (const auto& f : match_files(w, n, key, expand_path(w, n, key, n.Scalar())))
      found.push_back(SweepMap{fs::path(f).stem().string(), f, std::nullopt, {}, {}, at(w, n)});
  } else if (n.IsMap()) {
    if (n["path"] && n["generate"])
      fail(w, n, fmt::format("'{}' takes 'path' or 'generate', not both", key));
    std::string name = n["name"] ? as_string(w, n["name"], key + ".name") : "";
    if (n["path"]) {
      check_keys(w, n, "'" + key + "'", {"path", "name", "scenarios", "agents"});
      const auto files = match_files(
          w, n["path"], key + ".path",
          expand_path(w, n["path"], key + ".path", as_string(w, n["path"], key + ".path")));
      if (!name.empty() && files.size() > 1)
        fail(w, n["name"],
             fmt::format("'{}.name' names one map, but the path matches {}", key, files.size()));
      for (const auto& f : files)
        found.push_back(SweepMap{
            name.empty() ? fs::path(f).stem().string() : name, f, std::nullopt, {}, {}, at(w, n)});
    } else if (n["generate"]) {
      SweepMap m;
      m.generate = generator_of(w, n, name);
      m.name = name;
      m.path = "maps/" + name + ".map";
      m.where = at(w, n);
      found.push_back(std::move(m));
    } else {
      fail(w, n, fmt::format("'{}' needs 'path' (a file or glob) or 'generate'", key));
    }
  } else {
    type_fail(w, n, key, "a path, a glob or a map");
  }
  return found;
}

// The top-level `agents` and `scenarios`: what a map entry without its own uses.
struct MapDefaults {
  std::vector<int> agents;                // empty: none given
  std::optional<ScenarioRule> scenarios;  // none given
};

// Fills in a map's agent counts and scenarios: its entry's own, else the defaults.
void add_agents_and_scenarios(SweepMap& m, const Where& w, const YAML::Node& entry,
                              const std::string& key, const MapDefaults& defaults,
                              uint64_t max_runs) {
  // Copies, not assignments: yaml-cpp throws when an undefined node is assigned.
  const YAML::Node empty(YAML::NodeType::Map);
  const YAML::Node own_scen =
      entry.IsMap() ? YAML::Node(entry["scenarios"]) : YAML::Node(empty["none"]);
  const YAML::Node own_agents =
      entry.IsMap() ? YAML::Node(entry["agents"]) : YAML::Node(empty["none"]);
  if (own_agents) {
    m.agents = int_values(w, own_agents, key + ".agents", max_runs);
  } else if (!defaults.agents.empty()) {
    m.agents = defaults.agents;
  } else {
    fail(w, entry,
         fmt::format("map '{}' has no agent counts: give 'agents' at the top or in "
                     "the map entry",
                     m.name));
  }
  if (own_scen)
    m.scenarios = scenarios_for(ScenarioRule{w, own_scen}, m, max_runs);
  else if (defaults.scenarios)
    m.scenarios = scenarios_for(*defaults.scenarios, m, max_runs);
  else
    fail(w, entry,
         fmt::format("map '{}' has no scenarios: give 'scenarios' at the top or in "
                     "the map entry",
                     m.name));
}

// ---- the top-level keys -----------------------------------------------------------------

// One top-level key after layering: its value (undefined when no layer has it) and its file.
struct TopValue {
  YAML::Node node;
  const Where* where = nullptr;
  explicit operator bool() const { return bool(node); }
};

// The top-level keys as the layers leave them: later layers (the including file) replace
// earlier ones key by key, whole values.
class TopLevel {
 public:
  TopLevel(const Where& top_where, const YAML::Node& top_root)
      : top_where_(&top_where), top_root_(top_root) {}

  void set(const std::string& key, const YAML::Node& value, const Where& where) {
    if (!values_.count(key)) order_.push_back(key);
    values_[key] = TopValue{value, &where};
  }
  void erase(const std::string& key) {
    if (values_.erase(key) > 0) order_.erase(std::find(order_.begin(), order_.end(), key));
  }
  TopValue get(const std::string& key) const {
    if (auto it = values_.find(key); it != values_.end()) return it->second;
    // A missing key of a const map is an undefined node, which tests false.
    const YAML::Node empty(YAML::NodeType::Map);
    return TopValue{empty["missing"], top_where_};
  }
  // The merged map, keys in the order they first appear, for the snapshot.
  YAML::Node merged() const {
    YAML::Node m(YAML::NodeType::Map);
    for (const auto& k : order_) m[k] = values_.at(k).node;
    return m;
  }
  // A required key that no layer gives: the message names the top file.
  [[noreturn]] void fail_missing(const std::string& msg) const {
    fail(*top_where_, top_root_, msg);
  }

 private:
  const Where* top_where_;
  YAML::Node top_root_;
  std::map<std::string, TopValue> values_;
  std::vector<std::string> order_;
};

void parse_name(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.name = as_string(*v.where, v.node, "name");
}

void parse_time_limit(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.time_limit_s = number(*v.where, v.node, "time_limit_s", time_limit_s_range());
}

void parse_step_time_limit(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v)
    cfg.step_time_limit_ms =
        number(*v.where, v.node, "step_time_limit_ms", step_time_limit_ms_range());
}

void parse_threads(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.threads = number(*v.where, v.node, "threads", threads_range());
}

void parse_kill_grace(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.kill_grace_s = number(*v.where, v.node, "kill_grace_s", in_range(0.0, kMaxTimeLimitS));
}

void parse_max_runs(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.max_runs = number<uint64_t>(*v.where, v.node, "max_runs", at_least(1));
}

void parse_isolation(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (!v) return;
  cfg.isolation = as_string(*v.where, v.node, "isolation");
  if (cfg.isolation != "none" && cfg.isolation != "process")
    type_fail(*v.where, v.node, "isolation", "'none' or 'process'");
}

void parse_memory_limit(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v)
    cfg.memory_limit_mb =
        number(*v.where, v.node, "memory_limit_mb", in_range(0, kMaxMemoryLimitMb));
}

void parse_warmup(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (!v) return;
  if (!v.node.IsScalar()) type_fail(*v.where, v.node, "warmup", "true or false");
  try {
    cfg.warmup = v.node.as<bool>();
  } catch (const YAML::Exception&) {
    type_fail(*v.where, v.node, "warmup", "true or false");
  }
}

void parse_save_solutions(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (!v) return;
  const std::string s = as_string(*v.where, v.node, "save_solutions");
  if (s == "true" || s == "failed" || s == "none")
    cfg.save_solutions = s;
  else if (s == "false")
    cfg.save_solutions = "none";
  else
    type_fail(*v.where, v.node, "save_solutions", "true, failed or none");
}

void parse_horizons(const TopValue& v, const TopLevel&, SweepConfig& cfg) {
  if (v) cfg.horizons = int_values(*v.where, v.node, "horizons", cfg.max_runs);
}

// `seeds: {from, count}` or `seeds: [s, ...]`; seeds are any uint64, and a range must not run
// past the largest one.
std::vector<uint64_t> seeds_of(const Where& w, const YAML::Node& s, uint64_t max_runs) {
  std::vector<uint64_t> out;
  if (s.IsMap()) {
    check_keys(w, s, "'seeds'", {"from", "count"});
    if (!s["count"]) fail(w, s, "'seeds' range needs 'count' (and optionally 'from')");
    const uint64_t from = s["from"] ? as_seed(w, s["from"], "seeds.from") : 0;
    const uint64_t count = number<uint64_t>(w, s["count"], "seeds.count", at_least(1));
    check_axis(w, s["count"], "'seeds.count'", count, max_runs);
    if (count - 1 > std::numeric_limits<uint64_t>::max() - from)
      fail(w, s,
           fmt::format("'seeds' from {} with count {} goes past the largest seed {}", from, count,
                       std::numeric_limits<uint64_t>::max()));
    out.reserve(size_t(count));
    for (uint64_t i = 0; i < count; ++i) out.push_back(from + i);
    return out;
  }
  if (s.IsScalar()) type_fail(w, s, "seeds", "a list of ints or {from, count}");
  require_list(w, s, "seeds");
  check_axis(w, s, "'seeds'", s.size(), max_runs);
  for (size_t i = 0; i < s.size(); ++i)
    out.push_back(as_seed(w, s[i], fmt::format("seeds[{}]", i)));
  std::set<uint64_t> seen;
  for (size_t i = 0; i < out.size(); ++i)
    if (!seen.insert(out[i]).second) fail(w, s[i], fmt::format("'seeds' lists {} twice", out[i]));
  return out;
}

// `seeds`, or `repeats: K` for seeds 0..K-1; neither is seed 0 alone.
void parse_seeds(const TopValue& seeds, const TopLevel& top, SweepConfig& cfg) {
  const TopValue repeats = top.get("repeats");
  if (seeds && repeats)
    fail(*repeats.where, repeats.node, "give either 'seeds' or 'repeats', not both");
  if (repeats) {
    const int k = as_positive_int(*repeats.where, repeats.node, "repeats");
    check_axis(*repeats.where, repeats.node, "'repeats'", uint64_t(k), cfg.max_runs);
    for (int i = 0; i < k; ++i) cfg.seeds.push_back(uint64_t(i));
  } else if (seeds) {
    cfg.seeds = seeds_of(*seeds.where, seeds.node, cfg.max_runs);
  } else {
    cfg.seeds.push_back(0);
  }
}

void parse_planners(const TopValue& v, const TopLevel& top, SweepConfig& cfg) {
  if (!v) top.fail_missing("missing key 'planners' (a list of planner entries)");
  cfg.planners = planners_of(*v.where, v.node);
}

// `maps`, each with its agent counts and scenarios (its own or the top-level ones).
void parse_maps(const TopValue& maps, const TopLevel& top, SweepConfig& cfg) {
  MapDefaults defaults;
  if (const TopValue agents = top.get("agents"); agents)
    defaults.agents = int_values(*agents.where, agents.node, "agents", cfg.max_runs);
  if (const TopValue scen = top.get("scenarios"); scen)
    defaults.scenarios = ScenarioRule{*scen.where, scen.node};
  if (!maps) top.fail_missing("missing key 'maps' (a list of maps)");
  const Where& w = *maps.where;
  require_list(w, maps.node, "maps");
  std::map<std::string, std::string> names;  // name -> where
  for (size_t i = 0; i < maps.node.size(); ++i) {
    const YAML::Node n = maps.node[i];
    const std::string key = fmt::format("maps[{}]", i);
    for (auto& m : maps_of_entry(w, n, key)) {
      check_name(w, n, m.name);
      if (auto it = names.find(m.name); it != names.end())
        fail(w, n,
             fmt::format("map '{}' appears twice (also at {}); give one a 'name'", m.name,
                         it->second));
      names[m.name] = m.where;
      add_agents_and_scenarios(m, w, n, key, defaults, cfg.max_runs);
      cfg.maps.push_back(std::move(m));
    }
  }
}

using TopKeyParser = void (*)(const TopValue& value, const TopLevel& top, SweepConfig& cfg);

// When a key is read. Settings come first, then the sweep's axes, the planners, and last the
// maps, which glob and read files and take the top-level agents and scenarios as defaults; so
// a file with several mistakes is always told about the same one first.
enum class Pass { kSettings, kAxes, kPlanners, kMaps };

struct TopKey {
  const char* key;
  Pass pass;
  TopKeyParser parse;  // nullptr: read by another key's parser (or while layering)
};

// Every top-level key, in the order the documentation gives them (and "accepted:" lists them).
constexpr TopKey kTopKeys[] = {
    {"include", Pass::kSettings, nullptr},  // followed while the layers are read
    {"name", Pass::kSettings, parse_name},
    {"maps", Pass::kMaps, parse_maps},
    {"scenarios", Pass::kMaps, nullptr},  // the maps' default: read by parse_maps
    {"agents", Pass::kMaps, nullptr},     // likewise
    {"horizons", Pass::kAxes, parse_horizons},
    {"seeds", Pass::kAxes, parse_seeds},
    {"repeats", Pass::kAxes, nullptr},  // the other spelling of seeds: read by parse_seeds
    {"time_limit_s", Pass::kSettings, parse_time_limit},
    {"step_time_limit_ms", Pass::kSettings, parse_step_time_limit},
    {"threads", Pass::kSettings, parse_threads},
    {"isolation", Pass::kSettings, parse_isolation},
    {"memory_limit_mb", Pass::kSettings, parse_memory_limit},
    {"kill_grace_s", Pass::kSettings, parse_kill_grace},
    {"max_runs", Pass::kSettings, parse_max_runs},
    {"warmup", Pass::kSettings, parse_warmup},
    {"save_solutions", Pass::kSettings, parse_save_solutions},
    {"planners", Pass::kPlanners, parse_planners},
};

const std::vector<std::string>& top_key_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const TopKey& k : kTopKeys) out.emplace_back(k.key);
    return out;
  }();
  return names;
}

void parse_top_level(const TopLevel& top, const SweepLoadOptions& options, SweepConfig& cfg) {
  for (const Pass pass : {Pass::kSettings, Pass::kAxes, Pass::kPlanners, Pass::kMaps}) {
    for (const TopKey& k : kTopKeys)
      if (k.pass == pass && k.parse) k.parse(top.get(k.key), top, cfg);
    // The command line's --max-runs replaces the key before any axis is checked against it.
    if (pass == Pass::kSettings && options.max_runs) cfg.max_runs = *options.max_runs;
  }
}

// ---- include layering -------------------------------------------------------------------

struct Layer {
  Where where;
  YAML::Node root;
};

constexpr size_t kMaxIncludedFiles = 256;

YAML::Node load_yaml(const std::string& text, const std::string& shown) {
  // YAML counts a lone \r as a line break, yaml-cpp does not ("end of map not found" for a file
  // written with old Mac line endings): each becomes \n, so line numbers stay what they were.
  std::string normal = text;
  for (size_t i = 0; i < normal.size(); ++i)
    if (normal[i] == '\r' && (i + 1 == normal.size() || normal[i + 1] != '\n')) normal[i] = '\n';
  try {
    return YAML::Load(normal);
  } catch (const YAML::Exception& e) {
    // Every yaml-cpp failure (syntax, nesting too deep, a bad anchor) with its line.
    if (e.mark.line >= 0)
      throw Error(fmt::format("{}:{}: YAML syntax error: {}", shown, e.mark.line + 1, e.msg));
    throw Error(fmt::format("{}: YAML error: {}", shown, e.msg));
  }
}

// Walks a loaded file once, as its aliases expand it, before anything else reads it. yaml-cpp
// shares an aliased node instead of copying it, so loading a "billion laughs" file (aliases of
// aliases) is instant, but every later walk (flattening params, the snapshot) would pay the
// expanded size. The walk stops at kMaxYamlNodes, so it costs at most that much itself. It
// also rejects what yaml-cpp lets through silently: a key given twice in one map (its lookups
// see the first, the layering the last) and keys that are not plain scalars.
class YamlBounds {
 public:
  explicit YamlBounds(const Where& w) : w_(w) {}

  void walk(const YAML::Node& n, int depth) {
    if (++nodes_ > kMaxYamlNodes)
      fail(w_, n,
           fmt::format("the file expands to more than {} YAML nodes (counting each use of an "
                       "alias); a sweep configuration is far smaller, so this looks like nested "
                       "aliases",
                       kMaxYamlNodes));
    if (depth > kMaxYamlDepth)
      fail(w_, n, fmt::format("YAML nested deeper than {} levels", kMaxYamlDepth));
    if (n.IsSequence()) {
      for (const auto& c : n) walk(c, depth + 1);
    } else if (n.IsMap()) {
      std::map<std::string, int> lines;  // key -> 1-based line of its first appearance
      for (const auto& kv : n) {
        if (!kv.first.IsScalar())
          fail(w_, kv.first, "a key must be a plain string, not " + describe(kv.first));
        const auto [it, fresh] = lines.emplace(kv.first.Scalar(), kv.first.Mark().line + 1);
        if (!fresh)
          fail(w_, kv.first,
               fmt::format("duplicate key '{}' (first at line {}); give each key once",
                           kv.first.Scalar(), it->second));
        walk(kv.second, depth + 1);
      }
    }
  }

 private:
  const Where& w_;
  size_t nodes_ = 0;
};

// Appends the layers of the files `text` includes (depth first), then its own.
void collect_layers(const std::string& text, const Where& where, std::vector<std::string>& chain,
                    std::vector<Layer>& layers, std::vector<std::string>& files) {
  YAML::Node root = load_yaml(text, where.file);
  YamlBounds(where).walk(root, 0);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) fail(where, root, "a sweep configuration must be a map of keys");
  check_keys(where, root, "the sweep configuration", top_key_names());
  if (const auto inc = root["include"]) {
    std::vector<YAML::Node> items;
    if (inc.IsScalar()) {
      items.push_back(inc);
    } else if (inc.IsSequence()) {
      for (const auto& i : inc) items.push_back(i);
    } else {
      type_fail(where, inc, "include", "a file name or a list of them");
    }
    for (const auto& item : items) {
      // Cycles are refused below; this bounds a DAG of includes that read one file many times.
      if (layers.size() >= kMaxIncludedFiles)
        fail(where, item,
             fmt::format("more than {} files read through 'include' (a file included many "
                         "times over?)",
                         kMaxIncludedFiles));
      const std::string path =
          expand_path(where, item, "include", as_string(where, item, "include"));
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        fail(where, item, fmt::format("bad include '{}': no such file '{}'", item.Scalar(), path));
      const std::string canon = fs::weakly_canonical(path, ec).string();
      if (std::find(chain.begin(), chain.end(), canon) != chain.end())
        fail(where, item, fmt::format("bad include '{}': include cycle", item.Scalar()));
      std::ifstream in(path);
      std::stringstream ss;
      ss << in.rdbuf();
      chain.push_back(canon);
      // Shown relative to the working directory when it is below it, as the top file is.
      const fs::path rel = fs::path(path).lexically_proximate(fs::current_path());
      const std::string shown = rel.empty() || *rel.begin() == ".." ? path : rel.string();
      collect_layers(ss.str(), Where{shown, fs::path(path).parent_path().string()}, chain, layers,
                     files);
      chain.pop_back();
    }
  }
  layers.push_back(Layer{where, root});
  files.push_back(where.file);
}

// The layers must outlive the result: it points to their Where.
TopLevel merge_layers(const std::vector<Layer>& layers) {
  TopLevel top(layers.back().where, layers.back().root);
  for (const auto& l : layers)
    for (const auto& kv : l.root) {
      const std::string k = kv.first.Scalar();
      if (k == "include") continue;
      // seeds and repeats are two spellings of one setting: a later layer's one replaces both.
      if (k == "seeds" || k == "repeats") {
        const std::string other = k == "seeds" ? "repeats" : "seeds";
        if (const TopValue o = top.get(other); o && o.where != &l.where) top.erase(other);
      }
      top.set(k, kv.second, l.where);
    }
  return top;
}

}  // namespace

SweepConfig parse_sweep_config(const std::string& text, const std::string& source_name,
                               const std::string& base_dir, const SweepLoadOptions& options) {
  SweepConfig cfg;
  cfg.source = source_name;
  std::vector<Layer> layers;
  std::vector<std::string> chain;
  std::error_code ec;
  chain.push_back(fs::weakly_canonical(source_name, ec).string());
  collect_layers(text, Where{source_name, base_dir}, chain, layers, cfg.includes);
  const TopLevel top = merge_layers(layers);
  cfg.merged = top.merged();
  parse_top_level(top, options, cfg);
  return cfg;
}

SweepConfig load_sweep_config(const std::string& path, const SweepLoadOptions& options) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the sweep configuration");
  std::stringstream ss;
  ss << in.rdbuf();
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  return parse_sweep_config(ss.str(), path, abs.parent_path().string(), options);
}

}  // namespace mapfbench
