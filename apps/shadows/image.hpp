#pragma once
// Linear RGB images (radiance), their comparison (RMSE, PSNR), difference
// images, and files: tone-mapped sRGB PNG for people, PFM (floats) for
// reuse of a reference image.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace nvis::shadows {

using Rgb = std::array<float, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major, top row first
  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {}
  Rgb& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
  const Rgb& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
};

// Root mean square difference over all pixels and channels of the images
// scaled by `exposure` (the values the tone mapper sees, white = 1).
double rmse(const Image& a, const Image& b, double exposure = 1.0);
// 20 log10(1 / RMSE): peak signal is display white; infinite if equal.
double psnr(const Image& a, const Image& b, double exposure = 1.0);

// Signed difference a - b of luminance, times exposure * gain: red where a
// is brighter, blue where darker, black where equal.
Image difference(const Image& a, const Image& b, double exposure, double gain);

// sRGB encoding of clamp(exposure * value, 0, 1), 8 bits per channel.
std::vector<unsigned char> to_srgb8(const Image& image, double exposure);
double srgb_encode(double linear);
double srgb_decode(double encoded);

// Files are written to a temporary name and renamed, so an interrupted run
// never leaves a truncated image behind. Errors throw nvis::Error.
void write_png(const std::string& file, const Image& image, double exposure);
// Reads an 8-bit PNG back as linear values (inverse sRGB), for tests.
Image read_png(const std::string& file);
void write_pfm(const std::string& file, const Image& image);
Image read_pfm(const std::string& file);

}  // namespace nvis::shadows
