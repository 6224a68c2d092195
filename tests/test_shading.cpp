// Direct illumination: Lambert's polygon formula against closed forms and
// numerical integration (lights partly below the receiver's horizon
// included), the stratified sampler converging to it, shadows, and the
// image files and metrics.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "nvis/kernels/error.hpp"
#include "nvis/testing/error_rule.hpp"
#include "shadows/image.hpp"
#include "shadows/render.hpp"
#include "shadows/scene/irradiance.hpp"
#include "shadows/scene/light_visibility.hpp"

using namespace nvis::scene;
using nvis::shadows::Image;
using nvis::shadows::Pcg32;
using nvis::shadows::RayScene;
using nvis::shadows::SurfaceHit;

namespace {

constexpr double pi = std::numbers::pi;

// E / L = integral over the polygon of max(0, cos_x) cos_y / r^2 dA, by the
// centroid rule on an m x m subdivision of each fan triangle.
double integrate(const Vec3& x, const Vec3& n, const Polygon& p, int m) {
  const Vec3 ln = normalize(newell_normal(p));
  double sum = 0;
  for (std::size_t t = 1; t + 1 < p.size(); ++t) {
    const Vec3 a = p[0], e1 = (1.0 / m) * (p[t] - a), e2 = (1.0 / m) * (p[t + 1] - a);
    const double cell = 0.5 * norm(cross(e1, e2));
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        // The upright sub-triangle at (i, j), and the inverted one beside it.
        for (int flip = 0; flip < 2 && (flip == 0 || i + j + 1 < m); ++flip) {
          const double u = flip ? i + 2.0 / 3 : i + 1.0 / 3, v = flip ? j + 2.0 / 3 : j + 1.0 / 3;
          const Vec3 y = a + u * e1 + v * e2, d = y - x;
          const double r2 = dot(d, d), cx = dot(n, d);
          if (cx > 0) sum += cell * cx * std::abs(dot(ln, d)) / (r2 * r2);
        }
      }
  }
  return sum;
}

Polygon regular(int k, const Vec3& centre, const Vec3& u, const Vec3& v, double r) {
  Polygon p;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * pi * i / k;
    p.push_back(centre + (r * std::cos(a)) * u + (r * std::sin(a)) * v);
  }
  return p;
}

// A floor [-2, 2]^2 at y = 0 under a unit quad light at y = 2, and maybe a
// blocker at y = 1 above the floor's centre.
Scene tiny(double blocker_half_width) {
  Scene s;
  s.meshes.push_back({"floor", "", {0.5, 0.5, 0.5}, 0, 1});
  s.faces.push_back({{{-2, 0, -2}, {-2, 0, 2}, {2, 0, 2}, {2, 0, -2}}, 0});
  if (blocker_half_width > 0) {
    const double w = blocker_half_width;
    s.faces.push_back({{{-w, 1, -w}, {-w, 1, w}, {w, 1, w}, {w, 1, -w}}, 0});
  }
  s.lights.push_back({{{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}, {-0.5, 2, 0.5}}, {10, 10, 10}, false});
  s.camera.eye = {0, 6, 4};
  s.camera.target = {0, 0, 0};
  s.camera.width = 80;
  s.camera.height = 60;
  return s;
}

SurfaceHit floor_point(double x, double z) {
  return {0, {x, 0, z}, {0, 1, 0}};
}

}  // namespace

TEST_CASE("Lambert's formula equals the closed form for a rectangle above a corner") {
  // Differential area to a parallel rectangle a x b at height c over one
  // corner: F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + (A <-> B)].
  for (const auto& [a, b, c] : {std::array{1.0, 1.0, 1.0}, {2.0, 0.5, 1.5}, {10.0, 3.0, 0.1}}) {
    const double A = a / c, B = b / c;
    const double F = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                      B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                     (2 * pi);
    const Polygon rect{{0, c, 0}, {a, c, 0}, {a, c, b}, {0, c, b}};
    CHECK(irradiance({0, 0, 0}, {0, 1, 0}, rect, 2.0) == Approx(2.0 * pi * F).epsilon(1e-12));
  }
}

TEST_CASE("Lambert's formula: either winding, additive over pieces, zero below the horizon") {
  const Polygon quad{{-1, 2, -1}, {1, 2, -1}, {1, 2.5, 1}, {-1, 2.5, 1}};
  const Vec3 x{0.3, 0, 0.2}, n = normalize(Vec3{0.1, 1, 0.2});
  const double whole = projected_solid_angle(x, n, quad);
  CHECK(projected_solid_angle(x, n, Polygon(quad.rbegin(), quad.rend())) == Approx(whole).epsilon(1e-13));
  const double halves = projected_solid_angle(x, n, {quad[0], quad[1], quad[2]}) +
                        projected_solid_angle(x, n, {quad[0], quad[2], quad[3]});
  CHECK(halves == Approx(whole).epsilon(1e-13));
  CHECK(projected_solid_angle(x, -n, quad) == 0.0);
  // A huge light filling the upper hemisphere: Phi -> pi.
  CHECK(projected_solid_angle({0, 0, 0}, {0, 1, 0}, regular(64, {0, 1e-3, 0}, {1, 0, 0}, {0, 0, 1}, 1e3)) ==
        Approx(pi).epsilon(1e-5));
}

TEST_CASE("Lambert's formula against numerical integration, lights crossing the horizon included") {
  rc::prop("analytic = quadrature", [] {
    const int k = *rc::gen::inRange(3, 9);
    const auto coord = [] { return *rc::gen::inRange(-1000, 1001) / 1000.0; };
    const Vec3 centre{coord() * 2, 0.5 + coord(), coord() * 2};
    Vec3 u = normalize(Vec3{1, coord(), coord()});
    const Vec3 v = normalize(cross(u, Vec3{coord(), 1, coord()}));
    u = cross(v, u);
    const double radius = 0.3 + 0.3 * std::abs(coord());
    // Keep x away from the light, where the quadrature would need more cells.
    RC_PRE(norm(centre) > 2 * radius + 0.2);
    const Polygon light = regular(k, centre, u, v, radius);
    const Vec3 n = normalize(Vec3{coord(), 1.0, coord()});
    const Vec3 x{0, 0, 0};
    const bool crosses = [&] {
      bool above = false, below = false;
      for (const auto& p : light) (dot(n, p - x) > 0 ? above : below) = true;
      return above && below;
    }();
    RC_CLASSIFY(crosses, "crosses the horizon");
    const double exact = projected_solid_angle(x, n, light);
    const double numeric = integrate(x, n, light, 120);
    RC_ASSERT(std::abs(exact - numeric) <= 2e-3 * std::abs(exact) + 1e-6);
  });
}

TEST_CASE("a light partly below the receiver's plane: clip, formula and quadrature agree") {
  // A vertical square light standing on the receiver's plane, half below it.
  const Polygon light{{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}};
  const Vec3 x{0, 0, 0}, n{0, 1, 0};
  const Polygon upper = clip_to_upper_halfspace(light, x, n);
  REQUIRE(upper.size() == 4);
  for (const auto& p : upper) CHECK(p[1] >= 0);
  const double exact = projected_solid_angle(x, n, light);
  CHECK(exact == Approx(projected_solid_angle_unclipped(
                     x, n, {{-0.5, 0, 1}, {0.5, 0, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}})));
  CHECK(exact == Approx(integrate(x, n, light, 400)).epsilon(1e-3));
}

TEST_CASE("stratified sampling converges to the analytic irradiance of an unoccluded light") {
  const Scene s = tiny(0);
  const RayScene rays(s);
  const Unoccluded all(s);
  double err16 = 0, err4096 = 0;
  int points = 0;
  for (double xz : {0.0, 0.4, 0.9, 1.7}) {
    const SurfaceHit h = floor_point(xz, -0.6 * xz);
    const double exact = nvis::shadows::exact_irradiance(s, h, 0, all)[0];
    Pcg32 rng(7, std::uint64_t(points));
    const double e16 = nvis::shadows::sampled_irradiance(s, rays, h, 0, 16, rng)[0];
    const double e4096 = nvis::shadows::sampled_irradiance(s, rays, h, 0, 4096, rng)[0];
    INFO("point " << xz << ": exact " << exact << ", 16 spp " << e16 << ", 4096 spp " << e4096);
    CHECK(e4096 == Approx(exact).epsilon(2e-3));
    err16 += std::abs(e16 - exact) / exact;
    err4096 += std::abs(e4096 - exact) / exact;
    ++points;
  }
  CHECK(err4096 < err16);
}

TEST_CASE("shadows: fully shadowed receivers get nothing, penumbrae something in between") {
  const Scene s = tiny(1.5);  // the blocker covers the whole shaft from the floor's centre
  const RayScene rays(s);
  Pcg32 rng(3, 0);
  CHECK(nvis::shadows::sampled_irradiance(s, rays, floor_point(0, 0), 0, 256, rng)[0] == 0.0);
  const Scene p = tiny(0.4);
  const RayScene prays(p);
  const Unoccluded all(p);
  const SurfaceHit h = floor_point(0.6, 0);  // in the penumbra of the small blocker
  const double lit = nvis::shadows::exact_irradiance(p, h, 0, all)[0];
  const double seen = nvis::shadows::sampled_irradiance(p, prays, h, 0, 1024, rng)[0];
  CHECK(seen > 0.05 * lit);
  CHECK(seen < 0.95 * lit);
  // A light behind a receiver's back (one-sided emitter) gives nothing.
  Scene flipped = tiny(0);
  std::reverse(flipped.lights[0].vertices.begin(), flipped.lights[0].vertices.end());
  CHECK(nvis::shadows::exact_irradiance(flipped, floor_point(0, 0), 0, Unoccluded(flipped))[0] == 0.0);
}

TEST_CASE("sampled images converge to the exact image of an unoccluded scene") {
  const Scene s = tiny(0);
  const RayScene rays(s);
  nvis::shadows::RenderOptions o;
  o.progress = false;
  o.threads = 2;
  const auto frame = nvis::shadows::trace_primary(s, rays, o);
  const Image exact = nvis::shadows::shade_exact(s, frame, Unoccluded(s), o);
  const double e16 = nvis::shadows::rmse(nvis::shadows::shade_sampled(s, rays, frame, 16, o), exact);
  const double e1024 = nvis::shadows::rmse(nvis::shadows::shade_sampled(s, rays, frame, 1024, o), exact);
  INFO("RMSE 16 spp " << e16 << ", 1024 spp " << e1024);
  CHECK(e1024 < e16 / 4);
  CHECK(e1024 < 2e-3);
  // The same seed gives the same image whatever the thread count.
  o.threads = 1;
  const Image one = nvis::shadows::shade_sampled(s, rays, frame, 16, o);
  o.threads = 2;
  CHECK(nvis::shadows::rmse(one, nvis::shadows::shade_sampled(s, rays, frame, 16, o)) == 0.0);
}

TEST_CASE("images: PNG and PFM round trips, RMSE and PSNR") {
  Image a(7, 5);
  Pcg32 rng(11, 0);
  for (auto& p : a.pixels)
    for (auto& c : p) c = float(rng.uniform());
  const auto dir = std::filesystem::temp_directory_path() / ("nvis_test_shading_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  nvis::shadows::write_png((dir / "a.png").string(), a, 1.0);
  const Image b = nvis::shadows::read_png((dir / "a.png").string());
  REQUIRE(b.width == 7);
  REQUIRE(b.height == 5);
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(nvis::shadows::srgb_encode(a.pixels[i][c]) -
                     nvis::shadows::srgb_encode(b.pixels[i][c])) <= 0.5 / 255 + 1e-9);
  nvis::shadows::write_pfm((dir / "a.pfm").string(), a);
  CHECK(nvis::shadows::rmse(nvis::shadows::read_pfm((dir / "a.pfm").string()), a) == 0.0);
  // A PNG is not a PFM image: refused by the rule that says so.
  CHECK(nvis_test::rule_of([&] { nvis::shadows::read_pfm((dir / "a.png").string()); }) == "image.read");
  std::filesystem::remove_all(dir);
  Image c = a;
  for (auto& p : c.pixels)
    for (auto& x : p) x += 0.125f;
  CHECK(nvis::shadows::rmse(a, c) == Approx(0.125).epsilon(1e-6));
  CHECK(nvis::shadows::psnr(a, c) == Approx(-20 * std::log10(0.125)).epsilon(1e-6));
  CHECK(std::isinf(nvis::shadows::psnr(a, a)));
}
