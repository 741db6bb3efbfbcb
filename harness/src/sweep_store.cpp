// The append-only results file of a sweep, and its repair on resume.
#include "mapfbench/harness/sweep_store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapfbench/error.hpp"

namespace mapfbench {

namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits into complete lines; `tail` gets the bytes after the last newline.
std::vector<std::string> complete_lines(const std::string& text, std::string& tail) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', start)) {
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  tail = text.substr(start);
  return lines;
}

// What a sweep needs of a stored record (matched budgets): a whole paper sweep of records with
// their stats would hold hundreds of MB for nothing.
Json slim(const Json& r) {
  Json s = Json::object();
  for (const char* k : {"run_id", "label", "status", "total_ms", "error"})
    if (r.contains(k)) s[k] = r[k];
  return s;
}

void fsync_dir(const fs::path& dir) {
  const int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

}  // namespace

std::vector<Json> SweepStore::read(const std::string& path, bool* torn) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such results file");
  std::string tail;
  const auto lines = complete_lines(slurp(path), tail);
  std::vector<Json> out;
  bool bad_tail = !tail.empty();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    Json j = Json::parse(lines[i], nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("run_id")) {
      // Only the very last line can be torn by a kill; anything earlier is corruption.
      if (i + 1 == lines.size() && tail.empty()) {
        bad_tail = true;
        break;
      }
      throw Error(path, int(i + 1), "not a result record (a JSON object with run_id)");
    }
    out.push_back(std::move(j));
  }
  if (torn) {
    *torn = bad_tail;
  } else if (bad_tail) {
    throw Error(path, int(lines.size() + (tail.empty() ? 0 : 1)),
                "torn last line (the sweep was killed mid-write); resume it with --resume");
  }
  return out;
}

SweepStore::SweepStore(const std::string& dir, bool resume) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output folder: " + ec.message());
  path_ = (fs::path(dir) / "results.jsonl").string();
  const bool exists = fs::exists(path_, ec) && fs::file_size(path_, ec) > 0;
  if (exists && !resume)
    throw Error(path_ +
                ": already holds results; pass --resume to continue this sweep, or "
                "choose another --out");
  if (exists) {
    // Repair: keep every complete, parsable line; cut whatever a kill left after them.
    const std::string text = slurp(path_);
    std::string tail;
    const auto lines = complete_lines(text, tail);
    size_t keep = 0;  // bytes of the good prefix
    for (size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find_first_not_of(" \t\r") == std::string::npos) {
        keep += lines[i].size() + 1;
        continue;
      }
      Json j = Json::parse(lines[i], nullptr, false);
      if (j.is_discarded() || !j.is_object() || !j.contains("run_id")) {
        if (i + 1 == lines.size() && tail.empty()) break;  // a torn line that got its newline
        throw Error(path_, int(i + 1),
                    "not a result record; refusing to repair the middle of "
                    "a results file");
      }
      keep += lines[i].size() + 1;
      const std::string id = j["run_id"].get<std::string>();  // before j is moved from
      records_[id] = slim(j);
    }
    if (keep < text.size()) {
      repaired_bytes_ = text.size() - keep;
      if (::truncate(path_.c_str(), off_t(keep)) != 0)
        throw Error(path_ + ": cannot repair the torn last line: " + std::strerror(errno));
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path_ + ": cannot open for writing: " + std::strerror(errno));
  ::fsync(fd_);
  fsync_dir(fs::path(path_).parent_path());
}

SweepStore::~SweepStore() {
  if (fd_ >= 0) ::close(fd_);
}

bool SweepStore::contains(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_.count(run_id) > 0;
}

std::optional<Json> SweepStore::find(const std::string& run_id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = records_.find(run_id);
  if (it == records_.end()) return std::nullopt;
  return it->second;
}

size_t SweepStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return records_.size();
}

void SweepStore::append(const Json& record) {
  const std::string line = record.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  // One write() per record where the kernel allows it; a torn line is still repaired on resume.
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path_ + ": write failed: " + std::strerror(errno));
    }
    done += size_t(n);
  }
  if (::fsync(fd_) != 0) throw Error(path_ + ": fsync failed: " + std::strerror(errno));
  records_[record["run_id"].get<std::string>()] = slim(record);
}

}  // namespace mapfbench
