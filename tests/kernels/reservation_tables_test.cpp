// The two reservation tables share one move rule (vertex and swap conflicts forbidden, following
// into a cell just left allowed) and differ in what happens after the reserved part: the horizon
// table knows nothing beyond H, the path table keeps an arrived agent parked on its goal forever.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "mapfbench/kernels/path_reservation_table.hpp"
#include "mapfbench/rng.hpp"
#include "tests/test_support.hpp"

namespace mapfbench {
namespace {

// One row of 6 cells (ids 0..5). The reserved agent 0 walks 1 -> 2 -> 3 and then stays on 3.
const std::vector<int32_t> kWalk = {1, 2, 3, 3};

TEST(ReservationTables, TheMoveRuleIsTheSameForBoth) {
  const auto grid = testing::grid_from_rows({"......"});
  kernels::HorizonReservationTable window;
  window.reset(3, 1);
  window.add(0, kWalk);
  const std::vector<Path> paths = {Path{1, 2, 3}};  // arrives at t = 2, then parked on 3
  kernels::PathReservationTable full(*grid, paths);
  full.add(0);
  struct Move {
    int32_t from, to;
    int t;  // departure; arrival t + 1
    bool allowed;
  };
  const std::vector<Move> moves = {
      {0, 1, 0, true},   // following agent 0 into 1, which it leaves at the same time
      {2, 1, 0, false},  // swap: agent 0 goes 1 -> 2 while we go 2 -> 1
      {0, 0, 0, true},   // waiting where nobody comes
      {3, 2, 0, false},  // vertex: 2 is held at t = 1
      {4, 3, 1, false},  // vertex: agent 0 arrives on 3 at t = 2
      {5, 4, 2, true},   // next to it
  };
  for (const Move& m : moves) {
    EXPECT_EQ(full.move_free(m.from, m.to, m.t), m.allowed) << m.from << " -> " << m.to;
    EXPECT_EQ(window.move_allowed(m.from, m.to, m.t + 1), m.allowed) << m.from << " -> " << m.to;
  }
}

TEST(ReservationTables, BeyondTheHorizonNothingIsKnown) {
  kernels::HorizonReservationTable window;
  window.reset(3, 1);
  window.add(0, kWalk);
  EXPECT_FALSE(window.move_allowed(4, 3, 3));  // offset 3: agent 0 is on 3
  EXPECT_TRUE(window.move_allowed(4, 3, 4));   // offset 4: beyond H
  EXPECT_EQ(window.occupant(3, 3), 0);
  EXPECT_EQ(window.occupant(3, 4), kernels::kNoAgent);
  EXPECT_TRUE(window.path_allowed(std::vector<int32_t>{5, 5, 4, 4}));
  EXPECT_FALSE(window.path_allowed(std::vector<int32_t>{5, 4, 3, 3}));
}

TEST(ReservationTables, ARemovedHorizonPathFreesOnlyItsOwnCells) {
  kernels::HorizonReservationTable window;
  window.reset(3, 2);
  window.add(0, kWalk);
  window.add(1, std::vector<int32_t>{5, 4, 4, 4});
  window.remove(0, kWalk);
  EXPECT_EQ(window.occupant(3, 3), kernels::kNoAgent);
  EXPECT_TRUE(window.move_allowed(2, 3, 2));   // agent 0 held 3 at offset 2
  EXPECT_FALSE(window.move_allowed(3, 4, 2));  // agent 1 still holds 4 at offset 2
  EXPECT_EQ(window.occupant(4, 2), 1);         // the other agent's cells stay reserved
  // Removing a path the agent does not hold leaves the holder's reservation alone.
  window.remove(0, std::vector<int32_t>{5, 4, 4, 4});
  EXPECT_EQ(window.occupant(4, 3), 1);
  // A freed slot can be taken again, by anyone, and then blocks as before.
  window.add(2, kWalk);
  EXPECT_EQ(window.occupant(2, 1), 2);
  EXPECT_FALSE(window.move_allowed(2, 1, 1));  // swap with agent 2
  window.remove(2, kWalk);
  window.add(0, kWalk);
  EXPECT_EQ(window.occupant(3, 2), 0);
}

TEST(ReservationTables, AnArrivedAgentStaysParkedForever) {
  const auto grid = testing::grid_from_rows({"......"});
  std::vector<Path> paths = {Path{1, 2, 3}, Path{5, 4, 4, 4}};
  kernels::PathReservationTable full(*grid, paths);
  full.add(0);
  EXPECT_EQ(full.occupant(3, 2), 0);
  EXPECT_EQ(full.occupant(3, 1000), 0);
  EXPECT_FALSE(full.move_free(4, 3, 999));
  EXPECT_EQ(full.free_from(3), kernels::PathReservationTable::kNever);
  EXPECT_EQ(full.free_from(2), 2);  // visited at t = 1, free from t = 2 on
  EXPECT_EQ(full.free_from(0), 0);
  full.add(1);
  EXPECT_EQ(full.occupant(4, 1), 1);
  full.remove(0);
  EXPECT_EQ(full.occupant(3, 1000), kernels::kNoAgent);
  EXPECT_EQ(full.occupant(2, 1), kernels::kNoAgent);
  EXPECT_EQ(full.free_from(3), 0);
  EXPECT_EQ(kernels::PathReservationTable::position(paths[0], 7), 3);
}

// The path table's answers computed from the paths alone: what the table must agree with.
struct BruteForceTable {
  const std::vector<Path>* paths;
  const std::vector<bool>* reserved;
  // Visits (t < T) first, the lowest agent among several; then the agent parked there (t >= T).
  int32_t occupant(int32_t cell, int t) const {
    for (size_t a = 0; a < paths->size(); ++a) {
      const Path& p = (*paths)[a];
      if ((*reserved)[a] && t < int(p.size()) - 1 && p[size_t(t)] == cell) return int32_t(a);
    }
    for (size_t a = 0; a < paths->size(); ++a) {
      const Path& p = (*paths)[a];
      if ((*reserved)[a] && t >= int(p.size()) - 1 && p.back() == cell) return int32_t(a);
    }
    return kernels::kNoAgent;
  }
  bool holds(int32_t agent, int32_t cell, int t) const {
    return kernels::PathReservationTable::position((*paths)[size_t(agent)], t) == cell;
  }
  int free_from(int32_t cell) const {
    int last = -1;
    for (size_t a = 0; a < paths->size(); ++a) {
      const Path& p = (*paths)[a];
      if (!(*reserved)[a]) continue;
      if (p.back() == cell) return kernels::PathReservationTable::kNever;
      for (int t = 0; t + 1 < int(p.size()); ++t)
        if (p[size_t(t)] == cell) last = std::max(last, t);
    }
    return last + 1;
  }
};

// A random walk of 0..max_len steps (waits included) from `start`; the caller keeps the last
// cells distinct (one agent parked per cell).
Path random_walk(const Grid& grid, int32_t start, int max_len, SplitMix64& rng) {
  Path p{start};
  const int len = int(rng.below(uint64_t(max_len) + 1));
  for (int k = 0; k < len; ++k) {
    const auto nb = grid.neighbors(p.back());
    const uint64_t pick = rng.below(uint64_t(nb.size()) + 1);
    p.push_back(pick == nb.size() ? p.back() : nb[size_t(pick)]);
  }
  return p;
}

// Random paths (many crossing one another: a 5x5 grid, 12 agents, up to 40 steps), reserved,
// then released and replaced at random, the table reset and refilled: occupant, free_from and
// move_free agree with the brute-force scan at every cell, time and move.
TEST(ReservationTables, ThePathTableAgreesWithABruteForceScan) {
  const auto grid = testing::grid_from_rows({".....", ".....", ".....", ".....", "....."});
  constexpr int kAgents = 12;
  SplitMix64 rng(7);
  std::vector<Path> paths(kAgents);
  std::vector<bool> reserved(kAgents, false);
  auto goal_taken = [&](int32_t cell, int except) {
    for (int a = 0; a < kAgents; ++a)
      if (a != except && reserved[size_t(a)] && paths[size_t(a)].back() == cell) return true;
    return false;
  };
  auto new_path = [&](int a) {
    do {
      paths[size_t(a)] = random_walk(*grid, int32_t(rng.below(25)), 40, rng);
    } while (goal_taken(paths[size_t(a)].back(), a));
  };
  kernels::PathReservationTable table(*grid, paths);
  const BruteForceTable brute{&paths, &reserved};
  int checks = 0;
  auto check_all = [&] {
    for (int32_t c = 0; c < grid->size(); ++c) {
      ASSERT_EQ(table.free_from(c), brute.free_from(c)) << "cell " << c;
      for (int t = 0; t < 45; ++t) {
        ASSERT_EQ(table.occupant(c, t), brute.occupant(c, t)) << "cell " << c << " t " << t;
        for (int32_t from : grid->neighbors(c))
          ASSERT_EQ(table.move_free(from, c, t),
                    kernels::move_respects_reservations(brute, from, c, t))
              << from << " -> " << c << " t " << t;
        ASSERT_EQ(table.move_free(c, c, t), kernels::move_respects_reservations(brute, c, c, t));
        ++checks;
      }
    }
  };
  for (int round = 0; round < 3; ++round) {
    if (round > 0) {
      table.reset(paths);
      std::fill(reserved.begin(), reserved.end(), false);
    }
    for (int a = 0; a < kAgents; ++a) {
      new_path(a);
      table.add(a);
      reserved[size_t(a)] = true;
    }
    check_all();
    for (int change = 0; change < 20; ++change) {
      const int a = int(rng.below(kAgents));
      if (reserved[size_t(a)]) {
        table.remove(a);
        reserved[size_t(a)] = false;
      } else {
        new_path(a);
        table.add(a);
        reserved[size_t(a)] = true;
      }
      check_all();
    }
  }
  EXPECT_EQ(checks, 3 * 21 * 25 * 45);
}

}  // namespace
}  // namespace mapfbench
