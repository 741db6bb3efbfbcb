// Progress display of a sweep.
#include "mapfbench/harness/sweep_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace mapfbench {

namespace {

std::string duration_text(double s) {
  if (s < 0) return "?";
  const long t = long(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

}  // namespace

SweepProgress::SweepProgress(size_t total, size_t skipped, bool enabled)
    : total_(total),
      skipped_(skipped),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {
  if (enabled_ && !tty_)
    std::fprintf(stderr, "sweep: %zu runs to do%s\n", total_,
                 skipped_ ? fmt::format(" ({} already recorded)", skipped_).c_str() : "");
}

std::string SweepProgress::eta() const {
  if (done_ == 0) return "?";
  const double el =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return duration_text(el / double(done_) * double(total_ - done_));
}

void SweepProgress::draw(bool final) {
  const double el =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    const int width = 30;
    const int filled = total_ ? int(double(width) * double(done_) / double(total_)) : width;
    std::string bar(size_t(filled), '#');
    bar.resize(size_t(width), '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu runs, %zu failed, %s elapsed, ETA %s   %s", bar.c_str(),
                 done_, total_, failed_, duration_text(el).c_str(), final ? "0s" : eta().c_str(),
                 final ? "\n" : "");
  } else {
    std::fprintf(stderr, "sweep: %zu/%zu runs done, %zu failed, %s elapsed, ETA %s\n", done_,
                 total_, failed_, duration_text(el).c_str(), final ? "0s" : eta().c_str());
  }
  std::fflush(stderr);
}

void SweepProgress::done(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  // A terminal redraws often; a log gets a line every 30 s or every 10% of the runs.
  const size_t step = std::max<size_t>(1, total_ / 10);
  const bool due = tty_ ? since >= 0.2 : (since >= 30.0 || done_ - last_done_ >= step);
  if (due && done_ < total_) {
    last_ = now;
    last_done_ = done_;
    draw(false);
  }
}

void SweepProgress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_ && total_ > 0) draw(true);
}

}  // namespace mapfbench
