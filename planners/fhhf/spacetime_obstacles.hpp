// What a single-agent planner must avoid: up to two reservation tables (the committed agents,
// and optionally the group members already planned by a prioritized resolver).
#pragma once

#include <cstdint>

#include "mapfbench/kernels/horizon_reservation_table.hpp"

namespace mapfbench::fhhf {

class SpaceTimeObstacles {
 public:
  SpaceTimeObstacles() = default;
  explicit SpaceTimeObstacles(const kernels::HorizonReservationTable* first,
                              const kernels::HorizonReservationTable* second = nullptr)
      : first_(first), second_(second) {}

  bool empty() const { return first_ == nullptr && second_ == nullptr; }
  bool allowed(int32_t from, int32_t to, int k) const {
    return (first_ == nullptr || first_->move_allowed(from, to, k)) &&
           (second_ == nullptr || second_->move_allowed(from, to, k));
  }

 private:
  const kernels::HorizonReservationTable* first_ = nullptr;
  const kernels::HorizonReservationTable* second_ = nullptr;
};

}  // namespace mapfbench::fhhf
