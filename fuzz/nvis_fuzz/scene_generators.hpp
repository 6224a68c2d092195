#pragma once
// The scene generators of the visibility family: the fuzz harness's own
// (gen_scenes.hpp: degenerate faces and occluders on dyadic frames; a face
// may end up spanning no hyperplane, so a refusal is allowed), and
// testing/'s slab and simplex scenes (random_scenes.hpp, which the oracle
// test also runs; every face spans a hyperplane, so a refusal is a bug).
// testing/'s generators draw from std::mt19937_64, seeded here from the
// case's source, so that a case replays alone.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nvis/testing/random_scenes.hpp"
#include "nvis_fuzz/gen_scenes.hpp"

namespace nvis::fuzz {

enum class Generator { Fuzz, Slabs, Simplices };

inline constexpr Generator kGenerators[] = {Generator::Fuzz, Generator::Slabs, Generator::Simplices};

inline const char* name(Generator g) {
  switch (g) {
    case Generator::Fuzz:
      return "fuzz";
    case Generator::Slabs:
      return "slabs";
    case Generator::Simplices:
      return "simplices";
  }
  return "?";
}

inline std::optional<Generator> generator_named(const std::string& s) {
  for (Generator g : kGenerators)
    if (s == name(g)) return g;
  return std::nullopt;
}

// Whether every scene of the generator is valid (faces spanning
// hyperplanes, A and B in different ones).
inline bool promises_valid(Generator g) {
  return g != Generator::Fuzz;
}

template <std::size_t n>
FaceInput<n> face_input(std::vector<Point<n>> pts) {
  FaceInput<n> f;
  f.pts = std::move(pts);
  f.exact = false;  // no grid behind these points
  return f;
}

template <std::size_t n>
SceneInput<n> scene_input(gen::PointScene<n> p, const char* kind) {
  SceneInput<n> s{face_input<n>(std::move(p.a)), face_input<n>(std::move(p.b)), {}, {}};
  for (auto& o : p.occ) {
    s.occluders.push_back(face_input<n>(std::move(o)));
    s.kinds.push_back(kind);
  }
  return s;
}

// The points of the fuzz generator's scene drawn from Source(seed), with a
// pool of its own: a scene for callers outside the driver (the oracle test,
// the small-query benchmark).
template <std::size_t n>
gen::PointScene<n> fuzz_point_scene(std::uint64_t seed) {
  Source src(seed);
  const auto pool = random_pool<n>(src);
  const auto in = random_scene<n>(src, pool);
  gen::PointScene<n> s{in.a.pts, in.b.pts, {}};
  for (const auto& o : in.occluders) s.occ.push_back(o.pts);
  return s;
}

// A scene of testing/'s generators (not Generator::Fuzz, which needs the
// case's pool: random_scene).
template <std::size_t n>
SceneInput<n> testing_scene(Generator g, Source& src) {
  std::mt19937_64 rng(src.below(std::numeric_limits<std::uint64_t>::max()));
  if (g == Generator::Slabs) return scene_input<n>(gen::slab_scene<n>(rng), "slab, wall or box");
  return scene_input<n>(gen::simplex_scene<n>(rng), "spanned by points of A and B");
}

}  // namespace nvis::fuzz
