// The problem model's rule for one move among reserved agents, written once for every reservation
// table: a move from -> to between t and t + 1 is forbidden when `to` is held at t + 1 (vertex
// conflict) or when the holder of `to` at t holds `from` at t + 1 (swap conflict). Following an
// agent into the cell it has just left is allowed.
#pragma once

#include <cstdint>

namespace mapfbench::kernels {

inline constexpr int32_t kNoAgent = -1;

// `table` answers occupant(cell, t) (the agent holding `cell` at t, or kNoAgent) and
// holds(agent, cell, t) (whether `agent` is on `cell` at t). Always inlined: it sits in the
// innermost loop of every space-time search, where a call costs a fifth of the search.
template <class Table>
[[gnu::always_inline]] inline bool move_respects_reservations(const Table& table, int32_t from,
                                                              int32_t to, int t) {
  if (table.occupant(to, t + 1) != kNoAgent) return false;
  if (from == to) return true;
  const int32_t j = table.occupant(to, t);
  return j == kNoAgent || !table.holds(j, from, t + 1);
}

}  // namespace mapfbench::kernels
