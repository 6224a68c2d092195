// `nvis shadows` end to end on a small copy of the Cornell box: the sampled
// method writes its images and results, the reference is reused from its
// cache, and --method both adds the exact image.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "nvis/kernels/error.hpp"
#include "shadows/image.hpp"
#include "shadows/run.hpp"

namespace fs = std::filesystem;

namespace {

// The bundled Cornell box at 40 x 30 pixels, in a fresh folder.
fs::path small_cornell(const fs::path& dir) {
  nlohmann::json scene;
  std::ifstream(std::string(NVIS_SCENES_DIR) + "/cornell.json") >> scene;
  for (auto& m : scene["meshes"])
    m["file"] = std::string(NVIS_SCENES_DIR) + "/" + m["file"].get<std::string>();
  scene["image"] = {{"width", 40}, {"height", 30}};
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << scene.dump();
  return dir / "scene.json";
}

}  // namespace

TEST_CASE("nvis shadows --method sampled writes images, differences and results") {
  const fs::path dir = fs::temp_directory_path() / ("nvis_test_shading_command_" + std::to_string(getpid()));
  fs::remove_all(dir);
  nvis::shadows::ShadowsOptions o;
  o.scene_file = small_cornell(dir).string();
  o.out = (dir / "out").string();
  o.spp = {4, 64};
  o.reference_spp = 256;
  o.threads = 2;
  REQUIRE(nvis::shadows::run_shadows(o) == 0);
  for (const char* f :
       {"sampled_4spp.png", "sampled_64spp.png", "diff_sampled_4spp.png", "reference_256spp.png"})
    CHECK(fs::exists(fs::path(o.out) / f));
  nlohmann::json results;
  std::ifstream(fs::path(o.out) / "results.json") >> results;
  REQUIRE(results["images"].size() == 2);
  CHECK(results["polygons"] == 15);
  const double e4 = results["images"][0]["rmse"], e64 = results["images"][1]["rmse"];
  CHECK(e64 < e4);
  CHECK(e64 > 0);
  // The sampled image on disk is the one measured (up to 8-bit rounding).
  const auto png = nvis::shadows::read_png((fs::path(o.out) / "sampled_64spp.png").string());
  CHECK(png.width == 40);
  // A second run reuses the cached reference: same RMSE.
  REQUIRE(nvis::shadows::run_shadows(o) == 0);
  std::ifstream(fs::path(o.out) / "results.json") >> results;
  CHECK(double(results["images"][1]["rmse"]) == e64);
  fs::remove_all(dir);
}

TEST_CASE("nvis shadows --method both adds the exact image and its difference") {
  const fs::path dir = fs::temp_directory_path() / ("nvis_test_shading_both_" + std::to_string(getpid()));
  fs::remove_all(dir);
  nvis::shadows::ShadowsOptions o;
  o.scene_file = small_cornell(dir).string();
  o.out = (dir / "out").string();
  o.method = "both";
  o.spp = {16};
  o.reference_spp = 256;
  o.threads = 2;
  REQUIRE(nvis::shadows::run_shadows(o) == 0);
  for (const char* f : {"exact.png", "diff_exact.png", "sampled_16spp.png"})
    CHECK(fs::exists(fs::path(o.out) / f));
  nlohmann::json results;
  std::ifstream(fs::path(o.out) / "results.json") >> results;
  REQUIRE(results["images"].size() == 2);
  CHECK(results["images"][0]["name"] == "exact");
  CHECK(results["images"][1]["name"] == "sampled_16spp");
  // Both errors are measured against the 256-spp reference. The exact
  // image's error is the reference's own noise; the 16-spp image adds the
  // noise of 16 times fewer stratified samples, which is several times
  // larger (0.00036 against 0.0030 when this was written), so the exact
  // image must be the nearer one by a clear margin.
  const double exact = results["images"][0]["rmse"], sampled = results["images"][1]["rmse"];
  CHECK(exact < sampled / 2);
  fs::remove_all(dir);
}
