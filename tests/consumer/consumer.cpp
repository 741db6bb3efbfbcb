// A researcher's planner in their own repository: `independent` walks every agent along its own
// shortest path, ignoring the others (valid only when no two paths meet). It registers with the
// installed framework and runs through the installed harness, beside the built-in planners.
//   consumer DATA_DIR    (DATA_DIR: mapfbench's tests/data)
#include <cstdio>
#include <string>

#include "mapfbench/distance_table.hpp"
#include "mapfbench/harness/run.hpp"
#include "mapfbench/planner.hpp"

namespace consumer {
namespace {

class IndependentPlanner final : public mapfbench::Planner {
 public:
  IndependentPlanner(mapfbench::Params& params, const mapfbench::Context&)
      : max_steps_(params.get<int>("max_steps", 500, "give up after this many steps")) {}

  mapfbench::Capabilities capabilities() const override { return {}; }

  mapfbench::PlanResult solve(const mapfbench::Instance& inst, const mapfbench::Budget& budget,
                              mapfbench::Observer& obs) override {
    mapfbench::PlanResult r;
    mapfbench::DistanceTable dist(*inst.grid, inst.goals);  // lazy: get() fills it in
    r.solution.push_back(inst.starts);
    for (int t = 0; t < max_steps_ && !budget.expired(); ++t) {
      const mapfbench::Config& cur = r.solution.back();
      if (cur == inst.goals) {
        obs.improved(0);
        r.status = mapfbench::Status::solved;
        return r;
      }
      mapfbench::Config next = cur;
      for (size_t i = 0; i < cur.size(); ++i)
        for (int32_t v : inst.grid->neighbors(cur[i]))
          if (dist.get(int(i), v) < dist.get(int(i), next[i])) next[i] = v;
      r.solution.push_back(std::move(next));
    }
    r.status = mapfbench::Status::timeout;
    return r;
  }

 private:
  int max_steps_;
};

}  // namespace
}  // namespace consumer

MAPFBENCH_REGISTER(mapfbench::Planner, consumer::IndependentPlanner, "independent",
                   "every agent on its own shortest path, others ignored (a consumer's example)")

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

mapfbench::Json run(const std::string& planner, const std::string& map, const std::string& scen,
                    int agents) {
  mapfbench::RunSpec spec;
  spec.planner = planner;
  spec.map_path = map;
  spec.scen_path = scen;
  spec.agents = agents;
  spec.time_limit_s = 10;
  const mapfbench::Json rec = mapfbench::run_one(spec).record;
  std::printf("%s on %s, %d agents: success=%s valid=%s soc=%s%s\n", planner.c_str(),
              map.substr(map.rfind('/') + 1).c_str(), agents, rec["success"].dump().c_str(),
              rec["valid"].dump().c_str(), rec.value("soc", mapfbench::Json()).dump().c_str(),
              rec.contains("error") && !rec["error"].is_null()
                  ? (" error=" + rec["error"].dump()).c_str()
                  : "");
  return rec;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DATA_DIR\n");
    return 2;
  }
  const std::string data = argv[1];
  const auto& reg = mapfbench::Registry<mapfbench::Planner>::instance();
  expect(reg.contains("independent"), "the consumer's planner is registered");
  for (const char* builtin : {"pibt", "lacam", "lacam_star", "fhhf"})
    expect(reg.contains(builtin), std::string("the built-in planner '") + builtin + "' is linked");

  const std::string empty_map = data + "/empty-8-8.map",
                    empty_scen = data + "/empty-8-8-random-1.scen";
  const mapfbench::Json one = run("independent", empty_map, empty_scen, 1);
  expect(one["success"] == true && one["valid"] == true, "independent solves one agent, validated");
  // Two agents swapping ends of a corridor: independent paths collide, and the installed
  // harness's validator must say so.
  const mapfbench::Json swap =
      run("independent", data + "/corridor.map", data + "/corridor.scen", 2);
  expect(swap["valid"] == false && swap["success"] == false,
         "the validator rejects independent's colliding corridor solution");
  const mapfbench::Json pibt = run("pibt", empty_map, empty_scen, 8);
  expect(pibt["success"] == true && pibt["valid"] == true, "built-in pibt solves 8 agents");
  return failures == 0 ? 0 : 1;
}
