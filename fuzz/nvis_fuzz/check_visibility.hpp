#pragma once
// Global visibility on random and degenerate scenes
// (gen_scenes.hpp): Filtered must build Exact's BSP tree (the same nodes,
// hyperplane sources, leaf labels and counts) and give Exact's `visibility`
// answer, or fail with the same rule; every witness of either is checked
// exactly by an independent judge of the segment between the line's points
// on H_A and H_B; the answer must not depend on the build options (culling,
// skipping uncut cells, pruning). Double is counted where it differs or
// gives a witness the judge rejects. The lazy pre-pass of the `visible`
// query (sampled.hpp) must prove the same witnesses in Filtered and Exact,
// judged right, and never contradict the tree; the from-scratch query
// (pre-pass, then a depth-first build that stops at its first telling
// leaves) must give the tree's answer in both, with judged witnesses.
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "nvis/geometry/stabs.hpp"
#include "nvis/testing/judge_witness.hpp"
#include "nvis/visibility/visibility.hpp"
#include "nvis_fuzz/compare.hpp"
#include "nvis_fuzz/format.hpp"
#include "nvis_fuzz/gen_scenes.hpp"

namespace nvis::fuzz {

template <class K, std::size_t n>
struct VisOutcome {
  std::optional<VisibilityStructure<K, n>> s;  // when the build succeeded
  std::optional<VisibilityAnswer<n>> answer;
  std::string rule;  // the error's rule, when building or answering threw
};

template <std::size_t n>
std::vector<std::vector<Point<n>>> occluder_points(const SceneInput<n>& in) {
  std::vector<std::vector<Point<n>>> out;
  for (const auto& o : in.occluders) out.push_back(o.pts);
  return out;
}

// f(out) fills an outcome; an error leaves its rule, and an exception that
// is no nvis::Error is recorded as "unexpected: ..." (a failure). A passed
// limit (limit.exceeded, from a budget the driver set on the scene) is no
// outcome of this kernel: it ends the whole scene (visibility_case.hpp),
// since the kernels' other runs would be compared with a cut-off one.
template <class K, std::size_t n, class F>
VisOutcome<K, n> outcome_of(F&& f) {
  VisOutcome<K, n> out;
  try {
    f(out);
  } catch (const Error& e) {
    if (e.rule() == "limit.exceeded") throw;
    out.rule = e.rule();
  } catch (const std::exception& e) {
    out.rule = std::string("unexpected: ") + e.what();
  }
  return out;
}

template <class K, std::size_t n>
VisOutcome<K, n> run_visibility(const SceneInput<n>& in, BuildOptions o) {
  return outcome_of<K, n>([&](VisOutcome<K, n>& out) {
    out.s = build_visibility<K, n>(in.a.pts, in.b.pts, occluder_points<n>(in), o);
    out.answer = visibility(*out.s);
  });
}

// The from-scratch query, with no structure kept.
template <class K, std::size_t n>
VisOutcome<K, n> run_lazy_query(const SceneInput<n>& in) {
  return outcome_of<K, n>([&](VisOutcome<K, n>& out) {
    out.answer = visibility<K, n>(in.a.pts, in.b.pts, occluder_points<n>(in));
  });
}

// Whether the answer's witnesses are right: a visible one judged visible, an
// occluded one occluded, and none for a label the answer leaves out. A label
// may be in the answer without a witness when it is proven real but no line
// with double end points was found (visibility.hpp); check_visibility counts
// those as visibility/nN/unwitnessed.
template <class K, std::size_t n>
bool witnesses_hold(const VisOutcome<K, n>& v, const VisOutcome<Exact, n>& judge_scene) {
  const auto& s = *judge_scene.s;
  const auto& r = *v.answer;
  if (r.visible && r.visibility == Visibility::None) return false;
  if (r.occluded && r.visibility == Visibility::Full) return false;
  if (r.visible && judge_witness<n>(*r.visible, s.shaft.A, s.shaft.B, s.occluders) != 0) return false;
  if (r.occluded && judge_witness<n>(*r.occluded, s.shaft.A, s.shaft.B, s.occluders) != 1) return false;
  return true;
}

template <class K, std::size_t n>
LineVec<Exact, n> exact_of(const LineVec<K, n>& v) {
  if constexpr (std::is_same_v<K, Exact>)
    return v;
  else
    return K::exact(v);
}

// Two hyperplanes of the line space equal up to a positive factor, decided
// exactly (every 2x2 minor zero, positive dot product).
template <std::size_t n>
bool same_plane(const LineVec<Exact, n>& a, const LineVec<Exact, n>& b) {
  constexpr std::size_t D = line_space_dim<n>;
  for (std::size_t i = 0; i < D; ++i)
    for (std::size_t j = i + 1; j < D; ++j)
      if (Exact::sign_apply(
              [i, j](auto, const auto& x, const auto& y) {
                using T = std::decay_t<decltype(x[0])>;
                return T(x[i] * y[j] - x[j] * y[i]);
              },
              a, b) != Sign::Zero)
        return false;
  return Exact::sign_dot(a, b) == Sign::Positive;
}

// The same tree: the same nodes (children, leaf labels) splitting by the
// same hyperplanes (compared exactly when both kernels are certified; plane
// numbers may differ, since the builder's table of shared planes finds
// copies by a hash of rounded doubles, which Filtered and Exact round
// differently), and the same node and cull counts.
template <class K1, class K2, std::size_t n>
bool same_tree(const VisibilityStructure<K1, n>& x, const VisibilityStructure<K2, n>& y) {
  if (x.nodes.size() != y.nodes.size() || x.roots != y.roots) return false;
  for (std::size_t i = 0; i < x.nodes.size(); ++i) {
    const BspNode &p = x.nodes[i], &q = y.nodes[i];
    if (p.leaf() != q.leaf() || p.label != q.label || (!p.leaf() && (p.pos != q.pos || p.neg != q.neg)))
      return false;
    if constexpr (K1::certified && K2::certified)
      if (!p.leaf() && !same_plane<n>(exact_of<K1, n>(x.planes[p.plane]), exact_of<K2, n>(y.planes[q.plane])))
        return false;
  }
  const BuildStats &a = x.stats, &b = y.stats;
  return a.culled_empty == b.culled_empty && a.culled_shaft == b.culled_shaft &&
         a.inner_nodes == b.inner_nodes && a.leaves == b.leaves && a.visible_leaves == b.visible_leaves &&
         a.occluded_leaves == b.occluded_leaves && a.empty_leaves == b.empty_leaves;
}

template <std::size_t n>
std::string describe_scene(const SceneInput<n>& in, BuildOptions o) {
  std::string s = "A " + hex(in.a.pts) + " B " + hex(in.b.pts);
  for (std::size_t i = 0; i < in.occluders.size(); ++i)
    s += " O" + std::to_string(i) + " (" + in.kinds[i] + ") " + hex(in.occluders[i].pts);
  return s + " options cull " + std::to_string(o.cull) + " skip_uncut " + std::to_string(o.skip_uncut) +
         " prune " + std::to_string(o.prune);
}

template <std::size_t n>
std::string outcome_name(const std::string& rule, const std::optional<VisibilityAnswer<n>>& a) {
  return a ? std::string(to_string(a->visibility)) : rule;
}

template <std::size_t n>
void check_double_visibility(Report& rep, const SceneInput<n>& in, BuildOptions o,
                             const VisOutcome<Exact, n>& e) {
  const auto d = run_visibility<Double, n>(in, o);
  const std::string check = named<n>("visibility");
  if (d.s && e.s && !same_tree(*d.s, *e.s)) rep.double_disagrees(check + "/tree");
  if (d.rule != e.rule) return rep.double_disagrees(check + "/outcome");
  if (!e.answer) return;
  if (d.answer->visibility != e.answer->visibility) rep.double_disagrees(check + "/answer");
  if (!witnesses_hold(d, e)) rep.double_disagrees(check + "/witness");
}

template <class K, std::size_t n>
SampledWitnesses<n> sampled_of(const SceneInput<n>& in) {
  return sampled_witnesses<K, n>(in.a.pts, in.b.pts, occluder_points<n>(in));
}

template <std::size_t n>
bool same_segment(const std::optional<Segment<n>>& x, const std::optional<Segment<n>>& y) {
  return x.has_value() == y.has_value() && (!x || (x->a == y->a && x->b == y->b));
}

// The n-space test of the occluded label (blocked.hpp) on Filtered and
// Exact, against the tree's occluded leaves: an occluded leaf with a
// witness line (exactly inside it, judged here) means some occluder blocks
// lines of positive measure.
template <std::size_t n>
void check_occluded_measure(Report& rep, const SceneInput<n>& in, const VisOutcome<Exact, n>& e,
                            const std::string& desc) {
  const std::string check = named<n>("visibility/occluded_measure");
  const auto run = [&]<class K>(K) {
    return occluded_has_measure<K, n>(visibility_input<K, n>(in.a.pts, in.b.pts, occluder_points<n>(in)));
  };
  const bool exact = run(Exact{});
  rep.ran(check + (exact ? "/positive" : "/zero"));
  if (exact != run(Filtered{})) rep.fail(check, "Filtered and Exact differ on " + desc);
  const auto& s = *e.s;
  bool witnessed = false;
  for (std::size_t p = 0; p < s.roots.size() && !witnessed; ++p)
    for_each_leaf(s, p, [&](std::uint32_t id, const LineCone<Exact, n>& cell) {
      if (witnessed || s.nodes[id].label != Label::Occluded) return;
      const auto w = witness_line<Exact, n>(cell, s.shaft, s.shaft.pieces[p]);
      witnessed = w && judge_witness<n>(*w, s.shaft.A, s.shaft.B, s.occluders) == 1;
    });
  if (witnessed && !exact)
    rep.fail(check,
             "an occluded leaf holds an occluded line, but no occluder blocks a set of positive measure on " +
                 desc);
}

// The lazy pre-pass of `visible` (sampled.hpp): Filtered proves Exact's
// witnesses, each passes the judge, and what they prove agrees with the
// tree's answer where the tree decides.
template <std::size_t n>
void check_sampled(Report& rep, const SceneInput<n>& in, const VisOutcome<Exact, n>& e,
                   const std::string& desc) {
  if (!e.s) return;
  const std::string check = named<n>("visibility/sampled");
  rep.ran(check);
  const auto se = sampled_of<Exact, n>(in), sf = sampled_of<Filtered, n>(in);
  if (!same_segment<n>(se.visible, sf.visible) || !same_segment<n>(se.occluded, sf.occluded))
    rep.fail(check, "Filtered and Exact pre-passes differ on " + desc);
  const auto& s = *e.s;
  if (se.visible && judge_witness<n>(*se.visible, s.shaft.A, s.shaft.B, s.occluders) != 0)
    rep.fail(check, "a pre-pass visible witness is wrong on " + desc);
  if (se.occluded && judge_witness<n>(*se.occluded, s.shaft.A, s.shaft.B, s.occluders) != 1)
    rep.fail(check, "a pre-pass occluded witness is wrong on " + desc);
  check_occluded_measure<n>(rep, in, e, desc);
  if (!e.answer) return;  // the tree could not decide: nothing to compare with
  if (se.partial()) rep.ran(check + "/partial");
  const Visibility v = e.answer->visibility;
  if ((se.visible && v == Visibility::None) || (se.occluded && v == Visibility::Full))
    rep.fail(check, "the pre-pass contradicts the tree's " + std::string(to_string(v)) + " on " + desc);
}

// The from-scratch query, `nvis query` `visible` (visibility.hpp): the
// tree's answer, in Filtered and Exact alike, where the tree decides; its
// witnesses may come from other leaves than the tree's, so they are judged.
// It knows at least what the tree does, so it fails only where that fails.
// Returns Exact's outcome ("" when the tree failed), what `nvis query`
// `visible` answers.
template <std::size_t n>
std::string check_lazy_query(Report& rep, const SceneInput<n>& in, const VisOutcome<Exact, n>& e,
                             const std::string& desc) {
  if (!e.s) return "";
  const std::string check = named<n>("visibility/lazy");
  rep.ran(check);
  const auto le = run_lazy_query<Exact, n>(in);
  const auto lf = run_lazy_query<Filtered, n>(in);
  const std::string outcome = outcome_name<n>(le.rule, le.answer);
  if (le.rule != lf.rule || (le.answer && lf.answer->visibility != le.answer->visibility)) {
    rep.fail(check, "Filtered and Exact lazy queries differ on " + desc);
    return outcome;
  }
  if (!le.answer) {
    if (le.rule != e.rule)
      rep.fail(check, "the lazy query fails (" + le.rule + ") where the tree does not on " + desc);
    return outcome;
  }
  if (!e.answer) {
    rep.ran(check + "/settled_undecided");
    return outcome;
  }
  if (le.answer->visibility != e.answer->visibility)
    rep.fail(check, "the lazy query answers " + std::string(to_string(le.answer->visibility)) +
                        ", the tree " + std::string(to_string(e.answer->visibility)) + " on " + desc);
  if (!witnesses_hold(le, e) || !witnesses_hold(lf, e)) rep.fail(check, "a lazy witness is wrong on " + desc);
  if ((e.answer->visible && !le.answer->visible) || (e.answer->occluded && !le.answer->occluded))
    rep.fail(check, "the lazy query lacks a witness the tree has on " + desc);
  return outcome;
}

// What a scene's tree ended in, for the outcome table and the oracle.
template <std::size_t n>
struct SceneRun {
  VisOutcome<Exact, n> exact;
  VisOutcome<Filtered, n> filtered;
  std::string lazy;  // the from-scratch query's outcome ("" when not run)
  std::string outcome() const { return outcome_name<n>(exact.rule, exact.answer); }
};

// The decided answer: Filtered's is Exact's, both kernels' witnesses are
// judged, and the answer does not depend on the build options.
template <std::size_t n>
void check_answer(Report& rep, const SceneInput<n>& in, BuildOptions o, const SceneRun<n>& run,
                  const std::string& desc) {
  const std::string check = named<n>("visibility");
  const auto &e = run.exact, &f = run.filtered;
  rep.ran(check + "/" + std::string(to_string(e.answer->visibility)));
  if (f.answer->visibility != e.answer->visibility)
    rep.fail(check, "answers differ (exact " + outcome_name<n>(e.rule, e.answer) + ", filtered " +
                        outcome_name<n>(f.rule, f.answer) + ") on " + desc);
  const auto& a = *e.answer;
  if ((!a.visible && a.visibility != Visibility::None) || (!a.occluded && a.visibility != Visibility::Full))
    rep.ran(check + "/unwitnessed");
  if (!witnesses_hold(e, e)) rep.fail(check, "an exact witness is wrong on " + desc);
  if (!witnesses_hold(f, e)) rep.fail(check, "a filtered witness is wrong on " + desc);
  // The answer is a property of the scene, not of how the tree was built.
  if (o.cull && o.skip_uncut && o.prune) return;
  rep.ran(check + "/options");
  const auto plain = run_visibility<Exact, n>(in, BuildOptions{});
  if (plain.rule != e.rule || plain.answer->visibility != e.answer->visibility)
    rep.fail(check, "the answer depends on the build options (" + outcome_name<n>(plain.rule, plain.answer) +
                        " with all on) on " + desc);
}

// The build options of a scene: each of culling, skipping uncut cells and
// pruning off one time in four.
inline BuildOptions random_options(Source& src) {
  BuildOptions o;
  o.cull = !src.chance(4);
  o.skip_uncut = !src.chance(4);
  o.prune = !src.chance(4);
  return o;
}

// Every check of one scene, Exact's outcome judging the others.
template <std::size_t n>
SceneRun<n> check_scene(Report& rep, const SceneInput<n>& in, BuildOptions o) {
  const std::string check = named<n>("visibility"), desc = describe_scene<n>(in, o);
  rep.ran(check);
  rep.trace_input(check, desc);
  SceneRun<n> run{run_visibility<Exact, n>(in, o), run_visibility<Filtered, n>(in, o), ""};
  const auto &e = run.exact, &f = run.filtered;
  if (e.s.has_value() != f.s.has_value() || (e.s && !same_tree(*e.s, *f.s)))
    rep.fail(check, "BSP trees differ on " + desc);
  if (e.rule != f.rule || e.rule.starts_with("unexpected")) {
    rep.fail(check, "outcomes differ (exact " + outcome_name<n>(e.rule, e.answer) + ", filtered " +
                        outcome_name<n>(f.rule, f.answer) + ") on " + desc);
    return run;
  }
  check_double_visibility<n>(rep, in, o, e);
  check_sampled<n>(rep, in, e, desc);
  run.lazy = check_lazy_query<n>(rep, in, e, desc);
  if (!e.answer) {
    rep.ran(check + "/" + e.rule);
    return run;
  }
  check_answer<n>(rep, in, o, run, desc);
  return run;
}

}  // namespace nvis::fuzz
