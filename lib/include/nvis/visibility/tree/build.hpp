#pragma once
// Building the visibility structure (bsp.hpp): its input (faces, shaft)
// and its tree, whole (build_tree) or until its done leaves settle what the
// caller needs (build_tree_until). How the tree is built is in builder.hpp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "nvis/visibility/tree/builder.hpp"

namespace nvis {

namespace detail {

template <class K, std::size_t n>
Face<n> named_face(const std::vector<Point<n>>& pts, const std::string& what) {
  try {
    return make_face<K, n>(pts);
  } catch (const Error& e) {
    if (e.rule() == "limit.exceeded") throw;  // the query's limit, not this face's fault
    throw Error(e.rule(), what + ": " + e.what());
  }
}

}  // namespace detail

// The query's faces, checked (make_face), each error naming its face.
template <std::size_t n>
struct InputFaces {
  Face<n> a, b;
  std::vector<Face<n>> occluders;
};

template <class K, std::size_t n>
InputFaces<n> input_faces(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                          const std::vector<std::vector<Point<n>>>& occluders) {
  InputFaces<n> f{detail::named_face<K, n>(a, "face a"), detail::named_face<K, n>(b, "face b"), {}};
  for (std::size_t i = 0; i < occluders.size(); ++i)
    f.occluders.push_back(detail::named_face<K, n>(occluders[i], "occluder " + std::to_string(i)));
  return f;
}

// The structure's input, faces and shaft, without the tree: what both the
// builder and the lazy `visible` pre-pass (sampled.hpp) start from. This
// one takes the checked occluders and the shaft already made.
template <class K, std::size_t n>
VisibilityStructure<K, n> visibility_input(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                           const std::vector<std::vector<Point<n>>>& occluders,
                                           std::vector<Face<n>> occluder_faces, Shaft<K, n> shaft,
                                           BuildOptions options = {}) {
  VisibilityStructure<K, n> s;
  s.a_points = a;
  s.b_points = b;
  s.occluder_points = occluders;
  s.options = options;
  s.occluders = std::move(occluder_faces);
  s.shaft = std::move(shaft);
  return s;
}

template <class K, std::size_t n>
VisibilityStructure<K, n> visibility_input(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                           const std::vector<std::vector<Point<n>>>& occluders,
                                           BuildOptions options = {}) {
  InputFaces<n> f = input_faces<K, n>(a, b, occluders);
  return visibility_input<K, n>(a, b, occluders, std::move(f.occluders), make_shaft<K, n>(f.a, f.b), options);
}

// The tree of a structure from visibility_input. `blockers[p]`, when given,
// is admitted_blockers(s, p, s.stats), already computed and counted.
template <class K, std::size_t n>
void build_tree(VisibilityStructure<K, n>& s, std::vector<std::vector<AdmittedBlocker<K, n>>> blockers = {}) {
  detail::BspBuilder<K, n>(s).build(std::move(blockers), [](std::uint32_t, std::uint32_t) { return false; });
}

// The same build, told each leaf as soon as it is done: done(piece, node
// id) is called on every occluded leaf and on every visible leaf that has
// taken the last blocker, and returning true stops the build. Returns
// whether the tree was finished; an unfinished one is only good for what
// `done` learnt from its leaves (the lazy query, visibility.hpp).
template <class K, std::size_t n, class Done>
bool build_tree_until(VisibilityStructure<K, n>& s, std::vector<std::vector<AdmittedBlocker<K, n>>> blockers,
                      Done&& done) {
  return detail::BspBuilder<K, n>(s).build(std::move(blockers), done);
}

template <class K, std::size_t n>
VisibilityStructure<K, n> build_visibility(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                           const std::vector<std::vector<Point<n>>>& occluders,
                                           BuildOptions options = {}) {
  VisibilityStructure<K, n> s = visibility_input<K, n>(a, b, occluders, options);
  build_tree<K, n>(s);
  return s;
}

}  // namespace nvis
