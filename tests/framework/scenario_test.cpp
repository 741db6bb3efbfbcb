// Scenario parsing: the happy path, a byte-exact round trip of a MovingAI file, and every
// malformed-scenario error, each naming the file and line.
#include "mapfbench/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapfbench/error.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    Scenario::parse(in, "bad.scen");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, ParsesCorridorScenario) {
  const Scenario s = Scenario::load(testing::data_path("corridor.scen"));
  ASSERT_EQ(s.entries.size(), 2u);
  const auto& e = s.entries[1];
  EXPECT_EQ(e.bucket, 0);
  EXPECT_EQ(e.map, "corridor.map");
  EXPECT_EQ(e.width, 7);
  EXPECT_EQ(e.height, 3);
  EXPECT_EQ(e.sx, 6);
  EXPECT_EQ(e.sy, 1);
  EXPECT_EQ(e.gx, 0);
  EXPECT_EQ(e.gy, 1);
  EXPECT_DOUBLE_EQ(e.optimal, 6.0);
  EXPECT_EQ(e.line, 3);
}

TEST(Scenario, ToleratesCrlfSpacesAndBlankLines) {
  std::istringstream in(
      "version 1\r\n0 m.map 7 3 0 1 6 1 6\r\n\n1\tm.map\t7\t3\t6\t1\t0\t1\t6.5\n");
  const Scenario s = Scenario::parse(in, "crlf.scen");
  ASSERT_EQ(s.entries.size(), 2u);
  EXPECT_EQ(s.entries[1].line, 4);
  EXPECT_DOUBLE_EQ(s.entries[1].optimal, 6.5);
}

TEST(Scenario, MovingAiFileWritesBackByteForByte) {
  const std::string dir = testing::bench_dir_or_empty();
  const std::string path = dir + "/scen/random-32-32-10-random-1.scen";
  if (dir.empty() || !std::filesystem::exists(path))
    GTEST_SKIP() << "benchmark scenario not found (set MAPF_BENCH_DIR)";
  std::ifstream in(path);
  std::stringstream original;
  original << in.rdbuf();
  std::istringstream again(original.str());
  std::ostringstream out;
  Scenario::parse(again, path).write(out);
  EXPECT_EQ(out.str(), original.str());
}

TEST(Scenario, HeaderErrors) {
  EXPECT_EQ(parse_error(""), "bad.scen:1: empty scenario file, expected 'version 1'");
  EXPECT_EQ(parse_error("versoin 1\n"),
            "bad.scen:1: garbled header: expected 'version 1', got 'versoin 1'");
  EXPECT_EQ(
      parse_error("0\tm.map\t7\t3\t0\t1\t6\t1\t6\n"),
      "bad.scen:1: garbled header: expected 'version 1', got '0\tm.map\t7\t3\t0\t1\t6\t1\t6'");
}

TEST(Scenario, LineErrors) {
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t7\t3\t0\t1\t6\n"),
            "bad.scen:2: scenario line has 7 fields, expected 9 (bucket map width height sx sy "
            "gx gy optimal)");
  EXPECT_EQ(
      parse_error("version 1\n0\tm.map\t7\t3\t0\t1\t6\t1\t6\n0\tm.map\t7\t3\tx\t1\t6\t1\t6\n"),
      "bad.scen:3: bad start x 'x' (expected an integer)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t7\t3\t0\t1\t6\t1.5\t6\n"),
            "bad.scen:2: bad goal y '1.5' (expected an integer)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\tseven\t3\t0\t1\t6\t1\t6\n"),
            "bad.scen:2: bad width 'seven' (expected an integer)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t7\t3\t0\t1\t6\t1\tsix\n"),
            "bad.scen:2: bad optimal length 'six' (expected a number)");
}

TEST(Scenario, NumbersAreRangeCheckedNeverTruncated) {
  // 4294967296 used to wrap to 0: a start at (0, 2) on every map.
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4294967296\t2\t5\t5\t3.4\n"),
            "bad.scen:2: start x 4294967296 is out of range (expects an int in [0, 2147483647])");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4\t-2\t5\t5\t3.4\n"),
            "bad.scen:2: start y -2 is out of range (expects an int >= 0)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t0\t8\t4\t2\t5\t5\t3.4\n"),
            "bad.scen:2: width 0 is out of range (expects an int >= 1)");
  EXPECT_EQ(parse_error("version 1\n-1\tm.map\t8\t8\t4\t2\t5\t5\t3.4\n"),
            "bad.scen:2: bucket -1 is out of range (expects an int >= 0)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4\t2\t5\t5\tnan\n"),
            "bad.scen:2: bad optimal length 'nan' (expected a number)");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4\t2\t5\t5\t1e999\n"),
            "bad.scen:2: bad optimal length '1e999' (expected a number)");
}

TEST(Scenario, ACoordinateOutsideTheLinesMapIsAnErrorNamingTheLine) {
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4\t2\t5\t5\t3.4\n"
                        "0\tm.map\t8\t8\t8\t2\t5\t5\t3.4\n"),
            "bad.scen:3: start (8,2) is outside the 8x8 map this line names");
  EXPECT_EQ(parse_error("version 1\n0\tm.map\t8\t8\t4\t2\t5\t8\t3.4\n"),
            "bad.scen:2: goal (5,8) is outside the 8x8 map this line names");
}

TEST(Scenario, AcceptsAByteOrderMarkAndEveryLineEnding) {
  for (const std::string eol : {"\n", "\r\n", "\r"})
    for (const std::string bom : {"", "\xEF\xBB\xBF"}) {
      std::istringstream in(bom + "version 1" + eol + "0\tm.map\t7\t3\t0\t1\t6\t1\t6" + eol + eol +
                            "1\tm.map\t7\t3\t6\t1\t0\t1\t6.5" + eol);
      const Scenario s = Scenario::parse(in, "eol.scen");
      ASSERT_EQ(s.entries.size(), 2u);
      EXPECT_EQ(s.entries[1].line, 4);
      EXPECT_EQ(s.entries[1].sx, 6);
    }
  EXPECT_EQ(parse_error("version 1\n" + std::string(1 << 17, '0')),
            "bad.scen:2: line longer than 65536 bytes");
}

TEST(Scenario, MissingFileIsAnError) {
  try {
    Scenario::load("/nonexistent/x.scen");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.scen: cannot open scenario file");
  }
}

}  // namespace
}  // namespace mapfbench
