// Consistency check of LaCAM-style constraints before a PIBT step.
#include "mapfbench/kernels/pibt_kernel.hpp"

namespace mapfbench::kernels {

bool PibtKernel::constraints_consistent(const Config& from, const Config& to) {
  const int n = int(from.size());
  bool ok = true;
  touched_.clear();
  for (int i = 0; i < n && ok; ++i) {
    const int32_t v = to[size_t(i)];
    if (v == kUndecided) continue;
    if (occupied_next_[size_t(v)] != -1)
      ok = false;
    else
      claim(v, i);
  }
  if (ok) {
    for (int i = 0; i < n; ++i) occupied_now_[size_t(from[size_t(i)])] = i;
    for (int i = 0; i < n && ok; ++i) {
      const int32_t v = to[size_t(i)];
      if (v == kUndecided || v == from[size_t(i)]) continue;
      const int j = occupied_now_[size_t(v)];
      if (j != -1 && to[size_t(j)] == from[size_t(i)]) ok = false;  // i and j swap
    }
    for (int i = 0; i < n; ++i) occupied_now_[size_t(from[size_t(i)])] = -1;
  }
  for (int32_t c : touched_) occupied_next_[size_t(c)] = -1;
  touched_.clear();
  return ok;
}

}  // namespace mapfbench::kernels
