// `visible_from_point`: the part of face A a point P sees among occluders
// (PROTOCOL.md). The query is answered by the visibility structure of A and
// a small face B having P as a vertex, in the hyperplane through P along the
// coordinate axes most nearly parallel to H_A: only the lines through P are
// ever read from it (visible_region), so B's size is irrelevant to the
// answer and small B keeps the tree small.
#include <cmath>

#include "nvis/instances.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "query/dispatch.hpp"
#include "query/op.hpp"
#include "query/read.hpp"

namespace nvis::query {

namespace {

template <class K, std::size_t n>
std::vector<Point<n>> face_at(const Point<n>& p, const Face<n>& a) {
  const auto alpha = rounded<K, n + 1>(hyperplane_covector<K, n>(a), true);
  std::size_t j = 0;  // the axis along which H_A's normal is largest
  for (std::size_t k = 1; k < n; ++k)
    if (std::fabs(alpha[k]) > std::fabs(alpha[j])) j = k;
  std::vector<Point<n>> b{p};
  for (std::size_t k = 0; k < n; ++k) {
    if (k == j) continue;
    Point<n> q = p;
    q[k] += std::ldexp(std::fmax(std::fabs(p[k]), 1.0), -16);
    b.push_back(q);
  }
  return b;
}

template <class K, std::size_t n>
nlohmann::json from_point(const nlohmann::json& point, const nlohmann::json& face,
                          const nlohmann::json& occ) {
  const Point<n> p = read_point<n>(point, "point");
  const auto a = read_points<n>(face, "face");
  std::vector<std::vector<Point<n>>> occluders;
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const std::string what = "occluder " + std::to_string(i);
    occluders.push_back(read_points<n>(require_array(occ[i], what, "face.array"), what));
  }
  const Face<n> A = make_face<K, n>(a);
  if (in_hyperplane<K, n>(A, homogeneous<n>(p)))
    throw Error("point.in_face_plane",
                "the point lies in the face's hyperplane, so it sees none of the face's interior");
  const auto s = build_visibility<K, n>(a, face_at<K, n>(p, A), occluders);
  const auto r = visible_region(s, p, true);
  return {{"fraction", r.fraction}, {"regions", r.regions}};
}

}  // namespace

nlohmann::json answer_visible_from_point(const Query& query) {
  const auto& point = require_array(member(query.body, "point"), "\"point\"", "point.array");
  const auto& face = require_array(member(query.body, "face"), "\"face\"", "face.array");
  const auto& occ = read_occluders_member(query.body);
  const std::size_t dimension = read_dimension(point, "point");
  return with_kernel_and_dimension(
      query.kernel, dimension, [&]<class K, std::size_t n>() { return from_point<K, n>(point, face, occ); });
}

}  // namespace nvis::query
