// Sweep progress on stderr: a redrawn bar on a terminal (done/total, failures, ETA), plain
// periodic lines otherwise (logs of batch jobs stay readable).
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace mapfbench {

class SweepProgress {
 public:
  // `total` runs to do now (already-recorded runs excluded), `skipped` shown for information.
  SweepProgress(size_t total, size_t skipped, bool enabled);
  void done(bool failed);  // thread-safe
  void finish();

 private:
  void draw(bool final);
  std::string eta() const;

  size_t total_, skipped_;
  size_t done_ = 0, failed_ = 0;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  size_t last_done_ = 0;
  std::mutex mutex_;
};

}  // namespace mapfbench
