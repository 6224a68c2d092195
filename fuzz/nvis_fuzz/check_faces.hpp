#pragma once
// Faces. make_face with Filtered must give exactly Exact's face
// (vertices, span, oriented boundary flats, off-plane point) or the same
// error with the same rule; every input point must be weakly inside every
// boundary flat.
#include <cstddef>
#include <exception>
#include <optional>
#include <string>

#include "nvis/geometry/face.hpp"
#include "nvis_fuzz/compare.hpp"
#include "nvis_fuzz/format.hpp"
#include "nvis_fuzz/gen_faces.hpp"

namespace nvis::fuzz {

template <std::size_t n>
struct FaceOutcome {
  std::optional<Face<n>> face;
  std::string rule;  // the nvis::Error rule, or "unexpected: ..." for any other exception
};

template <class K, std::size_t n>
FaceOutcome<n> build_face(const std::vector<Point<n>>& pts) {
  try {
    return {make_face<K, n>(pts), ""};
  } catch (const Error& e) {
    return {std::nullopt, e.rule()};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("unexpected: ") + e.what()};
  }
}

template <std::size_t n>
bool same_face(const Face<n>& a, const Face<n>& b) {
  if (a.vertices != b.vertices || a.span != b.span || a.off_plane != b.off_plane) return false;
  if (a.boundary.size() != b.boundary.size()) return false;
  for (std::size_t i = 0; i < a.boundary.size(); ++i)
    if (a.boundary[i].points != b.boundary[i].points || a.boundary[i].orientation != b.boundary[i].orientation)
      return false;
  return true;
}

template <std::size_t n>
bool same_outcome(const FaceOutcome<n>& a, const FaceOutcome<n>& b) {
  if (a.face.has_value() != b.face.has_value()) return false;
  return a.face ? same_face<n>(*a.face, *b.face) : a.rule == b.rule;
}

template <std::size_t n>
bool convex_position_holds(const Face<n>& f, const std::vector<Point<n>>& pts) {
  for (const auto& b : f.boundary)
    for (const auto& p : pts) {
      const Sign s = detail::in_plane_side<Exact, n>(b.points, homogeneous<n>(p), f.off_plane);
      if (to_int(s) * b.orientation < 0) return false;
    }
  return true;
}

template <std::size_t n>
void check_face(Source& src, Report& rep, const Pool<n>& pool, FaceInput<n>& in, FaceOutcome<n>& exact_out) {
  in = random_face_input<n>(src, pool);
  const std::string check = named<n>("make_face");
  rep.ran(check);
  exact_out = build_face<Exact, n>(in.pts);
  const auto f = build_face<Filtered, n>(in.pts);
  const auto describe = [&] {
    return hex(in.pts) + " (exact: " + (exact_out.face ? "face" : exact_out.rule) +
           ", filtered: " + (f.face ? "face" : f.rule) + ")";
  };
  if (!same_outcome<n>(exact_out, f) || exact_out.rule.starts_with("unexpected"))
    rep.fail(check, "filtered and exact faces differ on " + describe());
  if (!same_outcome<n>(exact_out, build_face<Double, n>(in.pts))) rep.double_disagrees(check);
  if (exact_out.face && !convex_position_holds<n>(*exact_out.face, in.pts))
    rep.fail(check, "an input point is outside a boundary flat of the face " + describe());
}

}  // namespace nvis::fuzz
