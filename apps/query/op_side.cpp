// `side`: the sign of det(P, Q, R1, ..., R(n-1)) in homogeneous form, i.e.
// of L ^ F for the line L = PQ and the flat F (Property 2).
#include "nvis/geometry/flat.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <class K, std::size_t n>
nlohmann::json side_of(const nlohmann::json& line, const nlohmann::json& flat) {
  const auto pq = read_line<n>(line);
  if (flat.size() != n - 1)
    throw Error("flat.count", "in the " + std::to_string(n) + "-space a flat is given by " + std::to_string(n - 1) +
                                  " points, got " + std::to_string(flat.size()));
  Flat<n> f;
  for (std::size_t i = 0; i + 1 < n; ++i) f.points[i] = homogeneous<n>(read_point<n>(flat[i], "flat point " + std::to_string(i)));
  return {{"sign", to_int(side<K, n>(homogeneous<n>(pq[0]), homogeneous<n>(pq[1]), f))}};
}

}  // namespace

nlohmann::json answer_side(const Query& query) {
  const auto& line = read_line_member(query.body);
  const auto& flat = require_array(member(query.body, "flat"), "\"flat\"", "flat.count");
  const std::size_t dimension = read_dimension(line[0], "line point 0");
  return with_kernel_and_dimension(query.kernel, dimension,
                                   [&]<class K, std::size_t n>() { return side_of<K, n>(line, flat); });
}

}  // namespace nvis::query
