// `stabs`: where the infinite line PQ meets a convex (n-1)-face (Theorem 3).
#include "nvis/geometry/stabs.hpp"
#include "nvis/instances.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <class K, std::size_t n>
nlohmann::json stabs_of(const nlohmann::json& line, const nlohmann::json& face) {
  const auto pq = read_line<n>(line);
  const Face<n> f = make_face<K, n>(read_points<n>(face, "face"));
  return {{"result", std::string(to_string(stabs<K, n>(pq[0], pq[1], f)))}};
}

}  // namespace

nlohmann::json answer_stabs(const Query& query) {
  const auto& line = read_line_member(query.body);
  const auto& face = require_array(member(query.body, "face"), "\"face\"", "face.array");
  const std::size_t dimension = read_dimension(line[0], "line point 0");
  return with_kernel_and_dimension(query.kernel, dimension,
                                   [&]<class K, std::size_t n>() { return stabs_of<K, n>(line, face); });
}

}  // namespace nvis::query
