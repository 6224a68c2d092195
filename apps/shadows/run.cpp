#include "shadows/run.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "nvis/kernels/error.hpp"
#include "nvis/visibility/tree/bytes.hpp"
#include "shadows/exact_method.hpp"
#include "shadows/render.hpp"
#include "shadows/scene/hash.hpp"
#include "shadows/scene/load.hpp"

namespace nvis::shadows {

namespace {

namespace fs = std::filesystem;

double cpu_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The process's peak resident memory so far (Linux reports KiB).
double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

// Wall-clock and CPU seconds of f(). The machine may be shared, so both are
// reported: CPU time does not grow when other processes take the cores.
struct Cost {
  double wall = 0, cpu = 0;
};

template <class F>
Cost measure(F f) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu = cpu_now();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu_now() - cpu};
}

template <class F>
double timed(F f) {
  return measure(f).wall;
}

void report_scene(const scene::Scene& s) {
  const auto& st = s.stats;
  std::fprintf(stderr,
               "scene %s: %zu polygons from %zu faces (%zu kept, %zu triangulated into %zu triangles, "
               "%zu degenerate dropped), %zu light(s), %dx%d\n",
               s.source.c_str(), s.faces.size(), st.faces_read, st.kept, st.triangulated, st.triangles,
               st.degenerate, s.lights.size(), s.camera.width, s.camera.height);
  if (st.long_faces > 0)
    std::fprintf(stderr,
                 "scene %s: %zu convex faces of more than %zu vertices split into %zu convex pieces\n",
                 s.source.c_str(), st.long_faces, scene::max_face_vertices, st.long_pieces);
}

struct Context {
  const ShadowsOptions& o;
  const scene::Scene& scene;
  const RayScene& rays;
  const Frame& frame;
  Cost primary;
  std::optional<Image> reference;
  std::vector<ImageResult> results;
  const ExactMethod* exact = nullptr;
};

RenderOptions render_options(const ShadowsOptions& o, std::uint64_t seed) {
  RenderOptions r;
  r.threads = o.threads;
  r.seed = seed;
  return r;
}

// The FNV-1a of a file's bytes, as hex, or "" when it cannot be read.
std::string file_checksum(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  const std::string d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return scene::hex(bytes::fnv1a(d.data(), d.size()));
}

fs::path checksum_file(const fs::path& file) {
  return fs::path(file.string() + ".fnv1a");
}

// A cached reference is used only when its checksum file matches it: a
// damaged or half-copied reference would skew every RMSE without a word.
bool trusted(const fs::path& cached) {
  std::ifstream in(checksum_file(cached));
  std::string sum;
  return fs::exists(cached) && in >> sum && sum == file_checksum(cached);
}

// Renders the reference, or reads it back when this scene, sample count
// and seed were rendered before.
void make_reference(Context& c) {
  const int n = c.o.reference_spp;
  const std::uint64_t seed = c.o.seed ^ 0x9e3779b97f4a7c15ull;
  const fs::path cached = fs::path(c.o.out) / ("reference-" + scene::hex(scene::image_hash(c.scene)) + "-" +
                                               std::to_string(n) + "spp-" + std::to_string(seed) + ".pfm");
  if (trusted(cached)) {
    c.reference = read_pfm(cached.string());
    std::fprintf(stderr, "reference: %s (cached)\n", cached.c_str());
  } else {
    if (fs::exists(cached))
      std::fprintf(stderr, "reference: %s does not match its checksum; rendering it again\n", cached.c_str());
    double t =
        timed([&] { c.reference = shade_sampled(c.scene, c.rays, c.frame, n, render_options(c.o, seed)); });
    write_pfm(cached.string(), *c.reference);
    std::ofstream sum(checksum_file(cached));
    if (!(sum << file_checksum(cached) << "\n") || !sum.flush())
      throw Error("shadows.output_io",
                  checksum_file(cached).string() + ": cannot write the reference's checksum");
    std::fprintf(stderr, "reference: %d spp in %.2f s\n", n, t + c.primary.wall);
  }
  write_png((fs::path(c.o.out) / ("reference_" + std::to_string(n) + "spp.png")).string(), *c.reference,
            c.scene.exposure);
}

void record(Context& c, ImageResult r, const Image& image) {
  r.file = (fs::path(c.o.out) / (r.name + ".png")).string();
  write_png(r.file, image, c.scene.exposure);
  if (c.reference) {
    r.rmse = rmse(image, *c.reference, c.scene.exposure);
    r.psnr = psnr(image, *c.reference, c.scene.exposure);
    const Image d = difference(image, *c.reference, c.scene.exposure, c.o.diff_gain);
    write_png((fs::path(c.o.out) / ("diff_" + r.name + ".png")).string(), d, 1.0);
  }
  c.results.push_back(std::move(r));
}

void render_sampled(Context& c) {
  for (const int spp : c.o.spp) {
    Image image;
    ImageResult r;
    r.name = "sampled_" + std::to_string(spp) + "spp";
    r.spp = spp;
    const Cost cost =
        measure([&] { image = shade_sampled(c.scene, c.rays, c.frame, spp, render_options(c.o, c.o.seed)); });
    r.seconds = c.primary.wall + cost.wall;
    r.cpu_seconds = c.primary.cpu + cost.cpu;
    record(c, std::move(r), image);
  }
}

ExactMethod build_exact(const Context& c) {
  ExactOptions eo;
  eo.kernel = c.o.kernel;
  eo.precompute = c.o.precompute;
  eo.cache = c.o.cache.empty()
                 ? (fs::path(c.o.out) / ("visibility-" + scene::hex(scene::geometry_hash(c.scene)) + ".nvis"))
                       .string()
                 : c.o.cache;
  eo.threads = c.o.threads;
  eo.frame = &c.frame;
  ExactMethod m = make_exact_method(c.scene, eo);
  std::fprintf(stderr, "exact: %zu BSP inner nodes, precomputation %.2f s%s\n", m.bsp_inner_nodes,
               m.precompute_seconds, m.from_cache ? " (from cache)" : "");
  return m;
}

void render_exact(Context& c, const ExactMethod& m) {
  Image image;
  ImageResult r;
  r.name = "exact";
  const Cost cost =
      measure([&] { image = shade_exact(c.scene, c.frame, *m.visibility, render_options(c.o, c.o.seed)); });
  r.seconds = c.primary.wall + cost.wall;
  r.cpu_seconds = c.primary.cpu + cost.cpu;
  record(c, std::move(r), image);
}

// The seed paper's Fig. 3 counts, read after the render: with
// --precompute visible the pairs are built while it runs.
nlohmann::json exact_json(const ExactMethod& m) {
  const ExactCounts k = m.counter->counts();
  std::fprintf(stderr,
               "exact: %zu of %zu pairs built, %zu BSPs, %zu inner nodes, %.2f thread-seconds of building\n",
               k.built, k.pairs, k.structures, k.inner_nodes, k.build_seconds);
  return {{"pairs", k.pairs},
          {"pairs_built", k.built},
          {"structures", k.structures},
          {"bsp_inner_nodes", k.inner_nodes},
          {"build_thread_seconds", k.build_seconds},
          {"precompute_seconds", m.precompute_seconds},
          {"from_cache", m.from_cache}};
}

void write_results(const Context& c) {
  nlohmann::json rows = nlohmann::json::array();
  std::printf("%-22s %6s %9s %9s %12s %9s  %s\n", "image", "spp", "wall [s]", "CPU [s]", "RMSE", "PSNR [dB]",
              "file");
  for (const auto& r : c.results) {
    std::printf("%-22s %6d %9.3f %9.3f %12.6g %9.2f  %s\n", r.name.c_str(), r.spp, r.seconds, r.cpu_seconds,
                r.rmse, r.psnr, r.file.c_str());
    rows.push_back({{"name", r.name},
                    {"spp", r.spp},
                    {"seconds", r.seconds},
                    {"cpu_seconds", r.cpu_seconds},
                    {"file", r.file}});
    if (r.rmse >= 0) rows.back()["rmse"] = r.rmse, rows.back()["psnr"] = r.psnr;
  }
  nlohmann::json doc{{"scene", c.scene.source},
                     {"polygons", c.scene.faces.size()},
                     {"width", c.scene.camera.width},
                     {"height", c.scene.camera.height},
                     {"threads", c.o.threads},
                     {"primary_seconds", c.primary.wall},
                     {"peak_rss_mib", peak_rss_mib()},
                     {"reference_spp", c.reference ? c.o.reference_spp : 0},
                     {"images", rows}};
  if (c.exact) doc["exact"] = exact_json(*c.exact);
  const fs::path file = fs::path(c.o.out) / "results.json";
  std::ofstream f(file);
  if (!(f << doc.dump(2) << "\n") || !f.flush())
    throw Error("shadows.output_io", file.string() + ": cannot write the results");
  std::printf("peak memory %.0f MiB; results: %s\n", peak_rss_mib(), file.c_str());
}

}  // namespace

int run_shadows(const ShadowsOptions& o) {
  const scene::Scene s = scene::load_scene(o.scene_file);
  report_scene(s);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec)
    throw Error("shadows.output_io", o.out + ": cannot create the output folder (" + ec.message() + ")");
  std::optional<RayScene> rays;
  const double build = timed([&] { rays.emplace(s); });
  Frame frame;
  const Cost primary = measure([&] { frame = trace_primary(s, *rays, render_options(o, o.seed)); });
  std::fprintf(stderr, "Embree BVH %.3f s, primary rays %.3f s\n", build, primary.wall);
  Context c{o, s, *rays, frame, primary, std::nullopt, {}, nullptr};
  // The exact method is built first, so that it fails before the long renders.
  std::optional<ExactMethod> exact;
  if (o.method != "sampled") exact = build_exact(c);
  if (o.reference_spp > 0) make_reference(c);
  if (exact) render_exact(c, *exact);
  if (exact) c.exact = &*exact;
  if (o.method != "exact") render_sampled(c);
  write_results(c);
  return 0;
}

}  // namespace nvis::shadows
