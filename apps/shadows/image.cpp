#include "shadows/image.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "nvis/kernels/error.hpp"

namespace nvis::shadows {

namespace {

void check_same_size(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("image.size", "images of different sizes: " + std::to_string(a.width) + "x" +
                                  std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                  std::to_string(b.height));
}

double luminance(const Rgb& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

// Writes with `write(temporary)` then renames over `file`.
template <class Write>
void write_atomically(const std::string& file, Write write) {
  const std::string tmp = file + ".part";
  std::error_code ignored;
  if (!write(tmp)) {
    std::filesystem::remove(tmp, ignored);
    throw Error("image.write", file + ": cannot write the image");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw Error("image.write", file + ": cannot replace the image (" + ec.message() + ")");
  }
}

}  // namespace

double rmse(const Image& a, const Image& b, double exposure) {
  check_same_size(a, b);
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = exposure * (double(a.pixels[i][c]) - double(b.pixels[i][c]));
      sum += d * d;
    }
  return std::sqrt(sum / (3.0 * double(std::max<std::size_t>(1, a.pixels.size()))));
}

double psnr(const Image& a, const Image& b, double exposure) {
  const double e = rmse(a, b, exposure);
  return e == 0 ? std::numeric_limits<double>::infinity() : -20.0 * std::log10(e);
}

Image difference(const Image& a, const Image& b, double exposure, double gain) {
  check_same_size(a, b);
  Image d(a.width, a.height);
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const double v = exposure * gain * (luminance(a.pixels[i]) - luminance(b.pixels[i]));
    d.pixels[i] = v >= 0 ? Rgb{float(v), 0, 0} : Rgb{0, 0, float(-v)};
  }
  return d;
}

double srgb_encode(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
}

double srgb_decode(double y) {
  return y <= 0.04045 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
}

std::vector<unsigned char> to_srgb8(const Image& image, double exposure) {
  std::vector<unsigned char> out(image.pixels.size() * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      out[3 * i + std::size_t(c)] =
          static_cast<unsigned char>(std::lround(255.0 * srgb_encode(exposure * image.pixels[i][c])));
  return out;
}

void write_png(const std::string& file, const Image& image, double exposure) {
  const auto bytes = to_srgb8(image, exposure);
  write_atomically(file, [&](const std::string& tmp) {
    return stbi_write_png(tmp.c_str(), image.width, image.height, 3, bytes.data(), image.width * 3) != 0;
  });
}

Image read_png(const std::string& file) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &channels, 3);
  if (!data) throw Error("image.read", file + ": not a readable PNG (" + stbi_failure_reason() + ")");
  Image image(w, h);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) image.pixels[i][c] = float(srgb_decode(data[3 * i + std::size_t(c)] / 255.0));
  stbi_image_free(data);
  return image;
}

// PFM: "PF\n<w> <h>\n-1\n" then little-endian floats, bottom row first.
void write_pfm(const std::string& file, const Image& image) {
  write_atomically(file, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << "PF\n" << image.width << " " << image.height << "\n-1\n";
    for (int y = image.height - 1; y >= 0; --y)
      out.write(reinterpret_cast<const char*>(&image.at(0, y)), std::streamsize(sizeof(Rgb)) * image.width);
    return bool(out.flush());
  });
}

Image read_pfm(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  in >> magic >> w >> h >> scale;
  in.get();
  if (!in || magic != "PF" || w <= 0 || h <= 0 || scale >= 0 || w > 65536 || h > 65536)
    throw Error("image.read", file + ": not a little-endian RGB PFM image");
  Image image(w, h);
  for (int y = h - 1; y >= 0; --y)
    in.read(reinterpret_cast<char*>(&image.at(0, y)), std::streamsize(sizeof(Rgb)) * w);
  if (!in) throw Error("image.read", file + ": the PFM image is truncated");
  return image;
}

}  // namespace nvis::shadows
