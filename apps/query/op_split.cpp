// `split`: the Bajaj-Pascucci split of each polytope of `minimal_polytope`
// by the hyperplane of the line space dual to an (n-2)-flat (Theorem 2).
#include "nvis/instances.hpp"
#include "nvis/polytope/minimal_polytope.hpp"
#include "nvis/polytope/split.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/polytope_json.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <std::size_t D, class K>
nlohmann::json part_json(const std::optional<Cone<D, K>>& c) {
  return c ? polytope_json(*c) : nlohmann::json(nullptr);
}

template <class K, std::size_t n>
nlohmann::json split_of(const nlohmann::json& a, const nlohmann::json& b, const nlohmann::json& flat) {
  if (flat.size() != n - 1)
    throw Error("flat.count", "in the " + std::to_string(n) + "-space a flat is given by " +
                                  std::to_string(n - 1) + " points, got " + std::to_string(flat.size()));
  std::array<HPoint<n>, n - 1> r;
  for (std::size_t i = 0; i + 1 < n; ++i)
    r[i] = homogeneous<n>(read_point<n>(flat[i], "flat point " + std::to_string(i)));
  const auto h = flat_vec<K, n>(r, 1);
  if (detail::is_zero_vec<line_space_dim<n>, K>(h))
    throw Error("flat.degenerate", "the flat's points are not independent, so they span no (n-2)-flat");
  const Face<n> A = make_face<K, n>(read_points<n>(a, "face a"));
  const Face<n> B = make_face<K, n>(read_points<n>(b, "face b"));
  nlohmann::json pieces = nlohmann::json::array();
  for (const auto& c : minimal_polytope<K, n>(A, B).polytopes()) {
    const auto s = split(c, h);
    pieces.push_back({{"positive", part_json(s.positive)}, {"negative", part_json(s.negative)}});
  }
  return {{"pieces", pieces}};
}

}  // namespace

nlohmann::json answer_split(const Query& query) {
  const auto& a = require_array(member(query.body, "a"), "\"a\"", "face.array");
  const auto& b = require_array(member(query.body, "b"), "\"b\"", "face.array");
  const auto& flat = require_array(member(query.body, "flat"), "\"flat\"", "flat.count");
  if (a.empty()) throw Error("face.too_few_points", "face a has no points");
  const std::size_t dimension = read_dimension(a[0], "face a point 0");
  return with_kernel_and_dimension(query.kernel, dimension,
                                   [&]<class K, std::size_t n>() { return split_of<K, n>(a, b, flat); });
}

}  // namespace nvis::query
