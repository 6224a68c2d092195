#pragma once
// The lazy pre-pass of the `visible` query: `partial` proven by two sample
// lines, before (and usually instead of) building the line-space BSP.
//
// What one candidate line l proves (docs/visibility.md, "The lazy
// pre-pass"). l is the line through two double points, one near A and one
// near B, and every decision below is an exact kernel sign of l:
//  - l strictly inside a shaft piece's minimal polytope: l, and every line
//    of an open neighbourhood of it, stabs the relative interiors of A and B
//    (Theorem 4, property 2; witness.hpp relies on the same fact).
//  - Against an admitted blocker of that piece (blocker.hpp, admit.hpp), l
//    stabs O' iff its signs are all >= 0 or all <= 0 (Theorem 3, both
//    classes), and a line of the piece meets the open segment between A and
//    B inside O iff it stabs O'. So a strictly positive and a strictly
//    negative sign mean l misses O' and so does a neighbourhood (the two
//    strict signs persist); all signs strictly of one sign mean l meets
//    relint O', inside the open wedge, and so does a neighbourhood.
//  - A culled occluder meets no segment of a line strictly inside the
//    piece: O' is empty, or lies on the closed outer side of a facet of
//    conv(A u B) (a segment from relint A to relint B touching it would lie
//    in that facet, and so would A and B), or some hyperplane of it is
//    strictly negative and another strictly positive on the whole interior
//    of the piece.
// A candidate unblocked, strictly, by every admitted blocker of its piece
// thus proves a set of visible lines of positive measure; one strictly
// blocked by some blocker proves a set of occluded lines of positive
// measure (PROTOCOL.md's measure sense; the P_AB - U P_ABOi of Sect. 5.1 is
// then neither empty nor all of P_AB up to measure zero). Both found: the
// answer is `partial`, exactly. A zero sign never decides: that blocker
// proves nothing for this line, and the line is no visible witness.
//
// Candidates depend on the input doubles only (the faces' vertices and
// H_B's canonical rounding), never on kernel-specific values, so Filtered
// and Exact test the same lines, decide them identically (exact signs) and
// print the same witnesses. They are: pairs of points of A and B (the
// centroids, then fixed pseudo-random barycentres), which find visible
// lines; lines from points of A through an occluder's vertex centroid to
// H_B, for the biggest blockers first, which find occluded ones; and, if
// those find none, one line per such blocker aimed exactly through a point
// of O' inside conv(A u B) (aim_exactly), for an occluder that only grazes
// the shaft. When they do not find both, the caller builds the BSP
// (visibility.hpp), which alone can prove `none` or `full`.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/visibility/region/face_chart.hpp"
#include "nvis/visibility/shaft/admit.hpp"
#include "nvis/visibility/shaft/blocker_point.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/witness/witness.hpp"

namespace nvis {

template <std::size_t n>
struct SampledWitnesses {
  std::optional<Segment<n>> visible, occluded;
  std::size_t lines = 0;  // candidate lines tested
  bool partial() const { return visible && occluded; }
};

// How many candidates of each family the pre-pass tries at most.
struct SampleBudget {
  std::size_t pairs = 32;       // lines between points of A and B
  std::size_t aims = 32;        // lines from A through occluders
  std::size_t aim_targets = 8;  // occluders aimed at, the biggest blockers first
};

namespace detail {

// splitmix64 (Steele, Lea and Flood 2014): a fixed sequence, so the samples
// are the same for every kernel and every run.
inline double sample_unit(std::uint64_t stream, std::uint64_t k, std::uint64_t i) {
  std::uint64_t x = stream * 0x9e3779b97f4a7c15ull + k * 0xbf58476d1ce4e5b9ull + i * 0x94d049bb133111ebull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

// Sample k of a face: its vertex centroid for k = 0, else the barycentre
// with weights in [1/16, 17/16), all positive so the point is well inside.
template <std::size_t n>
Point<n> face_sample(const std::vector<Point<n>>& v, std::uint64_t stream, std::uint64_t k) {
  Point<n> p{};
  double total = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double w = k == 0 ? 1.0 : 0.0625 + sample_unit(stream, k, i);
    total += w;
    for (std::size_t j = 0; j < n; ++j) p[j] += w * v[i][j];
  }
  for (auto& x : p) x /= total;
  return p;
}

template <std::size_t n>
Point<n> centroid(const std::vector<Point<n>>& v) {
  return face_sample<n>(v, 0, 0);
}

enum class Blocks { No, Yes, Unsure };

// Whether a blocker blocks l and a neighbourhood of it (Yes: every sign
// strictly one way), misses them (No: a strict sign each way), or neither
// is shown (a zero sign decides nothing).
template <class K, std::size_t n>
Blocks blocks(const Blocker<K, n>& b, const LineVec<K, n>& l) {
  thread_local std::vector<Sign> sign;
  sign.resize(b.planes.size());
  K::template sign_dots<line_space_dim<n>>(l, b.planes, sign);
  bool pos = false, neg = false, zero = false;
  for (const Sign s : sign) {
    pos = pos || s == Sign::Positive;
    neg = neg || s == Sign::Negative;
    zero = zero || s == Sign::Zero;
  }
  if (pos && neg) return Blocks::No;
  return zero || (!pos && !neg) ? Blocks::Unsure : Blocks::Yes;
}

enum class Seen { Visible, Occluded, Unsure };

template <class K, std::size_t n>
Seen seen(const std::vector<AdmittedBlocker<K, n>>& blockers, const LineVec<K, n>& l) {
  bool unsure = false;
  for (const auto& a : blockers) {
    const Blocks x = blocks<K, n>(a.blocker, l);
    if (x == Blocks::Yes) return Seen::Occluded;
    unsure = unsure || x == Blocks::Unsure;
  }
  return unsure ? Seen::Unsure : Seen::Visible;
}

// Tests the line from a to b and keeps it as the witness it proves to be,
// if that witness is still missing.
template <class K, std::size_t n>
void try_line(const Shaft<K, n>& shaft, const std::vector<std::vector<AdmittedBlocker<K, n>>>& blockers,
              const Point<n>& a, const Point<n>& b, SampledWitnesses<n>& w) {
  if (a == b) return;
  charge_budget(1 + blockers.size());  // budget.hpp
  ++w.lines;
  const auto l = line_vec<K, n>(homogeneous<n>(a), homogeneous<n>(b));
  for (std::size_t p = 0; p < shaft.pieces.size(); ++p) {
    if (!shaft.pieces[p].cone.contains_strictly(l)) continue;
    const Seen s = seen<K, n>(blockers[p], l);
    if (s == Seen::Visible && !w.visible) w.visible = Segment<n>{a, b};
    if (s == Seen::Occluded && !w.occluded) w.occluded = Segment<n>{a, b};
    return;  // the pieces' interiors are disjoint
  }
}

// The occluders to aim at: the admitted ones, each piece's biggest blockers
// first, without repeats.
template <class K, std::size_t n>
std::vector<std::uint32_t> aim_targets(const std::vector<std::vector<AdmittedBlocker<K, n>>>& blockers,
                                       std::size_t most) {
  std::vector<std::uint32_t> out;
  for (const auto& piece : blockers)
    for (const auto& a : piece) {
      if (out.size() == most) return out;
      bool seen_before = false;
      for (const auto o : out) seen_before = seen_before || o == a.occluder;
      if (!seen_before) out.push_back(a.occluder);
    }
  return out;
}

// Occluded candidates aimed exactly: for each of the first `most` admitted
// blockers of each piece, a point o strictly inside O' and conv(A u B)
// (blocker_point.hpp), and from the piece's part of A the exact region of
// points x whose line x ^ o lies in the piece's minimal polytope
// (FaceChart::clip_to_cone); the line from its centroid through o to H_B.
template <class K, std::size_t n>
void aim_exactly(const VisibilityStructure<K, n>& s,
                 const std::vector<std::vector<AdmittedBlocker<K, n>>>& blockers, std::size_t most,
                 SampledWitnesses<n>& w) {
  const FaceChart<K, n> chart(s.shaft.ha);
  const auto hb = rounded<K, n + 1>(s.shaft.hb, true);
  for (std::size_t p = 0; p < s.shaft.pieces.size() && !w.occluded; ++p) {
    const auto& piece = s.shaft.pieces[p];
    const auto root = chart.hull(piece.a);
    for (std::size_t k = 0; k < blockers[p].size() && k < most && !w.occluded; ++k) {
      const auto o = blocking_point<K, n>(s.shaft, piece, s.occluders[blockers[p][k].occluder]);
      if (!o) continue;
      const auto r = chart.clip_to_cone(root, piece.cone, point_vec<K, n>(*o));
      const auto a = r ? chart.centroid(*r) : std::nullopt;
      const auto b = a ? meet_in_doubles<n>(*a, *o, hb) : std::nullopt;
      if (b) try_line<K, n>(s.shaft, blockers, *a, *b, w);
    }
  }
}

}  // namespace detail

// The pre-pass on a structure from visibility_input, whose pieces' admitted
// blockers are `blockers` (admit.hpp). Returns what it proved; partial()
// when it proved both witnesses.
template <class K, std::size_t n>
SampledWitnesses<n> sampled_witnesses(const VisibilityStructure<K, n>& s,
                                      const std::vector<std::vector<AdmittedBlocker<K, n>>>& blockers,
                                      SampleBudget budget = {}) {
  SampledWitnesses<n> w;
  const auto targets = detail::aim_targets<K, n>(blockers, budget.aim_targets);
  if (targets.empty()) return w;  // nothing can block: no occluded witness
  const auto& av = s.shaft.A.vertices;
  const auto& bv = s.shaft.B.vertices;
  const auto hb = rounded<K, n + 1>(s.shaft.hb, true);
  std::size_t pair = 0, aim = 0;
  while (!w.partial() && (pair < budget.pairs || aim < budget.aims)) {
    if (!w.occluded && aim < budget.aims) {
      const Point<n> a = detail::face_sample<n>(av, 3, aim / targets.size());
      const Point<n> c = detail::centroid<n>(s.occluders[targets[aim % targets.size()]].vertices);
      if (const auto b = detail::meet_in_doubles<n>(a, c, hb))
        detail::try_line<K, n>(s.shaft, blockers, a, *b, w);
    }
    ++aim;
    if (!w.visible && pair < budget.pairs)
      detail::try_line<K, n>(s.shaft, blockers, detail::face_sample<n>(av, 1, pair),
                             detail::face_sample<n>(bv, 2, pair), w);
    ++pair;
  }
  if (!w.occluded) detail::aim_exactly<K, n>(s, blockers, budget.aim_targets, w);
  return w;
}

// The pre-pass alone, from the inputs: what the lazy query would prove.
template <class K, std::size_t n>
SampledWitnesses<n> sampled_witnesses(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                                      const std::vector<std::vector<Point<n>>>& occluders) {
  const auto s = visibility_input<K, n>(a, b, occluders);
  BuildStats stats;
  return sampled_witnesses<K, n>(s, admitted_per_piece<K, n>(s, stats));
}

}  // namespace nvis
