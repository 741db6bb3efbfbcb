// Exact shortest-path distances to every agent's goal on the 4-connected grid: the interface every
// distance engine implements (DistanceTable, the framework's lazy or complete backward BFS;
// FHHF's resumable reverse A*), with one infinity for all of them. Code that only needs exact
// distances (the lower bounds, tests) takes any engine. It lives in the framework because it is
// part of the model and DistanceTable, a framework class, implements it.
//
// Hot loops call an engine through its own final class (the call is then direct, and inlined
// for DistanceTable); a call through Distances costs one indirect call per query.
#pragma once

#include <cstdint>
#include <limits>

namespace mapfbench {

class Distances {
 public:
  // The distance of a cell from which the goal cannot be reached. Small enough that a few of them
  // (and a horizon) still add up without overflow in int32_t.
  static constexpr int32_t kInf = std::numeric_limits<int32_t>::max() / 4;

  virtual ~Distances() = default;
  // Exact distance from `cell` to agent's goal (kInf when unreachable). Not const: engines may
  // compute lazily. Queries for different agents may run concurrently, queries for one agent come
  // from one thread at a time (see each engine for when more is allowed).
  virtual int32_t get(int agent, int32_t cell) = 0;
  virtual int num_agents() const = 0;
};

}  // namespace mapfbench
