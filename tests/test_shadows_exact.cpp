// The exact method of `nvis shadows` (seed paper, Sect. 5.2.1): on a tiny
// scene its irradiance agrees with high-spp sampled estimates within the
// sampling error, fully lit points get the whole light and fully shadowed
// ones nothing, a light partly below a receiver's plane and a receiver off
// the coordinate planes (hit points only rounded onto it) work, lazy and
// full precomputation agree, and the cache round-trips and rejects damage.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "nvis/kernels/error.hpp"
#include "shadows/exact_method.hpp"
#include "shadows/occluder_index.hpp"
#include "shadows/render.hpp"
#include "shadows/scene/irradiance.hpp"

using namespace nvis::scene;
using nvis::shadows::ExactOptions;
using nvis::shadows::Pcg32;
using nvis::shadows::RayScene;
using nvis::shadows::SurfaceHit;

namespace {

// A floor [-2, 2]^2 at y = 0 under a unit quad light at y = 2 (emitting
// down), a square blocker of half width w at y = 1, a tilted triangle on
// no coordinate plane, and a wall whose plane x = 0.2 cuts the light.
Scene tiny(double w) {
  Scene s;
  s.meshes.push_back({"all", "", {0.5, 0.5, 0.5}, 0, 4});
  s.faces.push_back({{{-2, 0, -2}, {-2, 0, 2}, {2, 0, 2}, {2, 0, -2}}, 0});
  s.faces.push_back({{{-w, 1, -w}, {-w, 1, w}, {w, 1, w}, {w, 1, -w}}, 0});
  s.faces.push_back({{{0.3, 0.1, -1.9}, {0.9, 0.05, -0.2}, {1.7, 0.35, -1.6}}, 0});
  s.faces.push_back({{{0.2, 0, 1}, {0.2, 0, 2}, {0.2, 1.5, 2}, {0.2, 1.5, 1}}, 0});
  s.lights.push_back({{{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}, {-0.5, 2, 0.5}}, {10, 10, 10}, false});
  s.camera.width = 8;
  s.camera.height = 6;
  return s;
}

// A point of face f (barycentric in its first three vertices, rounded, so
// off the coordinate planes it is on the face's plane only up to rounding)
// with the unit normal facing `towards`.
SurfaceHit on_face(const Scene& s, int f, double u, double v, const Vec3& towards) {
  const Polygon& p = s.faces[std::size_t(f)].vertices;
  const Vec3 x = p[0] + u * (p[1] - p[0]) + v * (p[2] - p[0]);
  Vec3 n = normalize(newell_normal(p));
  if (dot(n, towards) < 0) n = -1.0 * n;
  return {f, x, n};
}

nvis::shadows::ExactMethod method(const Scene& s, const std::string& precompute,
                                  const std::string& cache = "") {
  ExactOptions o;
  o.precompute = precompute;
  o.cache = cache;
  o.threads = 2;
  return nvis::shadows::make_exact_method(s, o);
}

double exact_e(const Scene& s, const nvis::shadows::ExactMethod& m, const SurfaceHit& h) {
  return nvis::shadows::exact_irradiance(s, h, 0, *m.visibility)[0];
}

// exact agrees with 16384 stratified shadow rays within 5 standard errors
// (of the unstratified estimate, an upper bound) plus the lifted origin's bias.
void agrees_with_sampling(const Scene& s, const nvis::shadows::ExactMethod& m, const SurfaceHit& h) {
  const RayScene rays(s);
  Pcg32 rng(11, std::uint64_t(h.face));
  const int spp = 16384;
  const double sampled = nvis::shadows::sampled_irradiance(s, rays, h, 0, spp, rng)[0];
  const double full = irradiance(h.x, h.n, s.lights[0].vertices, 10.0);
  const double exact = exact_e(s, m, h);
  INFO("face " << h.face << ": exact " << exact << ", sampled " << sampled << ", unoccluded " << full);
  CHECK(std::abs(exact - sampled) <= 5 * full / std::sqrt(double(spp)) + 1e-3 * full);
}

}  // namespace

TEST_CASE("occluder index: exactly the faces whose boxes meet the query box") {
  Scene s;
  for (int i = 0; i < 100; ++i)
    s.faces.push_back({{{double(i), 0, 0}, {i + 0.5, 0, 0}, {double(i), 1, 0}}, 0});
  const nvis::shadows::OccluderIndex index(s.faces);
  std::vector<std::uint32_t> got;
  index.query({{9.5, -1, -1}, {12, 0.5, 1}}, got);
  CHECK(got == std::vector<std::uint32_t>{9, 10, 11, 12});
}

TEST_CASE("exact: fully lit points see the whole light, fully shadowed ones nothing") {
  const Scene s = tiny(1.5);
  const auto m = method(s, "visible");
  CHECK(exact_e(s, m, {0, {0, 0, 0}, {0, 1, 0}}) == 0.0);
  const Scene small = tiny(0.4);
  const auto ms = method(small, "visible");
  const SurfaceHit lit{0, {1.8, 0, 1.8}, {0, 1, 0}};
  CHECK(exact_e(small, ms, lit) ==
        Approx(irradiance(lit.x, lit.n, s.lights[0].vertices, 10.0)).epsilon(1e-12));
  CHECK(m.counter->counts().built < m.counter->counts().pairs);  // lazy: only what was queried
}

TEST_CASE("exact: a point with the whole light below its horizon gets 0 and builds no tree") {
  const Scene s = tiny(0.4);
  const auto m = method(s, "visible");
  // The floor seen from below: Lambert's closed form gives the light 0 too.
  const SurfaceHit under{0, {0.6, 0, 0.1}, {0, -1, 0}};
  CHECK(irradiance(under.x, under.n, s.lights[0].vertices, 10.0) == 0.0);
  CHECK(exact_e(s, m, under) == 0.0);
  CHECK(m.counter->counts().built == 0);
  // A light with two corners above the horizon and two below still counts.
  const SurfaceHit tilted{0, {1.9, 0, 0}, normalize(Vec3{-1, -1, 0})};
  CHECK(dot(tilted.n, s.lights[0].vertices[0] - tilted.x) > 0);
  CHECK(dot(tilted.n, s.lights[0].vertices[1] - tilted.x) < 0);
  CHECK(s.lights[0].reaches(tilted.x, tilted.n));
  CHECK(exact_e(s, m, tilted) > 0);
  CHECK(m.counter->counts().built == 1);
}

TEST_CASE(
    "exact irradiance agrees with high-spp sampling: penumbrae, a tilted receiver, a light cut by a wall") {
  const Scene s = tiny(0.4);
  const auto m = method(s, "visible");
  agrees_with_sampling(s, m, {0, {0.6, 0, 0.1}, {0, 1, 0}});
  agrees_with_sampling(s, m, {0, {-0.35, 0, 0.55}, {0, 1, 0}});
  agrees_with_sampling(s, m, on_face(s, 2, 0.3, 0.3, {0, 1, 0}));
  agrees_with_sampling(s, m, on_face(s, 2, 0.05, 0.1, {0, 1, 0}));
  agrees_with_sampling(s, m, on_face(s, 3, 0.4, 0.5, {-1, 0, 0}));
  const double e = exact_e(s, m, {0, {0.6, 0, 0.1}, {0, 1, 0}});
  CHECK(e > 0);
  CHECK(e < irradiance({0.6, 0, 0.1}, {0, 1, 0}, s.lights[0].vertices, 10.0));
}

TEST_CASE("exact: precompute all equals lazy; the cache round-trips, a damaged one is an error") {
  const Scene s = tiny(0.4);
  const auto dir = std::filesystem::temp_directory_path() / ("nvis-exact-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cache = (dir / "vis.nvis").string();
  const auto all = method(s, "all", cache);
  CHECK(!all.from_cache);
  CHECK(all.bsp_inner_nodes > 0);
  const auto again = method(s, "all", cache);
  CHECK(again.from_cache);
  CHECK(again.bsp_inner_nodes == all.bsp_inner_nodes);
  const auto lazy = method(s, "visible");
  for (const SurfaceHit& h : {SurfaceHit{0, {0.6, 0, 0.1}, {0, 1, 0}}, on_face(s, 2, 0.3, 0.3, {0, 1, 0})}) {
    // The same trees; output vertices are rounded from filtered values, whose
    // last bits may depend on how a hyperplane was recomputed.
    CHECK(exact_e(s, again, h) == Approx(exact_e(s, all, h)).epsilon(1e-12));
    CHECK(exact_e(s, lazy, h) == Approx(exact_e(s, all, h)).epsilon(1e-12));
  }
  {
    std::fstream f(cache, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x5a');
  }
  try {
    method(s, "all", cache);
    FAIL("a damaged cache was read");
  } catch (const nvis::Error& e) {
    CHECK(std::string(e.rule()) == "shadows.cache_damaged");
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("exact: trees grown from a frame's points give the whole trees' irradiance at its pixels") {
  Scene s = tiny(0.4);
  s.camera.eye = {3, 3, 3};
  s.camera.target = {0, 0, 0};
  s.camera.width = 32;
  s.camera.height = 24;
  const RayScene rays(s);
  nvis::shadows::RenderOptions ro;
  ro.threads = 1;
  ro.progress = false;
  const auto frame = nvis::shadows::trace_primary(s, rays, ro);
  ExactOptions o;
  o.precompute = "visible";
  o.threads = 2;
  o.frame = &frame;
  const auto grown = nvis::shadows::make_exact_method(s, o);
  const auto all = method(s, "all");
  std::size_t checked = 0;
  const double whole = projected_solid_angle({0, 0, 0}, {0, 1, 0}, s.lights[0].vertices);
  for (std::size_t i = 0; i < frame.hits.size(); ++i) {
    const SurfaceHit& h = frame.hits[i];
    if (h.face < 0 || frame.light[i] >= 0 || !s.lights[0].emits_towards(h.x)) continue;
    ++checked;
    INFO("pixel " << i);
    const double phi = grown.visibility->visible_solid_angle(0, std::size_t(h.face), h.x, h.n);
    std::vector<Polygon> parts;
    grown.visibility->visible_parts(0, std::size_t(h.face), h.x, parts);
    double sum = 0;
    for (const auto& p : parts) sum += projected_solid_angle(h.x, h.n, p);
    CHECK(std::abs(phi - sum) <= 1e-12 * whole);
    CHECK(std::abs(phi - all.visibility->visible_solid_angle(0, std::size_t(h.face), h.x, h.n)) <=
          1e-12 * whole);
  }
  CHECK(checked > 300);
  CHECK(grown.counter->counts().inner_nodes <= all.counter->counts().inner_nodes);
}
