#pragma once
// The f-vector of a polytope from its facets' vertex sets, level by level
// from the facets down, as in Kaibel and Pfetsch 2002 ("Computing the face
// lattice of a polytope from its vertex-facet incidences"): the faces covered
// by a face G are the maximal sets G & V(f). Three savings make the cost grow
// with the faces rather than with faces x facets; all three rest on the
// lattice being a polytope's, where every interval [H, P] of length 2 holds
// exactly two faces (the diamond property):
//
// - the facets of G are found among G & R over the facets R of one face P
//   that G is a facet of (G's parent), not over all facets of the polytope:
//   a facet H of G is G & R for the other face R of [H, P] (the restriction
//   of Kliem and Stump's face iterator, 2022), and R is then H's only
//   producer. A facet of G has at least dim G vertices, so smaller
//   candidates are dropped before the maximality test;
// - a simplex's facets are its vertex sets less one vertex, with no
//   candidates (the n = 5 minimal polytope of two random 4-simplices has
//   5.5 million faces, 99 % of them simplices);
// - a face enters its level's hash set from few of the faces covering it.
//   Order the covers G of H by their number of vertices, then by the least
//   vertex of G - H (distinct covers have disjoint sets G - H): any rule
//   that never turns the first away finds H. G passes H when it precedes
//   the covers it knows of: the producer R, and, for a simplex G, H + w for
//   every w with G + w a face (`link`), a simplex cover of H as small as G.
//   Two random 4-simplices: 1.2 insertions a face, against 9.5 covering
//   pairs a face.
//
// On incidences that are not a polytope's (a floating kernel's) the count
// stops after the levels a polytope has, but is not the lattice of the
// incidences; the validator derives that one by definition (lattice.hpp).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "nvis/kernels/budget.hpp"
#include "nvis/polytope/fixed_bits.hpp"

namespace nvis::detail {

// A face that is a simplex, with vertices w outside it such that
// vertices + w is a face (some of them: those its covers told).
template <std::size_t W>
struct SimplexFace {
  FixedBits<W> vertices;
  FixedBits<W> link;
};

// A face that is not a simplex, with the index of its parent's facet list.
template <std::size_t W>
struct GeneralFace {
  FixedBits<W> vertices;
  std::uint32_t parent;
};

// The faces of one level, simplices and others apart: a simplex needs its
// link, any other face its parent, and 16 bytes a face instead of 24 are
// fewer new pages (the kernel's page faults were a quarter of the count).
template <std::size_t W>
struct FaceLevel {
  std::vector<SimplexFace<W>> simplices;
  std::vector<GeneralFace<W>> general;
  std::size_t size() const { return simplices.size() + general.size(); }
};

// The hash set that deduplicates the faces of the level being built, an
// open-addressing table whose slots hold a tag (the hash's high half), the
// kind of face and its index in the level's arrays. Insertions wait in a
// short queue after prefetching their slot: a level's table is tens of
// megabytes, and a miss per insertion was half of the count's time. One
// table serves every level (the level being read needs only its arrays), so
// its pages are touched once.
template <std::size_t W>
class FaceTable {
 public:
  // Starts filling `level`, emptied, with room for `expected` faces. Arrays
  // reserve four times what they need, address space rather than pages until
  // used, so that a larger level does not move them to new pages.
  void reset(FaceLevel<W>& level, std::size_t expected) {
    level_ = &level;
    level.simplices.clear();
    level.general.clear();
    reserve(level.simplices, expected);
    reserve(level.general, expected);
    std::size_t cap = 64;
    while (3 * cap < 4 * expected) cap *= 2;
    resize_slots(cap);
    added_ = 0;
  }

  void add_simplex(const FixedBits<W>& vertices, const FixedBits<W>& link) { add({vertices, link, 0, true}); }
  void add_general(const FixedBits<W>& vertices, std::uint32_t parent) { add({vertices, {}, parent, false}); }

  void flush() {
    for (std::size_t i = added_ > queue_length ? added_ - queue_length : 0; i < added_; ++i)
      insert(queue_[i % queue_length]);
    added_ = 0;
  }

 private:
  static constexpr std::size_t queue_length = 16;
  static constexpr std::uint64_t general_bit = std::uint64_t{1} << 31;
  struct Pending {
    FixedBits<W> vertices;
    FixedBits<W> link;
    std::uint32_t parent;
    bool simplex;
    std::uint64_t hash = 0;
  };

  void add(Pending p) {
    p.hash = p.vertices.hash();
    Pending& slot = queue_[added_ % queue_length];
    if (added_ >= queue_length) insert(slot);
    slot = p;
    __builtin_prefetch(&slots_[p.hash & (slots_.size() - 1)]);
    ++added_;
  }

  // Slot: tag << 32 | general_bit (a face that is not a simplex) | index + 1.
  static std::uint64_t slot_of(std::uint64_t hash, bool simplex, std::size_t index) {
    return (hash >> 32) << 32 | (simplex ? 0 : general_bit) | (index + 1);
  }

  const FixedBits<W>& vertices_at(std::uint64_t slot) const {
    const std::size_t i = (slot & (general_bit - 1)) - 1;
    return slot & general_bit ? level_->general[i].vertices : level_->simplices[i].vertices;
  }

  void insert(const Pending& p) {
    if (4 * (level_->size() + 1) > 3 * slots_.size()) grow();
    const std::uint64_t tag = p.hash >> 32;
    for (std::size_t s = p.hash & (slots_.size() - 1);; s = (s + 1) & (slots_.size() - 1)) {
      const std::uint64_t slot = slots_[s];
      if (slot == 0) {
        slots_[s] = slot_of(p.hash, p.simplex, p.simplex ? level_->simplices.size() : level_->general.size());
        if (p.simplex)
          level_->simplices.push_back({p.vertices, p.link});
        else
          level_->general.push_back({p.vertices, p.parent});
        return;
      }
      if (slot >> 32 != tag || !(vertices_at(slot) == p.vertices)) continue;
      if (p.simplex) {
        FixedBits<W>& link = level_->simplices[(slot & (general_bit - 1)) - 1].link;
        link = link | p.link;
      }
      return;
    }
  }

  void place(std::uint64_t hash, bool simplex, std::size_t index) {
    std::size_t s = hash & (slots_.size() - 1);
    while (slots_[s]) s = (s + 1) & (slots_.size() - 1);
    slots_[s] = slot_of(hash, simplex, index);
  }

  template <class T>
  static void reserve(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(4 * n);
  }

  void resize_slots(std::size_t cap) {
    reserve(slots_, cap);
    slots_.assign(cap, 0);
  }

  void grow() {
    resize_slots(2 * slots_.size());
    for (std::size_t i = 0; i < level_->simplices.size(); ++i)
      place(level_->simplices[i].vertices.hash(), true, i);
    for (std::size_t i = 0; i < level_->general.size(); ++i)
      place(level_->general[i].vertices.hash(), false, i);
  }

  FaceLevel<W>* level_ = nullptr;
  std::vector<std::uint64_t> slots_;
  std::array<Pending, queue_length> queue_;
  std::size_t added_ = 0;
};

// Facet lists of the faces of one level that are not simplices, one after
// another: face i's facets are facets[begin[i] .. begin[i+1]).
template <std::size_t W>
struct FacetLists {
  std::vector<FixedBits<W>> facets;
  std::vector<std::uint32_t> begin{0};

  void clear() {
    facets.clear();
    begin.assign(1, 0);
  }
};

template <std::size_t W>
class FaceCounter {
 public:
  // `facets`: the vertex sets of the facets of a (levels)-polytope's cone,
  // levels = D - 1 for a cone of R^D.
  FaceCounter(std::vector<FixedBits<W>> facets, std::size_t levels) : levels_(levels) {
    for (const auto& v : facets) {
      if (v.count() <= levels)
        level_.simplices.push_back({v, {}});
      else
        level_.general.push_back({v, 0});
    }
    // The polytope is the parent of every facet, with all of them as its list.
    parents_.facets = std::move(facets);
    parents_.begin.push_back(static_cast<std::uint32_t>(parents_.facets.size()));
  }

  // Face counts by dimension, vertices first (the polytope itself and the
  // empty face left out).
  std::vector<std::size_t> run() {
    std::vector<std::size_t> f{level_.size()};
    for (std::size_t k = 0; k + 1 < levels_; ++k) {
      table_.reset(next_, expected_size(f));
      lists_.clear();
      reserve_lists();
      // A level-k face has dimension levels - 1 - k; its facets have at
      // least that many vertices, and it is a simplex with one more.
      const std::size_t need = levels_ - 1 - k;
      // Charged to the thread's budget (budget.hpp): simplices by the
      // thousand, as each costs a few dozen ns; any other face by its
      // parent's list, which its candidates scan.
      const auto& simplices = level_.simplices;
      for (std::size_t block = 0; block < simplices.size(); block += 1024) {
        const std::size_t end = std::min(block + 1024, simplices.size());
        charge_budget(end - block);
        for (std::size_t i = block; i < end; ++i) simplex_facets(simplices[i]);
      }
      for (const auto& g : level_.general) {
        charge_budget(1 + parents_.begin[g.parent + 1] - parents_.begin[g.parent]);
        general_facets(g, need);
      }
      table_.flush();
      f.push_back(next_.size());
      std::swap(parents_, lists_);
      std::swap(level_, next_);
    }
    std::reverse(f.begin(), f.end());
    return f;
  }

 private:
  struct Candidate {
    FixedBits<W> meet;
    FixedBits<W> producer;
    std::size_t size;
  };

  // The next level's size if it grows as the last one did (a table that
  // grows is rebuilt, and its memory is new pages to the kernel: the levels
  // of two random 4-simplices grow by up to 8 times, then shrink).
  static std::size_t expected_size(const std::vector<std::size_t>& f) {
    const auto last = static_cast<double>(f.back());
    if (f.size() < 2) return 4 * f.back();
    return static_cast<std::size_t>(last / std::max(static_cast<double>(f[f.size() - 2]), 1.0) * last) + 1;
  }

  // G's facets are G - u; each passes when u is below every known link
  // vertex, and carries G's link and u into its own.
  void simplex_facets(const SimplexFace<W>& g) {
    g.vertices.below(g.link.lowest()).for_each([&](std::size_t u) {
      FixedBits<W> h = g.vertices, link = g.link;
      h.erase(u);
      link.insert(u);
      if (!h.empty()) table_.add_simplex(h, link);
    });
  }

  // G's facets are the maximal candidates G & R over its parent's facets R,
  // larger ones first so that one pass over the kept ones decides. A facet
  // with `need` vertices is a simplex, with no link known: G, not a
  // simplex, is not H + w. G's list is kept only if a face that is not a
  // simplex names G its parent (the lists were 115 MB on a 60-vertex cone).
  void general_facets(const GeneralFace<W>& g, std::size_t need) {
    candidates_.clear();
    for (std::uint32_t i = parents_.begin[g.parent]; i < parents_.begin[g.parent + 1]; ++i) {
      const FixedBits<W>& r = parents_.facets[i];
      const FixedBits<W> meet = g.vertices & r;
      const std::size_t size = meet.count();
      if (size >= need && !(meet == g.vertices)) candidates_.push_back({meet, r, size});
    }
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& a, const Candidate& b) { return a.size > b.size; });
    const auto list = static_cast<std::uint32_t>(lists_.begin.size() - 1);
    const std::size_t first = lists_.facets.size(), size = g.vertices.count();
    bool named = false;
    for (const Candidate& c : candidates_) {
      bool covered = false;
      for (std::size_t i = first; i < lists_.facets.size() && !covered; ++i)
        covered = c.meet.subset_of(lists_.facets[i]);
      if (covered) continue;
      lists_.facets.push_back(c.meet);
      if (!precedes(size, g.vertices - c.meet, c.producer.count(), c.producer - c.meet)) continue;
      if (c.size > need) {
        table_.add_general(c.meet, list);
        named = true;
      } else {
        table_.add_simplex(c.meet, {});
      }
    }
    if (named)
      lists_.begin.push_back(static_cast<std::uint32_t>(lists_.facets.size()));
    else
      lists_.facets.resize(first);
  }

  // The order of a face H's covers G that decides which pass H: fewer
  // vertices first, then the least vertex of G - H (`rest`). A simplex H's
  // covers with the fewest vertices are its simplex covers H + w, ordered by
  // w, so the simplex rule (u below every link vertex) never turns away the
  // first; among the others, fewer vertices mean a shorter list for H's
  // candidates (the facets of a 60-vertex cone's largest facets have lists
  // of 2,700; choosing covers by their least vertex alone scanned 1,800 per
  // face at the second level, by their size first 21).
  static bool precedes(std::size_t size, const FixedBits<W>& rest, std::size_t other_size,
                       const FixedBits<W>& other_rest) {
    if (size != other_size) return size < other_size;
    return rest.lowest() < other_rest.lowest();
  }

  // An upper bound on the facet lists the level's faces that are not
  // simplices will write, reserved (address space until used) so that the
  // array is not copied as it grows.
  void reserve_lists() {
    std::size_t bound = 0;
    for (const auto& g : level_.general) bound += parents_.begin[g.parent + 1] - parents_.begin[g.parent];
    if (lists_.facets.capacity() < bound) lists_.facets.reserve(bound);
  }

  std::size_t levels_;
  FaceLevel<W> level_, next_;
  FaceTable<W> table_;
  FacetLists<W> parents_, lists_;
  std::vector<Candidate> candidates_;
};

template <std::size_t W>
std::vector<std::size_t> count_faces(std::vector<FixedBits<W>> facets, std::size_t levels) {
  return FaceCounter<W>(std::move(facets), levels).run();
}

}  // namespace nvis::detail
