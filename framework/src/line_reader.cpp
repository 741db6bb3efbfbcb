// Bounded line reading with every line ending, for the file readers.
#include "mapfbench/line_reader.hpp"

#include <istream>
#include <limits>
#include <utility>

#include "mapfbench/error.hpp"

namespace mapfbench {

LineReader::LineReader(std::istream& in, std::string source, size_t max_line_bytes)
    : buf_(in.rdbuf()), source_(std::move(source)), max_(max_line_bytes) {}

void LineReader::set_limit(size_t max_line_bytes, std::string message) {
  max_ = max_line_bytes;
  too_long_ = std::move(message);
}

bool LineReader::next(std::string& line) {
  line.clear();
  if (eof_ || !buf_) return false;
  using Traits = std::streambuf::traits_type;
  int c = buf_->sbumpc();
  if (c == Traits::eof()) {
    eof_ = true;
    return false;
  }
  if (line_ == std::numeric_limits<int>::max())
    throw Error(source_, line_, "more lines than this reader counts (2^31 - 1)");
  ++line_;
  for (;; c = buf_->sbumpc()) {
    if (c == Traits::eof()) {
      eof_ = true;
      break;
    }
    if (c == '\n') break;
    if (c == '\r') {
      // \r\n is one terminator; a lone \r (old Mac files) is one too.
      if (buf_->sgetc() == '\n') buf_->sbumpc();
      break;
    }
    if (line.size() >= max_)
      throw Error(
          source_, line_,
          too_long_.empty() ? "line longer than " + std::to_string(max_) + " bytes" : too_long_);
    line.push_back(Traits::to_char_type(c));
  }
  if (line_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
  return true;
}

}  // namespace mapfbench
