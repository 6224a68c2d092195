// `visible`: global visibility between faces A and B among occluders
// (PROTOCOL.md), with witness segments [a, b] (docs/visibility.md).
#include "nvis/instances.hpp"
#include "nvis/visibility/visibility.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <std::size_t n>
nlohmann::json segment_json(const Segment<n>& s) {
  return nlohmann::json::array({s.a, s.b});
}

template <class K, std::size_t n>
nlohmann::json visible_of(const nlohmann::json& a, const nlohmann::json& b, const nlohmann::json& occ) {
  std::vector<std::vector<Point<n>>> occluders;
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const std::string what = "occluder " + std::to_string(i);
    occluders.push_back(read_points<n>(require_array(occ[i], what, "face.array"), what));
  }
  const auto r = visibility<K, n>(read_points<n>(a, "face a"), read_points<n>(b, "face b"), occluders);
  nlohmann::json out = {{"visibility", std::string(to_string(r.visibility))}};
  if (r.visible) out["witness_visible"] = segment_json<n>(*r.visible);
  if (r.occluded) out["witness_occluded"] = segment_json<n>(*r.occluded);
  return out;
}

}  // namespace

nlohmann::json answer_visible(const Query& query) {
  const auto& a = require_array(member(query.body, "a"), "\"a\"", "face.array");
  const auto& b = require_array(member(query.body, "b"), "\"b\"", "face.array");
  const auto& occ = read_occluders_member(query.body);
  if (a.empty()) throw Error("face.too_few_points", "face a has no points");
  const std::size_t dimension = read_dimension(a[0], "face a point 0");
  return with_kernel_and_dimension(query.kernel, dimension,
                                   [&]<class K, std::size_t n>() { return visible_of<K, n>(a, b, occ); });
}

}  // namespace nvis::query
