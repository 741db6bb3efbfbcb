// An optional per-agent preferred next cell that PIBT tries before its distance order: how
// LaCAM3's space-utilisation paths ("scatter", Engineering LaCAM*, AAMAS-24) steer PIBT away
// from congested corridors. The kernel asks once per agent and step.
#pragma once

#include <cstdint>

namespace mapfbench::kernels {

class PibtPreferences {
 public:
  virtual ~PibtPreferences() = default;
  // The cell `agent` should move to from `cell`, or -1 for no preference.
  virtual int32_t preferred(int agent, int32_t cell) const = 0;
};

}  // namespace mapfbench::kernels
