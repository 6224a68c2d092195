#pragma once
// The `nvis shadows` job without its command line: load a scene, trace the
// primary rays once, render with each requested method, compare with a
// reference image, write images and results.json into the output folder.
#include <cstdint>
#include <string>
#include <vector>

namespace nvis::shadows {

struct ShadowsOptions {
  std::string scene_file;
  std::string out = "out";
  std::string method = "sampled";  // exact | sampled | both
  std::vector<int> spp{256};       // one sampled image per entry
  int reference_spp = 4096;        // 0: no reference image, no RMSE
  int threads = 0;                 // 0: all cores
  std::string kernel = "filtered";
  std::string precompute = "visible";
  std::string cache;  // default: <out>/visibility-<hash>.nvis
  std::uint64_t seed = 1;
  double diff_gain = 32;
};

// One rendered image and what it cost.
struct ImageResult {
  std::string name, file;
  int spp = 0;                 // 0 for the exact method
  double seconds = 0;          // wall clock: primary rays + shading
  double cpu_seconds = 0;      // CPU time of all threads, the same work
  double rmse = -1, psnr = 0;  // against the reference; -1 without one
};

// Returns the process exit status; throws nvis::Error on bad input.
int run_shadows(const ShadowsOptions& options);

}  // namespace nvis::shadows
