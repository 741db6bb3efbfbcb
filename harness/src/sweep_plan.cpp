// Sweep expansion: planner variants (cartesian product of swept parameters and horizons),
// instances, matched budgets, run ids, and the shard partition.
#include "mapfbench/harness/sweep_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "fnv1a.hpp"
#include "mapfbench/error.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

std::string scalar_text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Replaces {key} by the variant's resolved value of key; swept keys the template leaves out are
// appended ("-value"), so two swept variants can never share a label by accident.
std::string make_label(const SweepPlannerEntry& e, const Json& resolved,
                       const std::vector<std::string>& swept) {
  std::string out;
  std::set<std::string> used;
  const std::string& t = e.label;
  for (size_t i = 0; i < t.size();) {
    if (t[i] == '{') {
      const size_t end = t.find('}', i);
      if (end == std::string::npos)
        throw Error(
            fmt::format("{}: planners[{}].label '{}': unterminated '{{'", e.where, e.index, t));
      const std::string key = t.substr(i + 1, end - i - 1);
      if (!resolved.contains(key))
        throw Error(
            fmt::format("{}: planners[{}].label '{}': '{{{}}}' is not a parameter of "
                        "planner '{}'",
                        e.where, e.index, t, key, e.planner));
      out += scalar_text(resolved[key]);
      used.insert(key);
      i = end + 1;
    } else {
      out += t[i++];
    }
  }
  for (const auto& k : swept)
    if (!used.count(k) && k != "horizon") {
      out += '-';
      out += scalar_text(resolved[k]);
    }
  return out;
}

// Builds the planner of one variant once, so bad names and parameters fail at expansion.
void resolve_variant(const SweepConfig& cfg, const SweepPlannerEntry& e, SweepVariant& v) {
  RunSpec spec;
  spec.planner = e.planner;
  spec.params = v.params;
  spec.param_sources = v.sources;
  spec.threads = e.threads.value_or(cfg.threads);
  try {
    ResolvedPlanner rp = resolve_planner(spec);
    v.resolved = rp.params;
    v.components = rp.components;
  } catch (const Error& err) {
    const std::string msg = err.what();
    // Parameter errors already start with the parameter's own file:line.
    const std::string file = e.where.substr(0, e.where.rfind(':'));
    if (msg.rfind(file + ":", 0) == 0) throw;
    throw Error(fmt::format("{}: planners[{}] ('{}'): {}", e.where, e.index, e.label, msg));
  }
}

// `a` x `b`, saturating: sizes are compared with max_runs, never computed past it.
uint64_t mul_sat(uint64_t a, uint64_t b) {
  uint64_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? std::numeric_limits<uint64_t>::max() : r;
}

uint64_t add_sat(uint64_t a, uint64_t b) {
  uint64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? std::numeric_limits<uint64_t>::max() : r;
}

std::string plural(uint64_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

std::string count_text(uint64_t n) {
  return n == std::numeric_limits<uint64_t>::max() ? "more than 10^19" : std::to_string(n);
}

// The swept parameters of an entry must not multiply past max_runs: checked before a single
// combination is built.
void check_combinations(const SweepConfig& cfg, const SweepPlannerEntry& e) {
  uint64_t n = 1;
  std::string factors;
  for (const auto& p : e.params) {
    if (!p.swept) continue;
    n = mul_sat(n, p.values.size());
    factors +=
        fmt::format("{}{} values of {}", factors.empty() ? "" : " x ", p.values.size(), p.key);
  }
  if (n > cfg.max_runs)
    throw Error(
        fmt::format("{}: planners[{}] ('{}') sweeps {} = {} combinations, more than "
                    "max_runs ({}); raise max_runs (the key, or --max-runs) if you "
                    "mean it",
                    e.where, e.index, e.label, factors, count_text(n), cfg.max_runs));
}

std::vector<SweepVariant> variants_of(const SweepConfig& cfg, const SweepPlannerEntry& e) {
  check_combinations(cfg, e);
  // Cartesian product, first key slowest, so the order follows the file.
  std::vector<std::vector<size_t>> combos{{}};
  for (const auto& p : e.params) {
    std::vector<std::vector<size_t>> next;
    for (const auto& c : combos)
      for (size_t j = 0; j < p.values.size(); ++j) {
        auto d = c;
        d.push_back(j);
        next.push_back(std::move(d));
      }
    combos = std::move(next);
  }
  std::vector<std::string> swept;
  bool explicit_horizon = false;
  for (const auto& p : e.params) {
    if (p.swept) swept.push_back(p.key);
    if (p.key == "horizon") explicit_horizon = true;
  }
  std::vector<SweepVariant> out;
  for (const auto& c : combos) {
    SweepVariant base;
    base.entry = e.index;
    for (size_t k = 0; k < e.params.size(); ++k) {
      base.params.emplace_back(e.params[k].key, e.params[k].values[c[k]]);
      base.sources.push_back(e.params[k].where);
    }
    resolve_variant(cfg, e, base);
    // The horizon rule: the sweep's horizons apply to every planner that declares a `horizon`
    // parameter, unless its entry sets `horizon` itself; other planners run once per instance.
    base.takes_horizon = base.resolved.contains("horizon");
    if (base.takes_horizon && !explicit_horizon && !cfg.horizons.empty()) {
      if (mul_sat(combos.size(), cfg.horizons.size()) > cfg.max_runs)
        throw Error(fmt::format(
            "{}: planners[{}] ('{}') has {} parameter combinations x {} "
            "horizons, more than max_runs ({}); raise max_runs (the key, or "
            "--max-runs) if you mean it",
            e.where, e.index, e.label, combos.size(), cfg.horizons.size(), cfg.max_runs));
      for (int h : cfg.horizons) {
        SweepVariant v = base;
        v.params.emplace_back("horizon", YAML::Node(h));
        v.sources.push_back(cfg.source + " (horizons)");
        resolve_variant(cfg, e, v);
        v.horizon = h;
        v.label = make_label(e, v.resolved, swept);
        out.push_back(std::move(v));
      }
    } else {
      if (base.takes_horizon && base.resolved["horizon"].is_number_integer())
        base.horizon = base.resolved["horizon"].get<int>();
      base.label = make_label(e, base.resolved, swept);
      out.push_back(std::move(base));
    }
  }
  return out;
}

// What expansion builds up, instance by instance.
struct Expansion {
  explicit Expansion(const SweepConfig& c) : cfg(c) {}

  const SweepConfig& cfg;
  fs::path out;  // generated maps and scenarios are written below it
  SweepPlan plan;
  std::vector<std::vector<size_t>> by_entry;  // planner entry -> its variants (plan.variants)
  std::set<std::string> ids;                  // every run_id so far
  uint64_t digest = kFnv1aOffset;
};

// Every entry's variants, in entry order; the variants of all entries together are runs of one
// instance already, so they too stay within max_runs.
void add_variants(Expansion& x) {
  x.by_entry.resize(x.cfg.planners.size());
  for (const auto& e : x.cfg.planners) {
    for (auto& v : variants_of(x.cfg, e)) {
      x.by_entry[size_t(e.index)].push_back(x.plan.variants.size());
      x.plan.variants.push_back(std::move(v));
    }
    if (x.plan.variants.size() > x.cfg.max_runs)
      throw Error(
          fmt::format("{}: planners[0..{}] have {} variants together, more than "
                      "max_runs ({}); raise max_runs (the key, or --max-runs) if you "
                      "mean it",
                      e.where, e.index, x.plan.variants.size(), x.cfg.max_runs));
  }
}

// Two entries must not produce the same (label, horizon): results could not tell them apart.
void check_variant_labels(const Expansion& x) {
  std::map<std::pair<std::string, int>, int> seen;  // (label, horizon) -> entry
  for (const auto& v : x.plan.variants) {
    const auto key = std::make_pair(v.label, v.horizon.value_or(-1));
    if (auto it = seen.find(key); it != seen.end() && it->second != v.entry) {
      const auto& e = x.cfg.planners[size_t(v.entry)];
      throw Error(
          fmt::format("{}: planners[{}] and planners[{}] both produce runs labelled "
                      "'{}'; make the labels distinct",
                      e.where, it->second, v.entry, v.label));
    }
    seen[key] = v.entry;
  }
}

// One instance of the product: map, scenario, agent count, seed.
struct SweepInstance {
  const SweepMap& map;
  const SweepScenario& scen;
  int agents;
  uint64_t seed;
};

SweepRun make_run(const Expansion& x, const SweepInstance& inst, size_t vi) {
  const auto place = [&](const std::string& p, bool generated) {
    return generated ? (x.out / p).lexically_normal().string() : p;
  };
  const SweepVariant& v = x.plan.variants[vi];
  const SweepPlannerEntry& e = x.cfg.planners[size_t(v.entry)];
  SweepRun r;
  r.spec.planner = e.planner;
  r.spec.label = v.label;
  r.spec.params = v.params;
  r.spec.param_sources = v.sources;
  r.spec.map_path = place(inst.map.path, inst.map.generate.has_value());
  r.spec.scen_path = place(inst.scen.path, inst.scen.generated);
  r.spec.agents = inst.agents;
  r.spec.seed = inst.seed;
  r.spec.threads = e.threads.value_or(x.cfg.threads);
  r.spec.time_limit_s = e.time_limit_s.value_or(x.cfg.time_limit_s);
  r.spec.step_time_limit_ms =
      e.step_time_limit_ms ? e.step_time_limit_ms : x.cfg.step_time_limit_ms;
  r.map_name = inst.map.name;
  r.horizon = v.horizon;
  r.entry = v.entry;
  r.variant = vi;
  r.budget_scale = e.budget_scale;
  return r;
}

// The fixed-limit runs of one instance, each the first run of its own unit.
std::vector<std::vector<SweepRun>> fixed_limit_units(const Expansion& x,
                                                     const SweepInstance& inst) {
  std::vector<std::vector<SweepRun>> units;
  for (const auto& e : x.cfg.planners) {
    if (!e.budget_match.empty()) continue;
    for (size_t vi : x.by_entry[size_t(e.index)]) {
      SweepRun r = make_run(x, inst, vi);
      r.run_id = make_run_id(r.spec, x.plan.variants[vi].resolved);
      units.push_back({std::move(r)});
    }
  }
  return units;
}

// Whether variant `v` of the budgeted entry `e` gets its budget from fixed-limit variant `mv`: `mv`
// has the label `e` matches (its entry's as written, or its own expanded one) and, when both
// have a horizon, the same horizon.
bool budget_pairs(const Expansion& x, const SweepPlannerEntry& e, const SweepVariant& v,
                  const SweepVariant& mv) {
  const bool label_ok =
      x.cfg.planners[size_t(mv.entry)].label == e.budget_match || mv.label == e.budget_match;
  // A horizon-aware matched variant pairs with the run of its own horizon.
  return label_ok && !(v.horizon && mv.horizon && *v.horizon != *mv.horizon);
}

// A budget.match that names no entry's label as written (sweep_config let it through) must name
// an expanded label, of an entry with a fixed time limit other than its own.
void check_expanded_matches(const Expansion& x) {
  for (const auto& e : x.cfg.planners) {
    if (e.budget_match.empty()) continue;
    const auto written = std::find_if(x.cfg.planners.begin(), x.cfg.planners.end(),
                                      [&](const auto& o) { return o.label == e.budget_match; });
    if (written != x.cfg.planners.end()) continue;  // checked with the config
    const auto v = std::find_if(x.plan.variants.begin(), x.plan.variants.end(),
                                [&](const auto& o) { return o.label == e.budget_match; });
    const std::string where = e.budget_match_where.empty() ? e.where : e.budget_match_where;
    if (v == x.plan.variants.end()) {
      std::string labels;
      std::set<std::string> listed;
      for (const auto& o : x.cfg.planners)
        if (listed.insert(o.label).second) labels += (labels.empty() ? "" : ", ") + o.label;
      for (const auto& o : x.plan.variants)
        if (listed.insert(o.label).second) labels += ", " + o.label;
      throw Error(
          fmt::format("{}: 'planners[{}].budget.match': no planner entry or variant "
                      "labelled '{}'; labels: {}",
                      where, e.index, e.budget_match, labels));
    }
    if (v->entry == e.index)
      throw Error(fmt::format("{}: 'planners[{}]' matches its own budget", where, e.index));
    if (!x.cfg.planners[size_t(v->entry)].budget_match.empty())
      throw Error(
          fmt::format("{}: 'planners[{}].budget.match': '{}' has a matched budget itself; "
                      "match a planner with a fixed time limit",
                      where, e.index, e.budget_match));
  }
}

// How many runs the expansion will have, computed from the counts alone before any run is
// built, and refused past max_runs with the factors of the product in the message.
void check_run_count(const Expansion& x) {
  const SweepConfig& cfg = x.cfg;
  uint64_t fixed = 0, matched = 0;  // runs per instance
  for (const auto& e : cfg.planners)
    for (size_t vi : x.by_entry[size_t(e.index)]) {
      if (e.budget_match.empty()) {
        ++fixed;
        continue;
      }
      for (const auto& u : cfg.planners)
        if (u.budget_match.empty())
          for (size_t ui : x.by_entry[size_t(u.index)])
            if (budget_pairs(x, e, x.plan.variants[vi], x.plan.variants[ui])) ++matched;
    }
  uint64_t instances = 0;  // map x agent count x scenario
  bool uniform = true;
  for (const auto& m : cfg.maps) {
    instances = add_sat(instances, mul_sat(m.agents.size(), m.scenarios.size()));
    uniform = uniform && m.agents.size() == cfg.maps[0].agents.size() &&
              m.scenarios.size() == cfg.maps[0].scenarios.size();
  }
  const uint64_t per_instance = fixed + matched;
  const uint64_t total = mul_sat(mul_sat(instances, cfg.seeds.size()), per_instance);
  if (total <= cfg.max_runs) return;
  const std::string inst =
      uniform && !cfg.maps.empty()
          ? fmt::format("{} x {} x {}", plural(cfg.maps.size(), "map"),
                        plural(cfg.maps[0].agents.size(), "agent count"),
                        plural(cfg.maps[0].scenarios.size(), "scenario"))
          : fmt::format("{} instances (maps x agent counts x scenarios, per map)", instances);
  const std::string runs =
      matched > 0 ? fmt::format("{} runs per instance ({} + {} budget-matched)", per_instance,
                                plural(fixed, "planner variant"), matched)
                  : plural(per_instance, "planner variant");
  throw Error(fmt::format(
      "{}: the sweep expands to {} runs = {} x {} x {}, more than "
      "max_runs ({}); raise max_runs (the key, or --max-runs) if you mean it",
      cfg.source, count_text(total), inst, plural(cfg.seeds.size(), "seed"), runs, cfg.max_runs));
}

// Adds every budget-matched variant to each unit whose first run has the label it matches.
void add_matched_runs(const Expansion& x, const SweepInstance& inst,
                      std::vector<std::vector<SweepRun>>& units) {
  for (const auto& e : x.cfg.planners) {
    if (e.budget_match.empty()) continue;
    for (size_t vi : x.by_entry[size_t(e.index)]) {
      const SweepVariant& v = x.plan.variants[vi];
      for (auto& unit : units) {
        if (!budget_pairs(x, e, v, x.plan.variants[unit[0].variant])) continue;
        SweepRun r = make_run(x, inst, vi);
        const std::string& mid = unit[0].run_id;
        r.spec.budget_match = e.budget_match + "@" + mid;
        r.spec.matched_run_id = mid;
        r.run_id = make_run_id(r.spec, v.resolved);
        unit.push_back(std::move(r));
      }
    }
  }
}

// Appends the units to the plan; a run_id seen before means two entries ask for one run.
void append_units(Expansion& x, std::vector<std::vector<SweepRun>>& units) {
  for (auto& u : units) {
    std::vector<size_t> idx;
    const size_t first = x.plan.runs.size();
    for (auto& r : u) {
      if (!x.ids.insert(r.run_id).second)
        throw Error(
            fmt::format("{}: planners[{}] ('{}') repeats a run of another entry "
                        "(same planner and parameters, run_id {}); remove one",
                        x.cfg.planners[size_t(r.entry)].where, r.entry, r.spec.label, r.run_id));
      x.digest = fnv1a(r.run_id + "\n", x.digest);
      r.unit = x.plan.units.size();
      idx.push_back(x.plan.runs.size());
      x.plan.runs.push_back(std::move(r));
    }
    for (size_t k = 1; k < idx.size(); ++k) x.plan.runs[idx[k]].matched = first;
    x.plan.units.push_back(std::move(idx));
  }
}

}  // namespace

SweepPlan expand_sweep(const SweepConfig& cfg, const std::string& out_dir) {
  Expansion x(cfg);
  add_variants(x);
  check_variant_labels(x);
  check_expanded_matches(x);
  check_run_count(x);
  x.out = fs::absolute(out_dir.empty() ? fs::path(".") : fs::path(out_dir));
  for (const auto& m : cfg.maps)
    for (int agents : m.agents)
      for (const auto& s : m.scenarios)
        for (uint64_t seed : cfg.seeds) {
          // The runs of one instance: fixed-limit runs first, each its own unit; then every
          // budget-matched variant once per run of the label it matches.
          const SweepInstance inst{m, s, agents, seed};
          auto units = fixed_limit_units(x, inst);
          add_matched_runs(x, inst, units);
          append_units(x, units);
        }
  if (x.plan.runs.empty()) throw Error(cfg.source + ": the sweep expands to no runs");
  x.plan.digest = fmt::format("{:016x}", x.digest);
  return std::move(x.plan);
}

std::vector<size_t> shard_units(const SweepPlan& plan, int index, int count) {
  if (count < 1 || index < 0 || index >= count)
    throw Error(fmt::format("--shard {}/{}: need 0 <= I < N", index, count));
  std::vector<size_t> out;
  for (size_t u = size_t(index); u < plan.units.size(); u += size_t(count)) out.push_back(u);
  return out;
}

std::string describe_run(const SweepPlan& plan, const SweepRun& run) {
  std::string limit;
  if (run.matched) {
    // Name the matched run and its horizon: a matched baseline has none of its own, but its
    // budget depends on the matched run's.
    const SweepRun& m = plan.runs[*run.matched];
    limit = fmt::format("budget=total_ms({} {}{}) limit={}s", m.run_id, m.spec.label,
                        m.horizon ? fmt::format(" H={}", *m.horizon) : "", run.spec.time_limit_s);
  } else {
    limit = fmt::format("limit={}s", run.spec.time_limit_s);
  }
  return fmt::format("{}  {:<22} {:<24} {:<28} N={:<5} seed={:<3} H={:<3} threads={} {}",
                     run.run_id, run.spec.label, run.map_name,
                     fs::path(run.spec.scen_path).filename().string(), run.spec.agents,
                     run.spec.seed, run.horizon ? std::to_string(*run.horizon) : "-",
                     run.spec.threads, limit);
}

}  // namespace mapfbench
