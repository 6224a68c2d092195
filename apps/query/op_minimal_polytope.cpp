// `minimal_polytope`: the lines stabbing two faces (Theorem 4, Sect. 4.3.5),
// one polytope per regular/boundary pair, or its pointed parts when the faces
// overlap on H_A ^ H_B (docs/minimal-polytope.md).
#include "nvis/instances.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/polytope_json.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <class K, std::size_t n>
nlohmann::json minimal_polytope_of(const nlohmann::json& a, const nlohmann::json& b) {
  const Face<n> A = make_face<K, n>(read_points<n>(a, "face a"));
  const Face<n> B = make_face<K, n>(read_points<n>(b, "face b"));
  const auto mp = minimal_polytope<K, n>(A, B);
  nlohmann::json polytopes = nlohmann::json::array();
  for (const auto& c : mp.polytopes()) polytopes.push_back(polytope_json(c));
  return {{"configuration", std::string(to_string(mp.configuration))}, {"polytopes", polytopes}};
}

}  // namespace

nlohmann::json answer_minimal_polytope(const Query& query) {
  const auto& a = require_array(member(query.body, "a"), "\"a\"", "face.array");
  const auto& b = require_array(member(query.body, "b"), "\"b\"", "face.array");
  if (a.empty()) throw Error("face.too_few_points", "face a has no points");
  const std::size_t dimension = read_dimension(a[0], "face a point 0");
  return with_kernel_and_dimension(query.kernel, dimension,
                                   [&]<class K, std::size_t n>() { return minimal_polytope_of<K, n>(a, b); });
}

}  // namespace nvis::query
