#pragma once
// A scene's outcome against the independent oracle
// (testing/include/nvis/testing/segment_oracle.hpp: rational arithmetic
// only, none of nvis's line space, geometry or kernels). A scene the
// oracle finds a face of spanning no hyperplane must be refused with a
// face.* rule, one with A and B in one hyperplane with faces.coplanar, and
// any other scene must not be refused. An answer must be the exact angular
// sweep's (n = 2), or survive the random rational segments (n >= 3: a
// clear one refutes `none`, a blocked one `full`); every witness of Exact
// and Filtered must be a clear (visible) or blocked (occluded) segment.
// An undecided scene is noted with what the oracle says of it.
#include <cstddef>
#include <random>
#include <string>

#include "nvis/testing/segment_oracle.hpp"
#include "nvis_fuzz/check_visibility.hpp"

namespace nvis::fuzz {

// Segments per scene for n >= 3, as in tests/test_visibility_oracle.cpp.
template <std::size_t n>
constexpr std::size_t kOracleSegments = n == 3 ? 400 : (n == 4 ? 300 : 200);

template <std::size_t n>
std::optional<oracle::RatScene> rat_scene(const SceneInput<n>& in) {
  return oracle::make_rat_scene(in.a.pts, in.b.pts, occluder_points<n>(in));
}

// The oracle's verdict on one witness: "" when it holds.
template <std::size_t n>
std::string witness_error(const std::optional<Segment<n>>& w, oracle::Verdict want,
                          const oracle::RatScene& rs) {
  if (!w) return "";
  const auto v = oracle::line_verdict(oracle::to_rat(w->a), oracle::to_rat(w->b), rs);
  return v == want ? "" : std::string("a witness the oracle calls ") + oracle::to_string(v);
}

template <class K, std::size_t n>
std::string witnesses_error(const VisOutcome<K, n>& v, const oracle::RatScene& rs) {
  const std::string a = witness_error<n>(v.answer->visible, oracle::Verdict::Clear, rs);
  return a.empty() ? witness_error<n>(v.answer->occluded, oracle::Verdict::Blocked, rs) : a;
}

// What the oracle says the answer is ("" when n >= 3 leaves it open), or
// the disagreement with nvis's answer `got` ("undecided" included).
struct OracleView {
  std::string answer, disagreement;
};

template <std::size_t n>
OracleView oracle_view(const oracle::RatScene& rs, const std::string& got, std::size_t segments,
                       std::mt19937_64& rng) {
  if constexpr (n == 2) {
    const auto sw = oracle::sweep_visibility(rs);
    if (sw.grazing != 0 || sw.visibility == "undetermined")
      return {sw.visibility, "the sweep met a grazing line or none between A and B (an oracle bug)"};
    if (!is_answer(got) || got == sw.visibility) return {sw.visibility, ""};
    return {sw.visibility, "nvis answers " + got + ", the exact sweep " + sw.visibility};
  } else {
    const auto s = oracle::sample_segments(rs, segments, rng);
    const std::string seen = s.clear || s.blocked ? oracle::answer(s.clear > 0, s.blocked > 0) : "";
    const std::string refuted = is_answer(got) ? oracle::refuted(got, s) : "";
    return {seen, refuted.empty() ? "" : "nvis answers " + got + ": " + refuted};
  }
}

// The refusal rule the oracle expects ("" for none); `rs` is the scene.
inline std::string expected_refusal(const std::optional<oracle::RatScene>& rs) {
  if (!rs) return "face.";
  return oracle::in_hyperplane(rs->a, rs->b) ? "faces.coplanar" : "";
}

template <std::size_t n>
void check_oracle(Report& rep, const SceneInput<n>& in, const SceneRun<n>& run, const std::string& gen,
                  std::size_t segments, std::mt19937_64& rng, const std::string& desc) {
  const std::string check = named<n>("visibility/oracle"), got = run.outcome();
  rep.ran(check);
  const auto rs = rat_scene<n>(in);
  const std::string want = expected_refusal(rs);
  if (!want.empty() || is_refusal(got)) {
    if (want.empty() || !got.starts_with(want))
      rep.fail(check, "nvis " + got + ", the oracle expects " + (want.empty() ? "an answer" : want + "*") +
                          " on " + desc);
    return;
  }
  const OracleView view = oracle_view<n>(*rs, got, segments, rng);
  if (!view.disagreement.empty()) rep.fail(check, view.disagreement + " on " + desc);
  if (is_undecided(got))
    rep.outcomes().note(n, gen,
                        "undecided, oracle " + (view.answer.empty() ? "sees no segment" : view.answer));
  if (!run.exact.answer || !run.filtered.answer) return;
  for (const std::string& w : {witnesses_error(run.exact, *rs), witnesses_error(run.filtered, *rs)})
    if (!w.empty()) rep.fail(check, w + " on " + desc);
  if (n > 2 && view.answer == got)
    rep.outcomes().note(n, gen, "oracle samples showed each kind the answer claims");
}

}  // namespace nvis::fuzz
