// DIR/results.jsonl: one JSON object per run, appended whole and fsync'ed before the next run
// starts, so a sweep killed at any moment loses at most the run in flight. Opening it for a
// resume repairs a torn last line (a kill mid-write) by truncating to the last complete line.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mapfbench/json.hpp"

namespace mapfbench {

class SweepStore {
 public:
  // Creates `dir` if needed. Without `resume`, an existing non-empty results.jsonl is an error
  // (a sweep never appends to a result it did not start); with it, existing records are read.
  SweepStore(const std::string& dir, bool resume);
  ~SweepStore();
  SweepStore(const SweepStore&) = delete;
  SweepStore& operator=(const SweepStore&) = delete;

  bool contains(const std::string& run_id) const;
  // The stored record of run_id, reduced to run_id, label, status, total_ms and error (what a
  // matched budget needs, also after a resume).
  std::optional<Json> find(const std::string& run_id) const;
  size_t size() const;
  // Writes one line and fsyncs; thread-safe.
  void append(const Json& record);

  const std::string& path() const { return path_; }
  // What opening did: bytes cut from a torn last line (0 if none), records read.
  size_t repaired_bytes() const { return repaired_bytes_; }

  // Reads a results file without modifying it: complete lines only. A torn last line is
  // reported through `torn` (when given) instead of failing; any other bad line throws Error.
  static std::vector<Json> read(const std::string& path, bool* torn = nullptr);

 private:
  std::string path_;
  int fd_ = -1;
  size_t repaired_bytes_ = 0;
  mutable std::mutex mutex_;
  std::map<std::string, Json> records_;  // run_id -> slim record
};

}  // namespace mapfbench
