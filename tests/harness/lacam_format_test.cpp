// The LaCAM result format: the exact text the published planners write, a write/read round trip
// that gives back the same solution, and the reader's errors (file and line).
#include "mapfbench/harness/lacam_format.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mapfbench/error.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

class LacamFormatTest : public ::testing::Test {
 protected:
  LacamFormatTest()
      : g_(testing::grid_from_rows({"....", "...."})),
        inst_(testing::make_instance(g_, {{0, 0}, {3, 1}}, {{2, 0}, {3, 0}})) {
    inst_.map_path = "/some/dir/tiny.map";
    sol_ = {{c(0, 0), c(3, 1)}, {c(1, 0), c(3, 0)}, {c(2, 0), c(3, 0)}};
  }
  int32_t c(int x, int y) const { return g_->id(x, y); }
  std::string write(const LacamResult& r) const {
    std::ostringstream out;
    write_lacam(out, *g_, r);
    return out.str();
  }
  std::string read_error(const std::string& text) const {
    std::istringstream in(text);
    try {
      read_lacam(in, *g_, "sol.txt");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  }

  std::shared_ptr<const Grid> g_;
  Instance inst_;
  Solution sol_;
};

TEST_F(LacamFormatTest, WritesThePublishedFormat) {
  const LacamResult r = make_lacam_result(inst_, sol_, "pibt", 12.7, 3);
  EXPECT_EQ(write(r),
            "agents=2\nmap_file=tiny.map\nsolver=pibt\nsolved=1\nsoc=3\nsoc_lb=3\nmakespan=2\n"
            "makespan_lb=2\ncomp_time=12\nseed=3\nstarts=(0,0),(3,1),\ngoals=(2,0),(3,0),\n"
            "solution=\n0:(0,0),(3,1),\n1:(1,0),(3,0),\n2:(2,0),(3,0),\n");
}

TEST_F(LacamFormatTest, RoundTripGivesTheSameSolution) {
  const LacamResult r = make_lacam_result(inst_, sol_, "pibt", 12, 3);
  std::istringstream in(write(r));
  const LacamResult back = read_lacam(in, *g_, "sol.txt");
  EXPECT_EQ(back.solution, sol_);
  EXPECT_EQ(back.starts, inst_.starts);
  EXPECT_EQ(back.goals, inst_.goals);
  EXPECT_EQ(back.agents, 2);
  EXPECT_EQ(back.map_file, "tiny.map");
  EXPECT_EQ(back.solver, "pibt");
  EXPECT_TRUE(back.solved);
  EXPECT_EQ(back.soc, r.soc);
  EXPECT_EQ(back.soc_lb, r.soc_lb);
  EXPECT_EQ(back.makespan, r.makespan);
  EXPECT_EQ(back.makespan_lb, r.makespan_lb);
  EXPECT_EQ(back.seed, 3u);
  EXPECT_DOUBLE_EQ(back.comp_time_ms, 12);
  // And writing what was read gives the same text.
  EXPECT_EQ(write(back), write(r));
}

// Lifelong solutions carry their later goals: one goal_changes line per timestep with changes.
TEST_F(LacamFormatTest, GoalChangesRoundTripAndOldFilesReadWithout) {
  LacamResult r = make_lacam_result(inst_, sol_, "fhhf", 5, 0);
  r.goal_changes = {{1, 1, c(0, 1)}, {2, 0, c(3, 1)}, {2, 1, c(1, 1)}};
  const std::string text = write(r);
  EXPECT_NE(text.find("goals=(2,0),(3,0),\ngoal_changes=1:1(0,1),\ngoal_changes=2:0(3,1),1(1,1),"
                      "\nsolution=\n"),
            std::string::npos)
      << text;
  std::istringstream in(text);
  const LacamResult back = read_lacam(in, *g_, "sol.txt");
  EXPECT_EQ(back.goal_changes, r.goal_changes);
  EXPECT_EQ(back.solution, sol_);
  EXPECT_EQ(write(back), text);
  // A file written before goal changes were recorded: none known.
  std::istringstream old(write(make_lacam_result(inst_, sol_, "fhhf", 5, 0)));
  EXPECT_TRUE(read_lacam(old, *g_, "sol.txt").goal_changes.empty());
  EXPECT_EQ(read_error("agents=2\ngoal_changes=2:0(1,1),\ngoal_changes=1:1(0,0),\nsolution=\n"),
            "sol.txt:3: goal_changes: timestep 1 after timestep 2 (one line per timestep, in "
            "time order)");
  EXPECT_EQ(read_error("agents=2\ngoal_changes=1:2(1,1),\nsolution=\n"),
            "sol.txt:2: goal_changes: agent 2 of 2 agents");
  EXPECT_EQ(read_error("goal_changes=1:0(9,1),\nsolution=\n"),
            "sol.txt:1: goal_changes: cell (9,1) is outside the 4x2 map");
  EXPECT_EQ(read_error("goal_changes=x:0(1,1),\nsolution=\n"),
            "sol.txt:1: goal_changes: expected 'T:agent(x,y),...' with T a timestep >= 0");
  EXPECT_EQ(read_error("goal_changes=1:0(1,1),a(1,1)\nsolution=\n"),
            "sol.txt:1: goal_changes: expected 'agent(x,y)' at column 23");
}

TEST_F(LacamFormatTest, UnsolvedResultHasNoCost) {
  const Solution partial(sol_.begin(), sol_.begin() + 2);
  const LacamResult r = make_lacam_result(inst_, partial, "pibt", 0, 0);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.soc, 0);
  EXPECT_EQ(r.soc_lb, 3);
}

TEST_F(LacamFormatTest, ReadsFilesWithExtraKeysCrlfAndSpaces) {
  std::istringstream in(
      "agents=2\r\nsolver=lacam3\r\ncheckpoints=-1,\r\nsolution=\r\n0:(0,0), (3,1),\r\n"
      "1:(1,0),(3,0),\r\n");
  const LacamResult r = read_lacam(in, *g_, "sol.txt");
  ASSERT_EQ(r.solution.size(), 2u);
  EXPECT_EQ(r.solution[1], (Config{c(1, 0), c(3, 0)}));
}

TEST_F(LacamFormatTest, ReadsMapfVisualizersHeaderlessSolutions) {
  std::istringstream in("0:(0,0),(3,1),\n1:(1,0),(3,0),\n2:(2,0),(3,0),\n");
  const LacamResult r = read_lacam(in, *g_, "sol.txt");
  EXPECT_FALSE(r.has_header);
  EXPECT_EQ(r.solution, sol_);
  EXPECT_EQ(r.agents, 0);
  EXPECT_TRUE(r.goals.empty());
  // The full format says it has a header; a bare solution is still checked line by line.
  std::istringstream full(write(make_lacam_result(inst_, sol_, "pibt", 1, 0)));
  EXPECT_TRUE(read_lacam(full, *g_, "sol.txt").has_header);
  EXPECT_EQ(read_error("0:(0,0),(3,1),\n2:(1,0),(3,0),\n"),
            "sol.txt:2: timestep 2 out of order (expected 1)");
  EXPECT_EQ(read_error("0:(0,0),(3,1),\nagents=2\n"),
            "sol.txt:2: expected 't:(x,y),...' in the solution, got 'agents=2'");
}

TEST_F(LacamFormatTest, ReaderErrors) {
  EXPECT_EQ(read_error("agents=2\n"),
            "sol.txt:2: no 'solution=' section (nor headerless 't:(x,y),...' lines from the "
            "first line)");
  EXPECT_EQ(read_error("agents=2\ngarbage\n"), "sol.txt:2: expected key=value, got 'garbage'");
  EXPECT_EQ(read_error("agents=two\n"),
            "sol.txt:1: bad value 'two' for agents (expected a number)");
  EXPECT_EQ(read_error("solution=\n0:(0,0),(3,1),\n2:(1,0),(3,0),\n"),
            "sol.txt:3: timestep 2 out of order (expected 1)");
  EXPECT_EQ(read_error("solution=\n(0,0),(3,1),\n"),
            "sol.txt:2: expected 't:(x,y),...' in the solution, got '(0,0),(3,1),'");
  EXPECT_EQ(read_error("solution=\n0:(0,0),(3;1),\n"), "sol.txt:2: malformed tuple '(3;1)'");
  EXPECT_EQ(read_error("solution=\n0:(0,0),(3,1\n"), "sol.txt:2: unterminated '('");
  EXPECT_EQ(read_error("solution=\n0:(0,0),x(3,1),\n"), "sol.txt:2: expected '(' at column 7");
  EXPECT_EQ(read_error("solution=\n0:(0,0),(4,1),\n"),
            "sol.txt:2: cell (4,1) is outside the 4x2 map");
  EXPECT_EQ(read_error("starts=(0,0),(0,9),\nsolution=\n"),
            "sol.txt:1: cell (0,9) is outside the 4x2 map");
}

TEST_F(LacamFormatTest, NumbersAreRangeCheckedNeverTruncated) {
  EXPECT_EQ(read_error("agents=4294967296\nsolution=\n"),
            "sol.txt:1: agents: expects an int in [0, 2147483647], got 4294967296");
  EXPECT_EQ(read_error("seed=-1\nsolution=\n"), "sol.txt:1: seed: expects an int >= 0, got -1");
  EXPECT_EQ(read_error("makespan=-5\nsolution=\n"),
            "sol.txt:1: makespan: expects an int >= 0, got -5");
  EXPECT_EQ(read_error("comp_time=nan\nsolution=\n"),
            "sol.txt:1: comp_time: expects a finite float >= 0, got nan");
  // (4294967296,0) used to read as (0,0).
  EXPECT_EQ(read_error("solution=\n0:(4294967296,0),(3,1),\n"),
            "sol.txt:2: malformed tuple '(4294967296,0)'");
  EXPECT_EQ(read_error("solution=\n99999999999999999999:(0,0),\n"),
            "sol.txt:2: the timestep: expects an int in [0, 9223372036854775807], got "
            "99999999999999999999");
}

TEST_F(LacamFormatTest, ReadsAByteOrderMarkAndOldMacLineEndings) {
  std::istringstream in(
      "\xEF\xBB\xBF"
      "agents=2\rsolution=\r0:(0,0),(3,1),\r1:(1,0),(3,0),\r");
  const LacamResult r = read_lacam(in, *g_, "sol.txt");
  EXPECT_EQ(r.agents, 2);
  ASSERT_EQ(r.solution.size(), 2u);
  EXPECT_EQ(r.solution[1], (Config{c(1, 0), c(3, 0)}));
}

TEST_F(LacamFormatTest, MissingFileIsAnError) {
  try {
    load_lacam("/nonexistent/sol.txt", *g_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/sol.txt: cannot open solution file");
  }
}

}  // namespace
}  // namespace mapfbench
