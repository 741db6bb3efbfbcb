// Golden files: a few tiny fixed runs whose solutions are checked in (tests/golden/) and compared
// byte for byte, so any change in a planner's output is seen. With MAPFBENCH_REGENERATE_GOLDEN=1
// the test writes the files instead (scripts/regenerate-golden.sh does that, on purpose only).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/lacam_format.hpp"
#include "mapfbench/planner.hpp"
#include "mapfbench/validator.hpp"

namespace mapfbench {
namespace {

const std::string kRoot = MAPFBENCH_SOURCE_DIR;

struct GoldenRun {
  std::string id, planner, map, scen;
  int agents = 0;
  uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> params;
};

// What GoogleTest prints for a parameter (its id), instead of the struct's bytes.
void PrintTo(const GoldenRun& g, std::ostream* os) { *os << g.id; }

std::vector<GoldenRun> load_manifest() {
  const std::string path = kRoot + "/tests/golden/manifest.tsv";
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the golden manifest");
  std::vector<GoldenRun> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    GoldenRun g;
    std::string params;
    if (!(ss >> g.id >> g.planner >> g.map >> g.scen >> g.agents >> g.seed >> params))
      throw Error(path, line_no, "expected id planner map scen agents seed params");
    if (params != "-") {
      std::istringstream ps(params);
      std::string kv;
      while (std::getline(ps, kv, ',')) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw Error(path, line_no, "bad parameter '" + kv + "'");
        g.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      }
    }
    out.push_back(std::move(g));
  }
  return out;
}

// The run exactly as the manifest header describes it, written as LaCAM text with comp_time=0
// (the only field that is not a function of the inputs).
std::string golden_text(const GoldenRun& g) {
  const Instance inst = Instance::load(kRoot + "/" + g.map, kRoot + "/" + g.scen, g.agents);
  Params p = Params::from_yaml(YAML::Node(), "planner '" + g.planner + "'");
  for (const auto& [k, v] : g.params) p.set(k, v);
  auto planner = Registry<Planner>::instance().create(g.planner, p, Context{g.seed, 1});
  p.finish();
  Observer obs;
  PlanResult r;
  tbb::task_arena arena(1);
  arena.execute([&] { r = planner->solve(inst, Budget::seconds(60).with_max_nodes(20000), obs); });
  if (r.status != Status::solved) throw Error(g.id + ": not solved: " + r.message);
  if (const auto v = validate(inst, r.solution)) throw Error(g.id + ": invalid: " + v->message);
  Instance named = inst;
  named.map_path = g.map;
  std::ostringstream out;
  write_lacam(out, *inst.grid, make_lacam_result(named, r.solution, g.planner, 0, g.seed));
  return out.str();
}

class Golden : public ::testing::TestWithParam<GoldenRun> {};

TEST_P(Golden, SolutionMatchesTheCheckedInFile) {
  const GoldenRun& g = GetParam();
  if (!Registry<Planner>::instance().contains(g.planner))
    GTEST_SKIP() << "planner '" << g.planner << "' is not registered in this build";
  const std::string path = kRoot + "/tests/golden/" + g.id + ".txt";
  const std::string text = golden_text(g);
  const char* regen = std::getenv("MAPFBENCH_REGENERATE_GOLDEN");
  if (regen && std::string(regen) == "1") {
    std::ofstream(path) << text;
    GTEST_SKIP() << "regenerated " << path;
  }
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " does not exist yet: run scripts/regenerate-golden.sh " << g.id;
  std::ifstream in(path);
  std::stringstream want;
  want << in.rdbuf();
  EXPECT_EQ(text, want.str()) << "the solution of " << g.id << " changed; if on purpose, run "
                              << "scripts/regenerate-golden.sh " << g.id << " and commit";
}

std::string golden_name(const ::testing::TestParamInfo<GoldenRun>& param) {
  std::string n = param.param.id;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Manifest, Golden, ::testing::ValuesIn(load_manifest()), golden_name);

}  // namespace
}  // namespace mapfbench
