// Sweep progress on stderr: a redrawn bar on a terminal (done/total, failures, ETA), plain
// periodic lines otherwise (logs of batch jobs stay readable). The ETA comes from a cost model
// fitted on the runs finished so far, per (map, label, N), so a sweep ordered by agent count
// (small instances first) is not promised the speed of its first runs.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace mapfbench {

// What the cost model knows of a run before it runs.
struct RunCostKey {
  std::string map;
  std::string label;
  int agents = 0;
  double time_limit_s = 0;  // a run never costs much more (0: no cap)
};

// Predicts a run's wall time from finished runs: the mean of finished runs with the same map,
// label and N; else a power law t = a N^b fitted (least squares in log-log, over the mean per
// N) on the same map and label, then on the same label, then on the same map, then on every run,
// with b = 1.5 until two agent counts are known and b kept within [0.5, 3]. Capped at the
// run's time limit.
class RunCostModel {
 public:
  void add(const RunCostKey& key, double seconds);
  // nullopt only before any run finished.
  std::optional<double> predict(const RunCostKey& key) const;
  size_t size() const { return runs_; }

 private:
  struct Sum {
    double seconds = 0;
    size_t count = 0;
  };
  // (map, label, N) -> sum; the fits look at the means per N of a subset.
  std::map<std::tuple<std::string, std::string, int>, Sum> exact_;
  size_t runs_ = 0;
};

class SweepProgress {
 public:
  // `todo`: the runs to do now (already-recorded runs excluded), in order; `skipped` is shown
  // for information; `jobs` runs execute at once.
  SweepProgress(std::vector<RunCostKey> todo, size_t skipped, bool enabled, int jobs = 1);
  // Run `index` of `todo` finished after `seconds` of wall time. Thread-safe.
  void done(size_t index, bool failed, double seconds);
  void finish();
  // The predicted seconds left (nullopt before the first run finished).
  std::optional<double> eta_seconds() const;

 private:
  void draw(bool final);
  std::optional<double> seconds_left() const;  // with mutex_ held

  std::vector<RunCostKey> todo_;
  std::vector<char> finished_;
  size_t total_, skipped_;
  size_t done_ = 0, failed_ = 0;
  int jobs_;
  bool enabled_, tty_;
  RunCostModel model_;
  std::chrono::steady_clock::time_point start_, last_;
  size_t last_done_ = 0;
  mutable std::mutex mutex_;
};

}  // namespace mapfbench
