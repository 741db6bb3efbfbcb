// Lifelong instances: the League of Robot Runners reader (what it reads, what it notes as not
// simulated, and every error located by file and line) and the random generator.
#include "mapfbench/harness/lifelong_problem.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "mapfbench/error.hpp"
#include "mapfbench/harness/generators.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

namespace fs = std::filesystem;

const std::string kTiny = "lifelong/tiny.domain/tiny_4.json";

TEST(LorrProblem, ReadsTheTinyProblem) {
  const LifelongInstance inst = load_lorr_problem(testing::data_path(kTiny));
  EXPECT_EQ(inst.num_agents(), 4);  // teamSize: the first 4 of the 5 listed
  EXPECT_EQ(inst.starts, (Config{0, 7, 16, 23}));
  EXPECT_EQ(inst.num_tasks(), 12);
  EXPECT_EQ(std::vector<int32_t>(inst.task(2).begin(), inst.task(2).end()),
            (std::vector<int32_t>{8, 31, 46}));
  EXPECT_EQ(inst.reveal, 6);            // numTasksReveal 1.5 x 4
  EXPECT_TRUE(inst.grid->passable(0));  // an 'E' cell
  EXPECT_EQ(fs::path(inst.map_path).filename(), "tiny-8-6.map");
  ASSERT_EQ(inst.notes.size(), 3u);
  EXPECT_EQ(inst.notes[0],
            "action model: the start kit's rotation model (orientations; forward and turn "
            "actions of agentCounter=3 ticks each) is not simulated: agents wait or move to a "
            "4-neighbour, one cell per step");
  EXPECT_EQ(inst.notes[1],
            "delays: delayConfig (eventModel=bernoulli, pDelay=0.01, minDelay=1, maxDelay=4, "
            "durationModel=uniform) is not simulated: no agent is ever delayed");
  EXPECT_EQ(inst.notes[2], "map: 'E' (emitter) cells are read as free cells");
  EXPECT_NO_THROW(inst.validate());
}

TEST(LorrProblem, AgentsOverrideTakesTheFirstOnes) {
  const LifelongInstance inst = load_lorr_problem(testing::data_path(kTiny), 5);
  EXPECT_EQ(inst.num_agents(), 5);
  EXPECT_EQ(inst.reveal, 7);  // int(1.5 x 5)
  EXPECT_EQ(inst.notes.back(), "agents: the first 5 of the agents file (teamSize 4)");
}

// A copy of the tiny problem in a scratch folder, with one file replaced, for the error tests.
class LorrErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mapfbench-lorr-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::copy(fs::path(testing::data_path("lifelong/tiny.domain")), dir_,
             fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void put(const std::string& rel, const std::string& text) { std::ofstream(dir_ / rel) << text; }
  std::string file(const std::string& rel) const { return (dir_ / rel).string(); }
  std::string error(int agents = 0) const {
    try {
      load_lorr_problem(file("tiny_4.json"), agents);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }
  std::string json(const std::string& team = "4", const std::string& extra = "") const {
    return "{\n  \"mapFile\": \"maps/tiny-8-6.map\",\n  \"agentFile\": "
           "\"agents/tiny_4.agents\",\n  \"teamSize\": " +
           team + ",\n  \"taskFile\": \"tasks/tiny_12.tasks\"" + extra + "\n}\n";
  }
  fs::path dir_;
};

TEST_F(LorrErrors, BadJsonNamesTheLine) {
  put("tiny_4.json", "{\n  \"mapFile\": \"maps/tiny-8-6.map\",\n  \"teamSize\": ,\n}\n");
  const std::string e = error();
  EXPECT_EQ(e.rfind(file("tiny_4.json") + ":3: not valid JSON: ", 0), 0u) << e;
}

TEST_F(LorrErrors, MissingAndMistypedKeys) {
  put("tiny_4.json", "{\n  \"mapFile\": \"maps/tiny-8-6.map\"\n}\n");
  EXPECT_EQ(error(), file("tiny_4.json") + ":1: missing key 'agentFile' (a file name)");
  put("tiny_4.json", json("\"four\""));
  EXPECT_EQ(error(), file("tiny_4.json") + ":4: 'teamSize' expects an int >= 1, got \"four\"");
  put("tiny_4.json", json("9"));
  EXPECT_EQ(error(), file("tiny_4.json") + ":4: 'teamSize' is 9, but " +
                         file("agents/tiny_4.agents") + " lists only 5 agents");
  put("tiny_4.json", json("4", ",\n  \"numTasksReveal\": 0.1"));
  EXPECT_EQ(error(), file("tiny_4.json") + ":6: numTasksReveal x agents = 0.1 x 4 reveals no task");
  put("tiny_4.json", json("4", ",\n  \"numTasksReveal\": -1"));
  EXPECT_EQ(error(), file("tiny_4.json") + ":6: 'numTasksReveal' expects a number > 0, got -1");
}

TEST_F(LorrErrors, MissingFiles) {
  fs::remove(file("tasks/tiny_12.tasks"));
  EXPECT_EQ(error(), file("tasks/tiny_12.tasks") + ": cannot open tasks file");
}

TEST_F(LorrErrors, AgentsFile) {
  put("agents/tiny_4.agents", "# comment\n3\n0\n7\n");
  EXPECT_EQ(error(), file("agents/tiny_4.agents") + ":4: the file announces 3 agents but lists 2");
  put("agents/tiny_4.agents", "# comment\nmany\n");
  EXPECT_EQ(error(), file("agents/tiny_4.agents") +
                         ":2: expected the number of agents (an int >= 0), got 'many'");
  put("agents/tiny_4.agents", "# comment\n4\n0\n9\n16\n23\n");
  EXPECT_EQ(error(),
            file("agents/tiny_4.agents") + ":4: start cell 9 (row 1, column 1) is blocked");
  put("agents/tiny_4.agents", "# comment\n4\n0\n48\n16\n23\n");
  EXPECT_EQ(error(), file("agents/tiny_4.agents") +
                         ":4: start cell 48 is outside the 8x6 map (cells 0..47)");
  put("agents/tiny_4.agents", "# comment\n4\n0\n7\n7\n23\n");
  EXPECT_EQ(error(), file("agents/tiny_4.agents") +
                         ":5: agent 2 starts on cell 7, as agent 1 does (line 4)");
  put("agents/tiny_4.agents", "# comment\n4\n0\n7\nx7\n23\n");
  EXPECT_EQ(error(), file("agents/tiny_4.agents") +
                         ":5: expected the start cell as a linear index, got 'x7'");
  put("agents/tiny_4.agents", "# comment\n4\n0\n7\n16\n23\n");
  EXPECT_EQ(error(5),
            file("agents/tiny_4.agents") + ":2: 5 agents requested, but the file lists 4");
}

TEST_F(LorrErrors, TasksFile) {
  put("tasks/tiny_12.tasks", "# c\n2\n3,4\n5,,6\n");
  EXPECT_EQ(error(),
            file("tasks/tiny_12.tasks") + ":4: expected the errand cell as a linear index, got ''");
  put("tasks/tiny_12.tasks", "# c\n2\n3,4\n5,6,\n");
  EXPECT_EQ(error(),
            file("tasks/tiny_12.tasks") + ":4: a task line ends with ',' (an empty errand)");
  put("tasks/tiny_12.tasks", "# c\n2\n3,4\n5,10\n");
  EXPECT_EQ(error(),
            file("tasks/tiny_12.tasks") + ":4: errand cell 10 (row 1, column 2) is blocked");
  put("tasks/tiny_12.tasks", "# c\n0\n");
  EXPECT_EQ(error(), file("tasks/tiny_12.tasks") + ":2: the file lists no tasks");
}

TEST_F(LorrErrors, UnreachableErrand) {
  // A wall of '@' cuts the right column off; the agents start on the left.
  put("maps/tiny-8-6.map",
      "type octile\nheight 6\nwidth 8\nmap\n......@.\n......@.\n......@.\n......@.\n......@.\n"
      "......@.\n");
  put("agents/tiny_4.agents", "# c\n4\n0\n1\n2\n3\n");
  put("tasks/tiny_12.tasks", "# c\n2\n3,4\n5,15\n");
  EXPECT_EQ(error(), file("tasks/tiny_12.tasks") +
                         ":4: errand cell 15 (row 1, column 7) cannot be reached from the agents' "
                         "starts");
}

TEST_F(LorrErrors, UnknownKeysAndVersionsAreNoted) {
  put("tiny_4.json", json("4", ",\n  \"version\": \"2024 LoRR\",\n  \"futureKey\": 1"));
  const LifelongInstance inst = load_lorr_problem(file("tiny_4.json"));
  ASSERT_EQ(inst.notes.size(), 4u);
  EXPECT_EQ(inst.notes[0].substr(0, 50), "action model: the start kit's rotation model (orie");
  EXPECT_NE(inst.notes[0].find("agentCounter=10"), std::string::npos);  // the start kit default
  EXPECT_EQ(inst.notes[2], "version \"2024 LoRR\" read as the 2026 LoRR format");
  EXPECT_EQ(inst.notes[3], "key 'futureKey' is not read (unknown to us)");
  EXPECT_EQ(inst.reveal, 4);  // numTasksReveal defaults to 1
}

TEST(LifelongGenerator, PureFunctionOfTheSeed) {
  auto grid = std::make_shared<const Grid>(generate_random_map(16, 16, 0.2, 1));
  LifelongGeneratorSpec spec;
  spec.agents = 20;
  spec.seed = 3;
  spec.errands = 2;
  const LifelongInstance a = generate_lifelong(grid, "r.map", spec);
  const LifelongInstance b = generate_lifelong(grid, "r.map", spec);
  EXPECT_EQ(a.starts, b.starts);
  EXPECT_EQ(a.errands, b.errands);
  EXPECT_EQ(a.num_tasks(), 200);
  EXPECT_EQ(a.task(7).size(), 2u);
  EXPECT_EQ(a.reveal, 30);
  spec.seed = 4;
  EXPECT_NE(generate_lifelong(grid, "r.map", spec).starts, a.starts);
  EXPECT_EQ(a.source, "generated: map=r.map agents=20 tasks_seed=3 tasks=200 errands=2 reveal=1.5");
}

TEST(LifelongGenerator, TooManyAgents) {
  auto grid = testing::grid_from_rows({"...", "@@@", "..."});
  LifelongGeneratorSpec spec;
  spec.agents = 4;
  try {
    generate_lifelong(grid, "x.map", spec);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "x.map: 4 agents do not fit: the largest connected component has 3 cells");
  }
}

// The League of Robot Runners example problems: LORR_DIR, else a `lorr` folder beside the
// benchmark data folder (where the data is laid out for development and CI).
TEST(LorrProblem, ExampleProblemsLoad) {
  std::string dir;
  if (const char* env = std::getenv("LORR_DIR"); env && *env) {
    dir = env;
  } else if (const std::string bench = testing::bench_dir_or_empty(); !bench.empty()) {
    fs::path data = fs::path(bench).lexically_normal();
    if (!data.has_filename()) data = data.parent_path();  // a trailing '/'
    const fs::path beside = data.parent_path() / "lorr";
    if (fs::is_directory(beside)) dir = beside.string();
  }
  if (dir.empty()) GTEST_SKIP() << "LORR_DIR is not set and no lorr folder beside the benchmark";
  int found = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    const LifelongInstance inst = load_lorr_problem(e.path().string());
    EXPECT_NO_THROW(inst.validate()) << e.path();
    EXPECT_GE(inst.reveal, inst.num_agents()) << e.path();
    ++found;
  }
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace mapfbench
