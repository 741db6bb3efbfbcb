// The `mapfbench._core` extension: the C++ framework and harness for Python. The package
// `mapfbench` (python/mapfbench/) wraps it; this file only assembles the module.
#include "bindings.hpp"

namespace mapfbench::python {

std::atomic<int>& active_runs() {
  static std::atomic<int> n{0};
  return n;
}

}  // namespace mapfbench::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "mapfbench's C++ core (use the `mapfbench` package)";
  // First: the other parts translate mapfbench::Error through the exception it registers.
  mapfbench::python::bind_components(m);
  mapfbench::python::bind_model(m);
  mapfbench::python::bind_run(m);
  mapfbench::python::bind_lifelong(m);
}
