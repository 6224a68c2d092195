#pragma once
// The streaming loop of `nvis query`: each line read is answered and flushed
// before the next is read, so a client can hold a conversation over a pipe.
#include <istream>
#include <ostream>

#include "query/answer.hpp"

namespace nvis::query {

// False when reading or writing failed (the command then exits non-zero).
bool serve(std::istream& in, std::ostream& out, const Defaults& defaults);

}  // namespace nvis::query
