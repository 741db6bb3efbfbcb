// Stage 4 of FHHF: plan one group for H steps around the committed agents; may fail.
#pragma once

#include <span>

#include "mapfbench/kernels/horizon_reservation_table.hpp"
#include "planners/fhhf/path_table.hpp"
#include "planners/fhhf/stage_context.hpp"

namespace mapfbench::fhhf {

class ConflictResolver {
 public:
  static constexpr const char* kRole = "resolver";
  virtual ~ConflictResolver() = default;
  // On success writes rows of `group` in `paths`, mutually conflict-free and respecting
  // `committed`. Called concurrently for disjoint groups (writes only its members' rows).
  virtual bool resolve(const StageContext& ctx, std::span<const int> group,
                       const kernels::HorizonReservationTable& committed, PathTable& paths) = 0;
};

}  // namespace mapfbench::fhhf
