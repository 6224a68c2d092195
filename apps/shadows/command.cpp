#include "shadows/command.hpp"

#include <exception>
#include <iostream>
#include <memory>
#include <new>

#include "nvis/kernels/error.hpp"
#include "shadows/run.hpp"

namespace nvis::cli {

void add_shadows_command(CLI::App& app) {
  auto* c = app.add_subcommand(
      "shadows",
      "Render soft shadows of a scene's area lights: exactly (line-space visibility) and/or "
      "by stratified shadow-ray sampling, with a sampled reference image, RMSE and PSNR");
  auto o = std::make_shared<shadows::ShadowsOptions>();
  c->add_option("scene", o->scene_file, "Scene file (JSON; format in docs/shadows.md)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "Output folder for images and results.json")->capture_default_str();
  c->add_option("--method", o->method, "exact, sampled or both")
      ->check(CLI::IsMember({"exact", "sampled", "both"}))
      ->capture_default_str();
  c->add_option(
       "--spp", o->spp,
       "Shadow rays per light per pixel for the sampled image; a list (16,64,256) renders one image each")
      ->delimiter(',')
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  c->add_option("--reference", o->reference_spp,
                "Samples per light per pixel of the reference image (0: none); cached in the output folder")
      ->check(CLI::Range(0, 1 << 20))
      ->capture_default_str();
  c->add_option("--threads", o->threads, "Threads (0: all cores)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  c->add_option("--kernel", o->kernel, "Arithmetic kernel of the exact method: filtered, exact or double")
      ->check(CLI::IsMember({"filtered", "exact", "double"}))
      ->capture_default_str();
  c->add_option("--precompute", o->precompute,
                "Exact method: visible (the pairs and cells the camera's pixels reach) or all (every "
                "light/receiver pair, view-independent, cached in the output folder)")
      ->check(CLI::IsMember({"all", "visible"}))
      ->capture_default_str();
  c->add_option(
      "--cache", o->cache,
      "Exact method's precomputation file (default: in the output folder, keyed by the scene's hash)");
  c->add_option("--seed", o->seed, "Seed of the sampled images (the reference uses another)")
      ->capture_default_str();
  c->add_option("--diff-gain", o->diff_gain, "Amplification of the difference images")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->callback([o] {
    try {
      const int status = shadows::run_shadows(*o);
      if (status != 0) throw CLI::RuntimeError(status);
    } catch (const CLI::Error&) {
      throw;
    } catch (const Error& e) {
      std::cerr << "nvis shadows: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    } catch (const std::bad_alloc&) {
      std::cerr
          << "nvis shadows: out of memory (try a smaller scene, --precompute visible or fewer --threads)\n";
      throw CLI::RuntimeError(1);
    } catch (const std::exception& e) {
      // A file system error (creating the output folder, renaming an
      // image) or any other: a message and a failed exit, not terminate.
      std::cerr << "nvis shadows: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace nvis::cli
