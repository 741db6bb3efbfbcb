// Progress display of a sweep, and the cost model behind its ETA.
#include "mapfbench/harness/sweep_progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace mapfbench {

namespace {

std::string duration_text(double s) {
  if (s < 0) return "?";
  const long t = long(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

// Without two agent counts to fit on: MAPF planners grow faster than linearly in N, and an ETA
// that is too short is the more annoying error.
constexpr double kPriorExponent = 1.5;
constexpr double kMinExponent = 0.5, kMaxExponent = 3.0;
constexpr double kTiny = 1e-6;  // seconds; keeps log() finite for instant runs

// t(n) from the mean time per agent count: a power law through them (or through the one point).
double power_law(const std::map<int, std::pair<double, size_t>>& by_n, int n) {
  std::vector<std::pair<double, double>> pts;  // (log N, log mean t)
  for (const auto& [agents, sum] : by_n)
    pts.emplace_back(std::log(double(std::max(agents, 1))),
                     std::log(std::max(sum.first / double(sum.second), kTiny)));
  double b = kPriorExponent;
  double mx = 0, my = 0;
  for (const auto& [x, y] : pts) {
    mx += x;
    my += y;
  }
  mx /= double(pts.size());
  my /= double(pts.size());
  if (pts.size() >= 2) {
    double sxy = 0, sxx = 0;
    for (const auto& [x, y] : pts) {
      sxy += (x - mx) * (y - my);
      sxx += (x - mx) * (x - mx);
    }
    b = std::clamp(sxy / sxx, kMinExponent, kMaxExponent);
  }
  return std::exp(my + b * (std::log(double(std::max(n, 1))) - mx));
}

}  // namespace

void RunCostModel::add(const RunCostKey& key, double seconds) {
  Sum& s = exact_[{key.map, key.label, key.agents}];
  s.seconds += std::max(seconds, 0.0);
  ++s.count;
  ++runs_;
}

std::optional<double> RunCostModel::predict(const RunCostKey& key) const {
  if (runs_ == 0) return std::nullopt;
  double t = 0;
  if (auto it = exact_.find({key.map, key.label, key.agents}); it != exact_.end()) {
    t = it->second.seconds / double(it->second.count);
  } else {
    // The narrowest group of finished runs that has any: same map and label, same label, same
    // map, all.
    using Match = std::function<bool(const std::string& map, const std::string& label)>;
    const Match groups[] = {
        [&](const std::string& m, const std::string& l) { return m == key.map && l == key.label; },
        [&](const std::string&, const std::string& l) { return l == key.label; },
        [&](const std::string& m, const std::string&) { return m == key.map; },
        [](const std::string&, const std::string&) { return true; },
    };
    for (const Match& match : groups) {
      std::map<int, std::pair<double, size_t>> by_n;
      for (const auto& [k, sum] : exact_) {
        if (!match(std::get<0>(k), std::get<1>(k))) continue;
        auto& p = by_n[std::get<2>(k)];
        p.first += sum.seconds;
        p.second += sum.count;
      }
      if (by_n.empty()) continue;
      t = power_law(by_n, key.agents);
      break;
    }
  }
  // A run is stopped at its limit (plus a grace the overrun check allows).
  if (key.time_limit_s > 0) t = std::min(t, key.time_limit_s * 1.05);
  return t;
}

SweepProgress::SweepProgress(std::vector<RunCostKey> todo, size_t skipped, bool enabled, int jobs)
    : todo_(std::move(todo)),
      finished_(todo_.size(), 0),
      total_(todo_.size()),
      skipped_(skipped),
      jobs_(std::max(1, jobs)),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {
  if (enabled_ && !tty_)
    std::fprintf(stderr, "sweep: %zu runs to do%s\n", total_,
                 skipped_ ? fmt::format(" ({} already recorded)", skipped_).c_str() : "");
}

std::optional<double> SweepProgress::seconds_left() const {
  if (model_.size() == 0) return std::nullopt;
  // One prediction per distinct (map, label, N, limit): a paper sweep has thousands of runs
  // but a few dozen such keys.
  std::map<std::tuple<std::string, std::string, int, double>, size_t> left;
  for (size_t i = 0; i < todo_.size(); ++i)
    if (!finished_[i])
      ++left[{todo_[i].map, todo_[i].label, todo_[i].agents, todo_[i].time_limit_s}];
  double s = 0;
  for (const auto& [k, count] : left) {
    const RunCostKey key{std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k)};
    s += double(count) * model_.predict(key).value_or(0.0);
  }
  return s / double(jobs_);
}

std::optional<double> SweepProgress::eta_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seconds_left();
}

void SweepProgress::draw(bool final) {
  const double el =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const auto left = seconds_left();
  const std::string eta = final ? "0s" : left ? duration_text(*left) : "?";
  if (tty_) {
    const int width = 30;
    const int filled = total_ ? int(double(width) * double(done_) / double(total_)) : width;
    std::string bar(size_t(filled), '#');
    bar.resize(size_t(width), '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu runs, %zu failed, %s elapsed, ETA %s   %s", bar.c_str(),
                 done_, total_, failed_, duration_text(el).c_str(), eta.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "sweep: %zu/%zu runs done, %zu failed, %s elapsed, ETA %s\n", done_,
                 total_, failed_, duration_text(el).c_str(), eta.c_str());
  }
  std::fflush(stderr);
}

void SweepProgress::done(size_t index, bool failed, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (index < todo_.size() && !finished_[index]) {
    finished_[index] = 1;
    model_.add(todo_[index], seconds);
  }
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
