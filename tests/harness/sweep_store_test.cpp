// The results store: append, torn-tail repair on resume, and refusal to "repair" the middle.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "mapfbench/error.hpp"
#include "tests/harness/sweep_test_util.hpp"

namespace mapfbench::testing {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SweepStore, TornTailIsCutOnResume) {
  const std::string dir = fresh_dir("sweep-store-torn");
  {
    SweepStore s(dir, false);
    s.append({{"run_id", "a"}, {"total_ms", 1.5}});
    s.append({{"run_id", "b"}, {"total_ms", 2.5}});
  }
  std::ofstream(dir + "/results.jsonl", std::ios::app) << R"({"run_id":"c","tot)";
  bool torn = false;
  EXPECT_EQ(SweepStore::read(dir + "/results.jsonl", &torn).size(), 2u);
  EXPECT_TRUE(torn);
  EXPECT_THROW(SweepStore(dir, false), Error);
  SweepStore s(dir, true);
  EXPECT_EQ(s.repaired_bytes(), 18u);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_TRUE(s.contains("b"));
  EXPECT_FALSE(s.contains("c"));
  EXPECT_DOUBLE_EQ(s.find("a")->at("total_ms").get<double>(), 1.5);
  s.append({{"run_id", "c"}, {"total_ms", 3.5}});
  EXPECT_EQ(slurp(dir + "/results.jsonl"),
            "{\"run_id\":\"a\",\"total_ms\":1.5}\n{\"run_id\":\"b\",\"total_ms\":2.5}\n"
            "{\"run_id\":\"c\",\"total_ms\":3.5}\n");
}

TEST(SweepStore, ACompleteButUnparsableLastLineIsCutToo) {
  const std::string dir = fresh_dir("sweep-store-lastline");
  std::ofstream(dir + "/results.jsonl") << "{\"run_id\":\"a\"}\n{\"run_id\":\"b\",\n";
  SweepStore s(dir, true);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(slurp(dir + "/results.jsonl"), "{\"run_id\":\"a\"}\n");
}

TEST(SweepStore, ABadLineInTheMiddleIsAnError) {
  const std::string dir = fresh_dir("sweep-store-middle");
  std::ofstream(dir + "/results.jsonl") << "{\"run_id\":\"a\"}\nnot json\n{\"run_id\":\"b\"}\n";
  try {
    SweepStore s(dir, true);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir +
                  "/results.jsonl:2: not a result record; refusing to repair the middle of a "
                  "results file");
  }
  EXPECT_THROW(SweepStore::read(dir + "/results.jsonl"), Error);
}

}  // namespace
}  // namespace mapfbench::testing
