#pragma once
// visibility(A, B, occluders): none, partial or full in the measure sense of
// PROTOCOL.md, exactly, with witnesses. The occluded label is in the answer
// iff some occluder meets int conv(A u B) in a set open in its hyperplane
// (blocked.hpp: an n-space test, exact for every n). The visible label is
// in it iff a visible leaf holds real lines in a set of positive measure:
// proven by a witness line strictly inside it (witness.hpp: double
// candidates; for a certified kernel, on a leaf nothing else settles, exact
// and aimed ones), or without one (n = 2, and n = 3 by the signs of the
// Pluecker form, grassmann.hpp); absent when every visible leaf is proven
// to hold no real line (the quadric test, on the leaf or on the parts of a
// few bisections of it). A visible leaf that none of these settles makes
// the query fail with visibility.undecided rather than guess, where the
// answer depends on it (the occluded label is in it)
// (docs/visibility.md). Witnesses of the occluded label come from its
// leaves, or the pre-pass's exactly aimed lines (sampled.hpp). From scratch,
// a sampled pre-pass answers `partial` first when it can, and `full` with
// blocked.hpp (sampled.hpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "nvis/visibility/answer.hpp"
#include "nvis/visibility/shaft/blocked.hpp"
#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/tree/cells.hpp"
#include "nvis/visibility/witness/early.hpp"
#include "nvis/visibility/witness/grassmann.hpp"
#include "nvis/visibility/witness/quadric_witness.hpp"
#include "nvis/visibility/witness/sampled.hpp"
#include "nvis/visibility/witness/witness.hpp"

namespace nvis {

namespace detail {

// Witnessed: a witness line was found. Real: the cell is proven to hold
// real lines in a set of positive measure (meets_grassmannian,
// grassmann.hpp) but no witness has been found yet. Unreal: proven to hold
// none (misses_grassmannian).
enum class Reality { Witnessed, Real, Unreal, Undecided };

// Bisect by the hyperplane through the ridge of two facets, the first
// such hyperplane that cuts the cell.
template <class K, std::size_t n>
std::optional<SplitResult<line_space_dim<n>, K>> bisect(const LineCone<K, n>& c) {
  for (std::size_t j = 1; j < c.num_facets(); ++j) {
    auto r = split(c, K::add(c.facet(0), K::negate(c.facet(j))));
    if (r.positive && r.negative) return r;
  }
  return std::nullopt;
}

template <class K, std::size_t n>
Reality reality(const LineCone<K, n>& c, const Shaft<K, n>& shaft, const ShaftPiece<K, n>& piece, int depth,
                std::optional<Segment<n>>& witness) {
  if ((witness = witness_line<K, n>(c, shaft, piece))) return Reality::Witnessed;
  if (misses_grassmannian<K, n>(c)) return Reality::Unreal;
  const auto r = depth > 0 ? bisect<K, n>(c) : std::nullopt;
  const auto proven = [&c] { return meets_grassmannian<K, n>(c) ? Reality::Real : Reality::Undecided; };
  if (!r) return proven();
  const Reality p = reality<K, n>(*r->positive, shaft, piece, depth - 1, witness);
  if (p == Reality::Witnessed) return p;
  const Reality q = reality<K, n>(*r->negative, shaft, piece, depth - 1, witness);
  if (q == Reality::Witnessed) return q;
  if (p == Reality::Unreal && q == Reality::Unreal) return Reality::Unreal;
  if (p == Reality::Real || q == Reality::Real) return Reality::Real;
  return proven();
}

// For a certified kernel, a leaf the double candidates, the quadric test
// and the bisections left without a witness gets the exactly computed
// candidates (witness.hpp, exact_witness_line), then for n = 3 the ones
// aimed at the Pluecker quadric (quadric_witness.hpp), whose search can
// also prove the leaf real. They come last because they cost the most:
// tried on every leaf and part the doubles missed, they made the n = 5
// pre-pass test six times slower. From 459910b to this they were kept to
// n <= 3: on an n = 4 nvis-fuzz scene of frame 2^-637 .. 2^976 (seed 1,
// case 10) they ran for minutes, while every interval of its lines had
// overflowed; since Filtered replaces an overflowed interval by the exact
// value's enclosure, its query takes 2.3 s and decides it (partial).
template <class K, std::size_t n, class Frame>
Reality dear_witness(const LineCone<K, n>& cell, const Shaft<K, n>& shaft, const ShaftPiece<K, n>& piece,
                     Frame frame, Reality r, std::optional<Segment<n>>& witness) {
  if constexpr (K::certified) {
    if ((witness = exact_witness_line<K, n>(cell, shaft, piece, frame()))) return Reality::Witnessed;
    if constexpr (n == 3) {
      QuadricSearch q = quadric_witness_line<K>(cell, shaft, piece, frame());
      if ((witness = q.witness)) return Reality::Witnessed;
      if (q.real) return Reality::Real;
    }
  }
  return r;
}

// An occluded witness aimed through the blockers (sampled.hpp), for when
// every occluded leaf is too thin for the cell witnesses.
template <class K, std::size_t n>
std::optional<Segment<n>> aimed_occluded_witness(const VisibilityStructure<K, n>& s) {
  BuildStats stats;
  const auto blockers = admitted_per_piece<K, n>(s, stats);
  std::size_t most = 0;
  for (const auto& piece : blockers) most = std::max(most, piece.size());
  SampledWitnesses<n> w;
  aim_exactly<K, n>(s, blockers, most, w);
  return w.occluded;
}

}  // namespace detail

namespace detail {

// What the lazy query learns from the leaves of a tree while it is built
// (build_tree_until): a witness from the first done visible leaf that the
// double candidates find one in, and from the first occluded one when the
// occluded label is in the answer. Once both labels it needs have
// witnesses the answer is settled and the build stops; what the pre-pass
// found counts from the start. `tried` lists the leaves whose candidates
// found nothing, so that a finished tree's decision skips them.
template <class K, std::size_t n>
struct EarlyLeaves {
  const VisibilityStructure<K, n>& s;
  bool occluded;  // blocked.hpp
  std::optional<Segment<n>> visible, occluded_line;
  std::vector<std::uint32_t> tried;

  bool operator()(std::uint32_t p, std::uint32_t id) {
    const bool vis = s.nodes[id].label == Label::Visible;
    auto& found = vis ? visible : occluded_line;
    if (!found && (vis || occluded)) {
      found = witness_line<K, n>(*s.cells[id], s.shaft, s.shaft.pieces[p]);
      if (!found) tried.push_back(id);
    }
    return visible && (occluded_line || !occluded);
  }
};

// visibility(s) below, told whether the occluded label is in the answer,
// the witnesses already known (exactly checked lines, from the pre-pass or
// the build's done leaves) and the leaves whose double candidates already
// failed (EarlyLeaves::tried; the first pass skips them).
template <class K, std::size_t n>
VisibilityAnswer<n> decide(const VisibilityStructure<K, n>& s, bool occluded,
                           std::optional<Segment<n>> visible_line, std::optional<Segment<n>> occluded_line,
                           const std::vector<std::uint32_t>& tried, int refine_depth) {
  std::optional<Segment<n>> found[2] = {visible_line, occluded ? occluded_line : std::nullopt};
  std::vector<bool> skip(s.nodes.size(), false);
  for (const std::uint32_t id : tried) skip[id] = true;
  bool real[2] = {false, occluded}, undecided[2] = {false, false};
  std::optional<BalanceFrame<n>> frame;
  const auto frame_of = [&]() -> const BalanceFrame<n>& {
    if (!frame) frame = balance_frame<n>(s.shaft.A.vertices, s.shaft.B.vertices);
    return *frame;
  };
  // First pass: cheap witnesses only; second: proofs for the labels without.
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t p = 0; p < s.roots.size(); ++p)
      for_each_leaf(s, p, [&](std::uint32_t id, const LineCone<K, n>& cell) {
        const int l = s.nodes[id].label == Label::Visible ? 0 : 1;
        if (found[l] || (l == 1 && !occluded)) return;
        const auto& piece = s.shaft.pieces[p];
        if (pass == 0) {
          if (!skip[id]) found[l] = witness_line<K, n>(cell, s.shaft, piece);
          return;
        }
        Reality r = reality<K, n>(cell, s.shaft, piece, refine_depth, found[l]);
        if (r == Reality::Real || r == Reality::Undecided)
          r = dear_witness<K, n>(cell, s.shaft, piece, frame_of, r, found[l]);
        real[l] = real[l] || r == Reality::Real;
        undecided[l] = undecided[l] || r == Reality::Undecided;
      });
  if (!found[1] && occluded) found[1] = aimed_occluded_witness<K, n>(s);
  // Without the occluded label the answer is `full` whatever the visible
  // leaves hold: the segments from relint A to relint B (distinct
  // hyperplanes) have positive measure and the occluded ones measure zero,
  // so only a `none` / `partial` choice needs the visible label decided.
  if (occluded && !found[0] && !real[0] && undecided[0])
    throw Error("visibility.undecided",
                "a visible cell could be neither shown to hold real lines nor shown to hold none");
  VisibilityAnswer<n> out;
  out.visible = found[0];
  out.occluded = found[1];
  const bool visible = found[0] || real[0];
  out.visibility = !occluded ? Visibility::Full : (!visible ? Visibility::None : Visibility::Partial);
  return out;
}

}  // namespace detail

// Requires the leaf cells (kept by the builder, or rebuild_cells()).
// Whether the occluded label is in the answer is decided in the n-space
// (blocked.hpp, exact for every n); the leaves give its witness, and decide
// the visible label. A label proven present (blocked.hpp, or
// Reality::Real) for which no leaf gave a witness is in the answer without
// one: its real lines lie in slivers that no line with double end points
// was found in.
template <class K, std::size_t n>
VisibilityAnswer<n> visibility(const VisibilityStructure<K, n>& s, int refine_depth = 3) {
  return detail::decide<K, n>(s, occluded_has_measure<K, n>(s), std::nullopt, std::nullopt, {}, refine_depth);
}

// The query from scratch. Lazy: the pre-pass before the shaft (early.hpp),
// then the sampled pre-pass (sampled.hpp), answers
// `partial` without a tree when two of its lines prove it, and `full` when
// it found a visible line and no occluder blocks lines of positive measure
// (blocked.hpp). Otherwise the tree is built from the same admitted
// blockers, depth-first, and the build stops as soon as its done leaves
// give the witnesses the answer needs (EarlyLeaves); a tree built to the
// end decides as visibility(build_visibility(a, b, occluders)) does.
template <class K, std::size_t n>
VisibilityAnswer<n> visibility(const std::vector<Point<n>>& a, const std::vector<Point<n>>& b,
                               const std::vector<std::vector<Point<n>>>& occluders) {
  InputFaces<n> faces = input_faces<K, n>(a, b, occluders);
  const FacePair<K, n> pair = classify<K, n>(faces.a, faces.b);
  // Certified kernels only: Double's answers and refusals stay the shaft's.
  EarlyPrepass<n> first;
  std::optional<Shaft<K, n>> shaft;
  if constexpr (K::certified) {
    first = early_prepass<K, n>(faces, pair);
    if (auto e = first.answer()) return *e;
    // Visible and not occluded is full: decided with conv(A u B) alone.
    if (first.witnesses.visible && !first.witnesses.occluded) {
      shaft = shaft_frame<K, n>(faces.a, faces.b, pair);
      if (!occluded_has_measure<K, n>(*shaft, faces.occluders))
        return {Visibility::Full, first.witnesses.visible, std::nullopt};
    }
  }
  if (!shaft) shaft = shaft_frame<K, n>(faces.a, faces.b, pair);
  add_pieces<K, n>(*shaft, pair);
  auto s = visibility_input<K, n>(a, b, occluders, std::move(faces.occluders), std::move(*shaft));
  const bool occluded = occluded_has_measure<K, n>(s);
  auto blockers = admitted_per_piece<K, n>(s, s.stats);
  // Only the exactly aimed candidates are new after the early step.
  SampledWitnesses<n> w = first.witnesses;
  if (!first.ran)
    w = sampled_witnesses<K, n>(s, blockers);
  else if (!w.occluded)
    detail::aim_exactly<K, n>(s, blockers, SampleBudget{}.aim_targets, w);
  if (w.partial()) return {Visibility::Partial, w.visible, w.occluded};
  if (w.visible && !occluded) return {Visibility::Full, w.visible, std::nullopt};
  detail::EarlyLeaves<K, n> early{s, occluded, w.visible, w.occluded, {}};
  if (!build_tree_until<K, n>(s, std::move(blockers), early)) {
    if (!occluded) return {Visibility::Full, early.visible, std::nullopt};
    return {Visibility::Partial, early.visible, early.occluded_line};
  }
  return detail::decide<K, n>(s, occluded, early.visible, early.occluded_line, early.tried, 3);
}

}  // namespace nvis
