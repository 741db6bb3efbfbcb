// Line-by-line reading of the text formats (MovingAI maps and scenarios, LaCAM results) as they
// are found in the wild: any line ending (\n, \r\n, or a lone \r), a UTF-8 byte order mark before
// the first line, and a bound on the line length so one endless line cannot exhaust memory.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>

namespace mapfbench {

class LineReader {
 public:
  // Lines longer than `max_line_bytes` (without their terminator) are an Error.
  LineReader(std::istream& in, std::string source, size_t max_line_bytes);

  // The next line without its terminator (and without a leading byte order mark on line 1);
  // false at the end of the input. Throws Error "SOURCE:LINE: ..." for a line over the bound.
  bool next(std::string& line);

  // A new bound for the following lines; `message` is what the error says (the default names
  // the bound in bytes).
  void set_limit(size_t max_line_bytes, std::string message = "");

  int line_number() const { return line_; }  // of the last line read; 0 before the first
  const std::string& source() const { return source_; }

 private:
  std::streambuf* buf_;
  std::string source_;
  size_t max_;
  std::string too_long_;
  int line_ = 0;
  bool eof_ = false;
};

}  // namespace mapfbench
