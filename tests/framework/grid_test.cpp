// Grid parsing: the happy path and every malformed-map error, each naming the file and line.
#include "mapfbench/grid.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "mapfbench/error.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

std::string parse_error(const std::string& text) {
  std::istringstream in(text);
  try {
    Grid::parse(in, "bad.map");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Grid, ParsesCorridorWithNeighbours) {
  Grid g = Grid::load(testing::data_path("corridor.map"));
  EXPECT_EQ(g.width(), 7);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.name(), "corridor");
  EXPECT_EQ(g.num_passable(), 8);
  EXPECT_TRUE(g.passable(g.id(3, 0)));
  EXPECT_FALSE(g.passable(g.id(0, 0)));
  // (3,1) has up (3,0), left (2,1), right (4,1); down is a wall.
  auto nb = g.neighbors(g.id(3, 1));
  ASSERT_EQ(nb.size(), 3u);
  EXPECT_EQ(nb[0], g.id(3, 0));
  EXPECT_EQ(nb[1], g.id(2, 1));
  EXPECT_EQ(nb[2], g.id(4, 1));
  EXPECT_TRUE(g.adjacent(g.id(0, 1), g.id(1, 1)));
  EXPECT_FALSE(g.adjacent(g.id(0, 1), g.id(2, 1)));
}

TEST(Grid, PassableIndexNumbersThePassableCellsInOrder) {
  auto g = testing::grid_from_rows({"@.@", "..@"});
  EXPECT_EQ(g->passable_index(g->id(0, 0)), -1);
  EXPECT_EQ(g->passable_index(g->id(1, 0)), 0);
  EXPECT_EQ(g->passable_index(g->id(0, 1)), 1);
  EXPECT_EQ(g->passable_index(g->id(1, 1)), 2);
  EXPECT_EQ(g->passable_index(g->id(2, 1)), -1);
}

TEST(Grid, WriteThenParseRoundTrips) {
  Grid g = Grid::load(testing::data_path("corridor.map"));
  std::stringstream ss;
  g.write(ss);
  Grid h = Grid::parse(ss, "again.map");
  ASSERT_EQ(h.size(), g.size());
  for (int32_t c = 0; c < g.size(); ++c) EXPECT_EQ(h.passable(c), g.passable(c));
}

TEST(Grid, AcceptsAllMovingAiCharacters) {
  std::istringstream in("type octile\nheight 1\nwidth 7\nmap\n.GS@OTW\n");
  Grid g = Grid::parse(in, "chars.map");
  EXPECT_EQ(g.num_passable(), 3);
}

TEST(Grid, ErrorsNameFileAndLine) {
  EXPECT_EQ(parse_error(""), "bad.map:1: unexpected end of file, expected 'type octile'");
  EXPECT_EQ(parse_error("type octile\nheight x\n"),
            "bad.map:2: garbled header: expected 'height <positive integer>', got 'height x'");
  EXPECT_EQ(parse_error("type octile\nwidth 3\n"),
            "bad.map:2: garbled header: expected 'height <positive integer>', got 'width 3'");
  EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmaps\n"),
            "bad.map:4: garbled header: expected 'map', got 'maps'");
  EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
            "bad.map:6: row 1 has 2 cells, header says width 3");
  EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"),
            "bad.map:6: unknown cell character 'x' at column 1");
  EXPECT_EQ(parse_error("type octile\nheight 2\nwidth 3\nmap\n...\n"),
            "bad.map:6: map has 1 rows, header says height 2");
  EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 3\nmap\n...\n...\n"),
            "bad.map:6: extra row after the 1 rows the header announces");
}

TEST(Grid, TheHeaderSizeIsCheckedBeforeAnyCellIsStored) {
  // A header alone may claim any size: refused at once past the maximum, and below it the rows
  // decide (no rows: an error right after the header, never a 10^8-cell allocation first).
  EXPECT_EQ(parse_error("type octile\nheight 100000\nwidth 100000\nmap\n"),
            "bad.map:3: map is 100000 x 100000 = 10000000000 cells; at most 100000000 cells are "
            "supported");
  EXPECT_EQ(parse_error("type octile\nheight 30000\nwidth 30000\nmap\n"),
            "bad.map:3: map is 30000 x 30000 = 900000000 cells; at most 100000000 cells are "
            "supported");
  EXPECT_EQ(parse_error("type octile\nheight 4294967296\nwidth 3\nmap\n"),
            "bad.map:3: map is 3 x 4294967296 cells; at most 100000000 cells are supported");
  EXPECT_EQ(parse_error("type octile\nheight 10000\nwidth 10000\nmap\n"),
            "bad.map:5: map has 0 rows, header says height 10000");
  EXPECT_EQ(parse_error("type octile\nheight -3\nwidth 3\nmap\n"),
            "bad.map:2: garbled header: expected 'height <positive integer>', got 'height -3'");
  EXPECT_EQ(parse_error("type octile\nheight 99999999999999999999\nwidth 3\nmap\n"),
            "bad.map:2: garbled header: expected 'height <positive integer>', got 'height "
            "99999999999999999999'");
}

TEST(Grid, ARowLongerThanTheWidthStopsBeingRead) {
  EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 3\nmap\n" + std::string(1 << 20, '.')),
            "bad.map:5: row 0 has more than 3 cells, header says width 3");
  EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 3\nmap\n.\x01.\n"),
            "bad.map:5: unknown cell character 0x01 at column 1");
}

TEST(Grid, AcceptsAByteOrderMarkAndEveryLineEnding) {
  const std::string rows = "type octile|height 2|width 3|map|.@.|...|";
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    std::string text = rows;
    for (size_t p = text.find('|'); p != std::string::npos; p = text.find('|', p + eol.size()))
      text.replace(p, 1, eol);
    for (const std::string bom : {"", "\xEF\xBB\xBF"}) {
      std::istringstream in(bom + text);
      const Grid g = Grid::parse(in, "eol.map");
      EXPECT_EQ(g.width(), 3);
      EXPECT_EQ(g.height(), 2);
      EXPECT_EQ(g.num_passable(), 5);
    }
  }
  // A byte order mark anywhere but at the very start is a cell like any other.
  EXPECT_EQ(parse_error("type octile\nheight 1\nwidth 3\nmap\n\xEF\xBB\xBF\n"),
            "bad.map:5: unknown cell character 0xef at column 0");
}

TEST(Grid, MissingFileIsAnError) { EXPECT_THROW(Grid::load("/nonexistent/x.map"), Error); }

}  // namespace
}  // namespace mapfbench
