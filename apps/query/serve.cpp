#include "query/serve.hpp"

#include <string>

namespace nvis::query {

namespace {

// The next line, without its newline, into `line`; false at the end of the
// input. Of a line longer than max_line_bytes only max_line_bytes + 1 bytes
// are kept, enough for answer_line to refuse it: the rest is skipped as it
// is read, so an endless line costs neither memory nor a parse.
bool read_line(std::istream& in, std::string& line) {
  line.clear();
  std::streambuf* buffer = in.rdbuf();
  bool any = false;
  for (int c; (c = buffer->sbumpc()) != std::char_traits<char>::eof();) {
    any = true;
    if (c == '\n') return true;
    if (line.size() <= max_line_bytes) line.push_back(static_cast<char>(c));
  }
  in.setstate(std::ios::eofbit);
  return any;
}

}  // namespace

bool serve(std::istream& in, std::ostream& out, const Defaults& defaults) {
  std::string line;
  while (read_line(in, line)) {
    out << answer_line(line, defaults) << '\n' << std::flush;
    if (!out) return false;
  }
  return !in.bad();
}

}  // namespace nvis::query
