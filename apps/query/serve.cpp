#include "query/serve.hpp"

#include <string>

namespace nvis::query {

bool serve(std::istream& in, std::ostream& out, Kernel default_kernel) {
  std::string line;
  while (std::getline(in, line)) {
    out << answer_line(line, default_kernel) << '\n' << std::flush;
    if (!out) return false;
  }
  return !in.bad();
}

}  // namespace nvis::query
