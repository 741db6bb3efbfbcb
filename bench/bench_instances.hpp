// Shared by the baseline benchmarks: the MovingAI instances they run on, loaded once.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "mapfbench/harness/run.hpp"
#include "mapfbench/instance.hpp"

namespace mapfbench::bench {

// NAME-random-1 with the first `agents` agents from the shared benchmark folder, or nullptr
// (the benchmark then skips with a message).
inline std::shared_ptr<const Instance> bench_instance(const std::string& map, int agents) {
  static std::map<std::pair<std::string, int>, std::shared_ptr<const Instance>> cache;
  auto key = std::make_pair(map, agents);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const std::string dir = bench_dir();
  if (dir.empty()) return nullptr;
  auto inst = std::make_shared<const Instance>(Instance::load(
      dir + "/maps/" + map + ".map", dir + "/scen/" + map + "-random-1.scen", agents));
  cache[key] = inst;
  return inst;
}

}  // namespace mapfbench::bench
