#pragma once
// The `visible` query's first step, before the shaft: the sampled pre-pass
// (sampled.hpp) with its candidates tested without the minimal polytope,
// for a face pair whose hyperplanes cut neither face (Theorem 4's case).
//
// There the minimal polytope's interior is the set of lines that strictly
// stab relint A and relint B. Such a line is a ^ b with a and b positive
// combinations of all the vertices of A and B, so a positive combination of
// all the a_i ^ b_j, which span the line space (the faces' hyperplanes are
// distinct, so span(A) ^ span(B) is all of it); conversely, Theorem 4's
// property 2. Strict signs against the boundary flats of A and of B
// (Theorem 3, boundary_blocker) say the first. The occluders are their O'
// in the wedge between H_A and H_B (wedge_blocker), not culled against
// conv(A u B): culling drops only blockers that no line strictly inside the
// polytope stabs, so each candidate gets the answer the shaft would give.
//
// The hull of the a_i ^ b_j, and that of A u B, were most of a small query:
// at n = 3 with 0 or 1 occluder, 80 % of about 130 us (perf, Filtered). This
// step answers `partial` (a visible and an occluded candidate) and `full`
// (a visible candidate, and no occluder reaches the wedge); anything else
// is left to the shaft's path (visibility.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/visibility/answer.hpp"
#include "nvis/visibility/shaft/blocker.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/witness/sampled.hpp"

namespace nvis {

namespace detail {

template <class K, std::size_t n>
struct EarlyInput {
  Blocker<K, n> a, b;                           // A's and B's boundary flats
  std::vector<AdmittedBlocker<K, n>> blockers;  // O' of each occluder reaching the wedge
  std::array<double, n + 1> ha, hb;             // H_A and H_B rounded, for the aimed candidates
};

// The candidate's line from a to b, tested as sampled.hpp's try_line does,
// with the strict stab of A and B for the membership in the polytope.
template <class K, std::size_t n>
void try_early_line(const EarlyInput<K, n>& in, const Point<n>& a, const Point<n>& b,
                    SampledWitnesses<n>& w) {
  if (a == b) return;
  charge_budget(1 + in.blockers.size());  // budget.hpp
  ++w.lines;
  const auto l = line_vec<K, n>(homogeneous<n>(a), homogeneous<n>(b));
  if (blocks<K, n>(in.a, l) != Blocks::Yes || blocks<K, n>(in.b, l) != Blocks::Yes) return;
  const Seen s = seen<K, n>(in.blockers, l);
  if (s == Seen::Visible && !w.visible) w.visible = Segment<n>{a, b};
  if (s == Seen::Occluded && !w.occluded) w.occluded = Segment<n>{a, b};
}

// A point of n-space plus or minus a vector, in doubles (a candidate's
// points need not be exact: the candidate is tested exactly).
template <std::size_t n>
Point<n> shifted(const Point<n>& p, const Point<n>& d, double s) {
  Point<n> out;
  for (std::size_t i = 0; i < n; ++i) out[i] = p[i] + s * d[i];
  return out;
}

// Occluded candidate k: a line through a point o of an occluder, parallel
// to a line from a point of A to a point of B (rounds 0, 3, 6, ...), or
// from a point of A to H_B (rounds 1, 4, ...) or of B to H_A (2, 5, ...).
// The shaft's pre-pass aims from A through O's centroid only; when O lies
// near the shaft's side that line leaves through the side (on tilted boxes
// with one small simplex between them, 34 of 44 queries went on to the
// shaft's exact aim), while a line through o along the shaft's direction
// stays inside it.
template <class K, std::size_t n>
void aim_early(const EarlyInput<K, n>& in, const InputFaces<n>& f, const std::vector<std::uint32_t>& targets,
               std::size_t k, SampledWitnesses<n>& w) {
  const std::size_t round = k / targets.size(), r = round / 3;
  const Point<n> o = face_sample<n>(f.occluders[targets[k % targets.size()]].vertices, 4, r);
  std::optional<Point<n>> p, q;
  if (round % 3 == 0) {
    const Point<n> a = face_sample<n>(f.a.vertices, 5, r), b = face_sample<n>(f.b.vertices, 6, r);
    Point<n> d;
    for (std::size_t i = 0; i < n; ++i) d[i] = b[i] - a[i];
    const Point<n> back = shifted<n>(o, d, -1), ahead = shifted<n>(o, d, 1);
    p = meet_in_doubles<n>(back, ahead, in.ha);
    q = meet_in_doubles<n>(back, ahead, in.hb);
  } else if (round % 3 == 1) {
    p = face_sample<n>(f.a.vertices, 3, r);
    q = meet_in_doubles<n>(*p, o, in.hb);
  } else {
    q = face_sample<n>(f.b.vertices, 3, r);
    p = meet_in_doubles<n>(*q, o, in.ha);
  }
  if (p && q) try_early_line<K, n>(in, *p, *q, w);
}

// sampled_witnesses' candidates: pairs of points of A and B, in its order,
// and lines through the occluders (aim_early).
template <class K, std::size_t n>
SampledWitnesses<n> early_witnesses(const EarlyInput<K, n>& in, const InputFaces<n>& f, SampleBudget budget) {
  SampledWitnesses<n> w;
  std::vector<std::uint32_t> targets;
  for (const auto& b : in.blockers)
    if (targets.size() < budget.aim_targets) targets.push_back(b.occluder);
  const bool need_occluded = !targets.empty();
  std::size_t pair = 0, aim = 0;
  while (!w.visible || (need_occluded && !w.occluded)) {
    if (pair >= budget.pairs && (!need_occluded || aim >= budget.aims)) break;
    if (need_occluded && !w.occluded && aim < budget.aims) aim_early<K, n>(in, f, targets, aim, w);
    ++aim;
    // A pair's line can prove either label: it goes on for the occluded one.
    if (pair < budget.pairs)
      try_early_line<K, n>(in, face_sample<n>(f.a.vertices, 1, pair), face_sample<n>(f.b.vertices, 2, pair),
                           w);
    ++pair;
  }
  return w;
}

}  // namespace detail

// What the step proved: its witnesses, and whether no occluder reaches the
// wedge (then nothing blocks a segment from A to B). When it ran, it tried
// the sampled pre-pass's pairs, with the same verdicts or (against a
// blocker the shaft would cull) an unsure one instead of a miss, and aims
// that replace the pre-pass's: only the shaft's exact aims are left.
template <std::size_t n>
struct EarlyPrepass {
  bool ran = false;  // false when a face's hyperplane cuts the other face
  SampledWitnesses<n> witnesses;
  bool unblocked = false;
  std::optional<VisibilityAnswer<n>> answer() const {
    const auto& w = witnesses;
    if (w.partial()) return VisibilityAnswer<n>{Visibility::Partial, w.visible, w.occluded};
    if (w.visible && unblocked) return VisibilityAnswer<n>{Visibility::Full, w.visible, std::nullopt};
    return std::nullopt;
  }
};

// The step on the query's faces, checked (input_faces), and their pair
// p = classify(f.a, f.b); nothing proved when a face's hyperplane cuts the
// other face.
template <class K, std::size_t n>
EarlyPrepass<n> early_prepass(const InputFaces<n>& f, const FacePair<K, n>& p, SampleBudget budget = {}) {
  if (p.configuration == Configuration::Interior) return {};
  const HVec<K, n> wa = detail::oriented<K, n + 1>(p.ha, detail::strict_side<K, n>(p.ha, p.b));
  const HVec<K, n> wb = detail::oriented<K, n + 1>(p.hb, detail::strict_side<K, n>(p.hb, p.a));
  detail::EarlyInput<K, n> in{boundary_blocker<K, n>(f.a),
                              boundary_blocker<K, n>(f.b),
                              {},
                              rounded<K, n + 1>(p.ha, true),
                              rounded<K, n + 1>(p.hb, true)};
  for (std::uint32_t o = 0; o < f.occluders.size(); ++o) {
    charge_budget();  // budget.hpp: each clips a face
    if (auto b = wedge_blocker<K, n>(wa, wb, f.occluders[o])) in.blockers.push_back({o, std::move(*b)});
  }
  return {true, detail::early_witnesses<K, n>(in, f, budget), in.blockers.empty()};
}

// The same, classifying the pair (faces.coplanar is refused as make_shaft
// would).
template <class K, std::size_t n>
EarlyPrepass<n> early_prepass(const InputFaces<n>& f, SampleBudget budget = {}) {
  return early_prepass<K, n>(f, classify<K, n>(f.a, f.b), budget);
}

}  // namespace nvis
