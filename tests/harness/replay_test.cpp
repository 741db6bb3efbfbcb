// The replay: goals over time, the static image's pixels (agents, goals, the violation ring),
// the PNG encoding read back with zlib, and a page that needs no network.
#include "mapfbench/harness/replay.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>

#include "mapfbench/json.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

uint32_t be32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

// Decodes what encode_png writes (8-bit RGB, filter 0), checking every chunk's CRC.
Image decode(const std::string& png) {
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  size_t pos = 8;
  int w = 0, h = 0;
  std::string idat;
  std::vector<std::string> kinds;
  while (pos < png.size()) {
    const uint32_t n = be32(png, pos);
    const std::string kind = png.substr(pos + 4, 4), body = png.substr(pos + 8, n);
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(png.data() + pos + 4), uInt(n + 4));
    EXPECT_EQ(be32(png, pos + 8 + n), uint32_t(crc)) << kind;
    kinds.push_back(kind);
    if (kind == "IHDR") {
      w = int(be32(body, 0));
      h = int(be32(body, 4));
      EXPECT_EQ(body.substr(8), std::string("\x08\x02\x00\x00\x00", 5));
    } else if (kind == "IDAT") {
      idat += body;
    }
    pos += 12 + n;
  }
  EXPECT_EQ(kinds, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  std::string raw(size_t(h) * (1 + 3 * size_t(w)), '\0');
  uLongf size = uLongf(raw.size());
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                       reinterpret_cast<const Bytef*>(idat.data()), uLong(idat.size())),
            Z_OK);
  EXPECT_EQ(size, raw.size());
  Image img(w, h, Rgb{});
  for (int y = 0; y < h; ++y) {
    const size_t row = size_t(y) * (1 + 3 * size_t(w));
    EXPECT_EQ(raw[row], '\0');
    for (int x = 0; x < w; ++x) {
      const size_t p = row + 1 + 3 * size_t(x);
      img.set(x, y, Rgb{uint8_t(raw[p]), uint8_t(raw[p + 1]), uint8_t(raw[p + 2])});
    }
  }
  return img;
}

class ReplayTest : public ::testing::Test {
 protected:
  ReplayTest() : g_(testing::grid_from_rows({"....", ".@..", "...."})) {
    replay_.grid = g_;
    replay_.configs = {{c(0, 0), c(3, 2)}, {c(1, 0), c(3, 1)}, {c(2, 0), c(3, 0)}};
    replay_.goals = fixed_goals({c(2, 0), c(3, 0)});
  }
  int32_t c(int x, int y) const { return g_->id(x, y); }
  // The pixel at the centre of cell (x, y) at `px` per cell.
  static Rgb centre(const Image& img, int x, int y, int px) {
    return img.at(x * px + px / 2, y * px + px / 2);
  }

  std::shared_ptr<const Grid> g_;
  Replay replay_;
};

TEST_F(ReplayTest, GoalsChangeOverTime) {
  replay_.goals.push_back({2, 1, c(0, 2)});  // lifelong: agent 1 gets a new goal at t=2
  EXPECT_EQ(replay_.goals_at(0), (Config{c(2, 0), c(3, 0)}));
  EXPECT_EQ(replay_.goals_at(1), (Config{c(2, 0), c(3, 0)}));
  EXPECT_EQ(replay_.goals_at(2), (Config{c(2, 0), c(0, 2)}));
  replay_.goals.clear();
  EXPECT_EQ(replay_.goals_at(0), (Config{-1, -1}));
}

TEST_F(ReplayTest, ColoursAreDistinctAndNeverTheMapsGreys) {
  for (int i = 0; i < 200; ++i) {
    const Rgb a = agent_colour(i);
    EXPECT_FALSE(a.r == a.g && a.g == a.b) << i;  // never a grey
    if (i > 0) {
      EXPECT_NE(a, agent_colour(i - 1)) << i;
    }
  }
}

TEST_F(ReplayTest, ImageShowsAgentsGoalsAndWalls) {
  const int px = 10;
  const Image img = render_image(replay_, 1, px);
  EXPECT_EQ(img.width(), 40);
  EXPECT_EQ(img.height(), 30);
  EXPECT_EQ(centre(img, 1, 0, px), agent_colour(0));  // agent 0 at t=1
  EXPECT_EQ(centre(img, 3, 1, px), agent_colour(1));
  const Rgb wall = centre(img, 1, 1, px), floor = centre(img, 0, 2, px);
  EXPECT_EQ(wall, (Rgb{60, 60, 60}));
  EXPECT_EQ(floor, (Rgb{246, 246, 246}));
  // Agent 0's goal (2,0): a frame in its colour, the centre left free.
  EXPECT_EQ(img.at(2 * px + 1, px / 2), agent_colour(0));
  EXPECT_EQ(centre(img, 2, 0, px), floor);
  // Out-of-range timesteps are clamped to the last.
  const Image last = render_image(replay_, 99, px);
  EXPECT_EQ(centre(last, 2, 0, px), agent_colour(0));
  EXPECT_EQ(centre(last, 3, 0, px), agent_colour(1));
}

TEST_F(ReplayTest, ViolationRingOnlyAtItsTimestep) {
  replay_.violation = Violation{ViolationKind::vertex_conflict, 1, 0, 1, "test"};
  const int px = 20;
  const Rgb red{230, 0, 0};
  const Image at = render_image(replay_, 1, px);
  // The ring around agent 1 at (3,1), just inside its cell's right edge.
  EXPECT_EQ(at.at(3 * px + px / 2 + 9, px + px / 2), red);
  EXPECT_EQ(at.at(1 * px + px / 2 + 9, px / 2), red);  // and around agent 0
  const Image before = render_image(replay_, 0, px);
  EXPECT_NE(before.at(3 * px + px / 2 + 9, 2 * px + px / 2), red);
}

TEST_F(ReplayTest, PngRoundTripGivesThePixelsBack) {
  const Image img = render_image(replay_, 2, 7);
  const Image back = decode(encode_png(img));
  ASSERT_EQ(back.width(), img.width());
  ASSERT_EQ(back.height(), img.height());
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) ASSERT_EQ(back.at(x, y), img.at(x, y)) << x << "," << y;
}

TEST_F(ReplayTest, PageIsSelfContainedAndCarriesTheReplay) {
  replay_.title = "a </script> title & more";
  replay_.violation = Violation{ViolationKind::swap_conflict, 2, 0, 1, "agents </b> swap"};
  const std::string page = render_html(replay_);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_NE(page.find("<title>a &lt;/script&gt; title &amp; more</title>"), std::string::npos);
  // The data block holds every timestep and the violation; no "</" can end it early.
  const size_t begin = page.find("id=\"mapfbench-data\">");
  const size_t end = page.find("</script>", begin);
  ASSERT_NE(begin, std::string::npos);
  const std::string data = page.substr(begin + 20, end - begin - 20);
  EXPECT_EQ(data.find("</"), std::string::npos);
  const Json j = Json::parse(data);
  EXPECT_EQ(j["configs"], Json(replay_.configs));
  EXPECT_EQ(j["cells"], ".....@......");
  EXPECT_EQ(j["violation"]["kind"], "swap_conflict");
  EXPECT_EQ(j["violation"]["agents"], Json::array({0, 1}));
  EXPECT_EQ(j["violation"]["message"], "agents </b> swap");
  EXPECT_EQ(j["goals"], Json::parse("[[0,0,2],[0,1,3]]"));
}

}  // namespace
}  // namespace mapfbench
