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

long long as_int(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) type_fail(w, n, key, "an int");
  try {
    return n.as<long long>();
  } catch (const YAML::Exception&) {
    type_fail(w, n, key, "an int");
  }
}

int as_positive_int(const Where& w, const YAML::Node& n, const std::string& key) {
  const long long v = as_int(w, n, key);
  if (v <= 0 || v > std::numeric_limits<int>::max()) type_fail(w, n, key, "a positive int");
  return int(v);
}

double as_float(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) type_fail(w, n, key, "a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    type_fail(w, n, key, "a number");
  }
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

// A list of positive ints, a single int, or an inclusive range {from, to, step}.
std::vector<int> int_values(const Where& w, const YAML::Node& n, const std::string& key) {
  std::vector<int> out;
  if (n.IsScalar()) {
    out.push_back(as_positive_int(w, n, key));
  } else if (n.IsMap()) {
    check_keys(w, n, "'" + key + "'", {"from", "to", "step"});
    if (!n["from"] || !n["to"]) fail(w, n, fmt::format("'{}' range needs 'from' and 'to'", key));
    const int from = as_positive_int(w, n["from"], key + ".from");
    const int to = as_positive_int(w, n["to"], key + ".to");
    const int step = n["step"] ? as_positive_int(w, n["step"], key + ".step") : 1;
    for (int v = from; v <= to; v += step) out.push_back(v);
    if (out.empty())
      fail(w, n,
           fmt::format("'{}' range from {} to {} is empty: the sweep would have no runs", key, from,
                       to));
  } else {
    require_list(w, n, key);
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
  std::ifstream in(path);
  std::string line;
  int n = -1;  // the header line
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++n;
  return std::max(0, n);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// ---- include layering -------------------------------------------------------------------

struct Layer {
  Where where;
  YAML::Node root;
};

YAML::Node load_yaml(const std::string& text, const std::string& shown) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}: YAML syntax error: {}", shown, e.mark.line + 1, e.msg));
  }
}

const std::vector<std::string> kTopKeys = {
    "include", "name",         "maps",    "scenarios", "agents",          "horizons", "seeds",
    "repeats", "time_limit_s", "threads", "isolation", "memory_limit_mb", "planners"};

void collect_layers(const std::string& text, const Where& where, std::vector<std::string>& chain,
                    std::vector<Layer>& layers, std::vector<std::string>& files) {
  YAML::Node root = load_yaml(text, where.file);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) fail(where, root, "a sweep configuration must be a map of keys");
  check_keys(where, root, "the sweep configuration", kTopKeys);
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

// ---- sections ---------------------------------------------------------------------------

struct ScenarioRule {
  Where where;
  YAML::Node node;
};

std::vector<SweepScenario> scenarios_for(const ScenarioRule& rule, const SweepMap& map) {
  const Where& w = rule.where;
  const YAML::Node& n = rule.node;
  require_map(w, n, "scenarios");
  check_keys(w, n, "'scenarios'", {"files", "first", "generate", "count", "seed", "agents"});
  std::vector<SweepScenario> out;
  const int max_agents = *std::max_element(map.agents.begin(), map.agents.end());
  if (n["files"] && n["generate"])
    fail(w, n, "'scenarios' takes either 'files' or 'generate', not both");
  if (n["files"]) {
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
             fmt::format("map '{}': scenario '{}' has {} agents, but 'agents' asks for {}",
                         map.name, s.path, have, max_agents));
    }
  } else if (n["generate"]) {
    if (n["first"]) fail(w, n["first"], "'scenarios.first' only applies to 'files'");
    const std::string kind = as_string(w, n["generate"], "scenarios.generate");
    if (kind != "random")
      fail(w, n["generate"],
           fmt::format("'scenarios.generate': unknown generator '{}'; available: random", kind));
    const int count = n["count"] ? as_positive_int(w, n["count"], "scenarios.count") : 1;
    const long long seed = n["seed"] ? as_int(w, n["seed"], "scenarios.seed") : 0;
    if (seed < 0) type_fail(w, n["seed"], "scenarios.seed", "a non-negative int");
    const int agents =
        n["agents"] ? as_positive_int(w, n["agents"], "scenarios.agents") : max_agents;
    if (agents < max_agents)
      fail(w, n["agents"],
           fmt::format("'scenarios.agents' is {}, but 'agents' asks for {}", agents, max_agents));
    for (int k = 0; k < count; ++k) {
      const uint64_t s = uint64_t(seed) + uint64_t(k);
      out.push_back(
          SweepScenario{fmt::format("scens/{}-gen-{}.scen", map.name, s), true, s, agents});
    }
  } else {
    fail(w, n, "'scenarios' needs 'files' (paths or globs) or 'generate: random'");
  }
  return out;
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
    if (n["border"]) {
      const long long b = as_int(w, n["border"], "maps[].border");
      if (b < 0) type_fail(w, n["border"], "maps[].border", "a non-negative int");
      s.border = int(b);
    }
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
    g.obstacle_ratio =
        n["obstacle_ratio"] ? as_float(w, n["obstacle_ratio"], "maps[].obstacle_ratio") : 0.1;
    if (!(g.obstacle_ratio >= 0.0 && g.obstacle_ratio < 1.0))
      type_fail(w, n["obstacle_ratio"], "maps[].obstacle_ratio", "a number in [0, 1)");
    if (n["seed"]) {
      const long long s = as_int(w, n["seed"], "maps[].seed");
      if (s < 0) type_fail(w, n["seed"], "maps[].seed", "a non-negative int");
      g.seed = uint64_t(s);
    }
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

std::vector<SweepPlannerEntry> planners_of(const Where& w, const YAML::Node& list) {
  require_list(w, list, "planners");
  std::vector<SweepPlannerEntry> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string key = fmt::format("planners[{}]", i);
    require_map(w, n, key);
    check_keys(w, n, "'" + key + "'",
               {"planner", "label", "params", "budget", "time_limit_s", "threads"});
    SweepPlannerEntry e;
    e.where = at(w, n);
    e.index = int(i);
    if (!n["planner"]) fail(w, n, fmt::format("'{}' needs 'planner' (a registered name)", key));
    e.planner = as_string(w, n["planner"], key + ".planner");
    e.label = n["label"] ? as_string(w, n["label"], key + ".label") : e.planner;
    if (e.label.empty()) fail(w, n["label"], fmt::format("'{}.label' is empty", key));
    if (n["params"] && !n["params"].IsNull()) {
      require_map(w, n["params"], key + ".params");
      std::vector<std::pair<std::string, YAML::Node>> flat;
      flatten_yaml(n["params"], "", flat);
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
        e.params.push_back(std::move(p));
      }
    }
    if (n["budget"]) {
      const auto b = require_map(w, n["budget"], key + ".budget");
      check_keys(w, b, "'" + key + ".budget'", {"match", "scale"});
      if (!b["match"]) fail(w, b, fmt::format("'{}.budget' needs 'match: LABEL'", key));
      e.budget_match = as_string(w, b["match"], key + ".budget.match");
      if (b["scale"]) {
        e.budget_scale = as_float(w, b["scale"], key + ".budget.scale");
        if (!(e.budget_scale > 0))
          type_fail(w, b["scale"], key + ".budget.scale", "a positive number");
      }
    }
    if (n["time_limit_s"]) {
      // With a budget, time_limit_s is the hard cap on the first solution.
      e.time_limit_s = as_float(w, n["time_limit_s"], key + ".time_limit_s");
      if (!(*e.time_limit_s > 0))
        type_fail(w, n["time_limit_s"], key + ".time_limit_s", "a positive number");
    }
    if (n["threads"]) e.threads = as_positive_int(w, n["threads"], key + ".threads");
    out.push_back(std::move(e));
  }
  // Labels name the series in results and are what budget.match refers to: unique.
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i].label == out[j].label)
        fail(w, list[i],
             fmt::format("planners[{}] and planners[{}] share the label '{}'; give "
                         "each entry its own 'label'",
                         j, i, out[i].label));
  for (size_t i = 0; i < out.size(); ++i) {
    const auto& e = out[i];
    if (e.budget_match.empty()) continue;
    const YAML::Node m = list[i]["budget"]["match"];
    const auto it = std::find_if(out.begin(), out.end(),
                                 [&](const auto& o) { return o.label == e.budget_match; });
    if (it == out.end()) {
      std::string labels;
      for (const auto& o : out) labels += (labels.empty() ? "" : ", ") + o.label;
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
  return out;
}

}  // namespace

SweepConfig parse_sweep_config(const std::string& text, const std::string& source_name,
                               const std::string& base_dir) {
  SweepConfig cfg;
  cfg.source = source_name;
  std::vector<Layer> layers;
  std::vector<std::string> chain;
  std::error_code ec;
  chain.push_back(fs::weakly_canonical(source_name, ec).string());
  collect_layers(text, Where{source_name, base_dir}, chain, layers, cfg.includes);

  // Later layers (the including file) replace earlier ones key by key, whole values.
  std::map<std::string, std::pair<YAML::Node, const Where*>> top;
  std::vector<std::string> order;
  for (const auto& l : layers)
    for (const auto& kv : l.root) {
      const std::string k = kv.first.Scalar();
      if (k == "include") continue;
      // seeds and repeats are two spellings of one setting: a later layer's one replaces both.
      if (k == "seeds" || k == "repeats") {
        const std::string other = k == "seeds" ? "repeats" : "seeds";
        if (auto it = top.find(other); it != top.end() && it->second.second != &l.where) {
          top.erase(it);
          order.erase(std::find(order.begin(), order.end(), other));
        }
      }
      if (!top.count(k)) order.push_back(k);
      top[k] = {kv.second, &l.where};
    }
  cfg.merged = YAML::Node(YAML::NodeType::Map);
  for (const auto& k : order) cfg.merged[k] = top[k].first;
  const Where& top_where = layers.back().where;
  auto get = [&](const std::string& k) -> std::pair<YAML::Node, const Where*> {
    auto it = top.find(k);
    if (it != top.end()) return it->second;
    // A missing key of a const map is an undefined node, which tests false.
    const YAML::Node empty(YAML::NodeType::Map);
    return std::pair<YAML::Node, const Where*>{empty["missing"], &top_where};
  };

  if (auto [n, w] = get("name"); n) cfg.name = as_string(*w, n, "name");
  if (auto [n, w] = get("time_limit_s"); n) {
    cfg.time_limit_s = as_float(*w, n, "time_limit_s");
    if (!(cfg.time_limit_s > 0)) type_fail(*w, n, "time_limit_s", "a positive number");
  }
  if (auto [n, w] = get("threads"); n) cfg.threads = as_positive_int(*w, n, "threads");
  if (auto [n, w] = get("isolation"); n) {
    cfg.isolation = as_string(*w, n, "isolation");
    if (cfg.isolation != "none" && cfg.isolation != "process")
      type_fail(*w, n, "isolation", "'none' or 'process'");
  }
  if (auto [n, w] = get("memory_limit_mb"); n) {
    const long long v = as_int(*w, n, "memory_limit_mb");
    if (v < 0) type_fail(*w, n, "memory_limit_mb", "a non-negative int");
    cfg.memory_limit_mb = int(v);
  }
  if (auto [n, w] = get("horizons"); n) cfg.horizons = int_values(*w, n, "horizons");
  {
    auto [s, sw] = get("seeds");
    auto [r, rw] = get("repeats");
    if (s && r) fail(*rw, r, "give either 'seeds' or 'repeats', not both");
    if (r) {
      const int k = as_positive_int(*rw, r, "repeats");
      for (int i = 0; i < k; ++i) cfg.seeds.push_back(uint64_t(i));
    } else if (s) {
      if (s.IsMap()) {
        check_keys(*sw, s, "'seeds'", {"from", "count"});
        if (!s["count"]) fail(*sw, s, "'seeds' range needs 'count' (and optionally 'from')");
        const long long from = s["from"] ? as_int(*sw, s["from"], "seeds.from") : 0;
        if (from < 0) type_fail(*sw, s["from"], "seeds.from", "a non-negative int");
        const int count = as_positive_int(*sw, s["count"], "seeds.count");
        for (int i = 0; i < count; ++i) cfg.seeds.push_back(uint64_t(from + i));
      } else {
        if (s.IsScalar()) type_fail(*sw, s, "seeds", "a list of ints or {from, count}");
        require_list(*sw, s, "seeds");
        for (size_t i = 0; i < s.size(); ++i) {
          const long long v = as_int(*sw, s[i], fmt::format("seeds[{}]", i));
          if (v < 0) type_fail(*sw, s[i], fmt::format("seeds[{}]", i), "a non-negative int");
          cfg.seeds.push_back(uint64_t(v));
        }
      }
    } else {
      cfg.seeds.push_back(0);
    }
  }

  auto [planners, pw] = get("planners");
  if (!planners)
    fail(top_where, layers.back().root, "missing key 'planners' (a list of planner entries)");
  cfg.planners = planners_of(*pw, planners);

  auto [agents, aw] = get("agents");
  std::vector<int> default_agents;
  if (agents) default_agents = int_values(*aw, agents, "agents");
  auto [scen, scw] = get("scenarios");
  auto [maps, mw] = get("maps");
  if (!maps) fail(top_where, layers.back().root, "missing key 'maps' (a list of maps)");
  require_list(*mw, maps, "maps");
  std::map<std::string, std::string> names;  // name -> where
  for (size_t i = 0; i < maps.size(); ++i) {
    const YAML::Node n = maps[i];
    const std::string key = fmt::format("maps[{}]", i);
    std::vector<SweepMap> found;
    // Copies, not assignments: yaml-cpp throws when an undefined node is assigned.
    const YAML::Node empty(YAML::NodeType::Map);
    YAML::Node own_scen = n.IsMap() ? YAML::Node(n["scenarios"]) : YAML::Node(empty["none"]);
    YAML::Node own_agents = n.IsMap() ? YAML::Node(n["agents"]) : YAML::Node(empty["none"]);
    if (n.IsScalar()) {
      for (const auto& f : match_files(*mw, n, key, expand_path(*mw, n, key, n.Scalar())))
        found.push_back(SweepMap{fs::path(f).stem().string(), f, std::nullopt, {}, {}, at(*mw, n)});
    } else if (n.IsMap()) {
      if (n["path"] && n["generate"])
        fail(*mw, n, fmt::format("'{}' takes 'path' or 'generate', not both", key));
      std::string name = n["name"] ? as_string(*mw, n["name"], key + ".name") : "";
      if (n["path"]) {
        check_keys(*mw, n, "'" + key + "'", {"path", "name", "scenarios", "agents"});
        const auto files = match_files(
            *mw, n["path"], key + ".path",
            expand_path(*mw, n["path"], key + ".path", as_string(*mw, n["path"], key + ".path")));
        if (!name.empty() && files.size() > 1)
          fail(*mw, n["name"],
               fmt::format("'{}.name' names one map, but the path matches {}", key, files.size()));
        for (const auto& f : files)
          found.push_back(SweepMap{name.empty() ? fs::path(f).stem().string() : name,
                                   f,
                                   std::nullopt,
                                   {},
                                   {},
                                   at(*mw, n)});
      } else if (n["generate"]) {
        SweepMap m;
        m.generate = generator_of(*mw, n, name);
        m.name = name;
        m.path = "maps/" + name + ".map";
        m.where = at(*mw, n);
        found.push_back(std::move(m));
      } else {
        fail(*mw, n, fmt::format("'{}' needs 'path' (a file or glob) or 'generate'", key));
      }
    } else {
      type_fail(*mw, n, key, "a path, a glob or a map");
    }
    for (auto& m : found) {
      check_name(*mw, n, m.name);
      if (auto it = names.find(m.name); it != names.end())
        fail(*mw, n,
             fmt::format("map '{}' appears twice (also at {}); give one a 'name'", m.name,
                         it->second));
      names[m.name] = m.where;
      if (own_agents) {
        m.agents = int_values(*mw, own_agents, key + ".agents");
      } else if (!default_agents.empty()) {
        m.agents = default_agents;
      } else {
        fail(*mw, n,
             fmt::format("map '{}' has no agent counts: give 'agents' at the top or in "
                         "the map entry",
                         m.name));
      }
      if (own_scen)
        m.scenarios = scenarios_for(ScenarioRule{*mw, own_scen}, m);
      else if (scen)
        m.scenarios = scenarios_for(ScenarioRule{*scw, scen}, m);
      else
        fail(*mw, n,
             fmt::format("map '{}' has no scenarios: give 'scenarios' at the top or in "
                         "the map entry",
                         m.name));
      cfg.maps.push_back(std::move(m));
    }
  }
  return cfg;
}

SweepConfig load_sweep_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the sweep configuration");
  std::stringstream ss;
  ss << in.rdbuf();
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  return parse_sweep_config(ss.str(), path, abs.parent_path().string());
}

}  // namespace mapfbench
