#pragma once
// Content hashes of a loaded scene (64-bit FNV-1a over the exact bits of
// its doubles), so a precomputation or a reference image can be keyed by
// what it depends on and reused only while that is unchanged.
#include <bit>
#include <cstdint>
#include <string>

#include "nvis/visibility/tree/bytes.hpp"
#include "shadows/scene/scene.hpp"

namespace nvis::scene {

class Hasher {
 public:
  void add(std::uint64_t word) { h_.word(word); }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x == 0 ? 0.0 : x)); }
  void add(const Vec3& v) {
    for (double x : v) add(x);
  }
  void add(const Polygon& p) {
    add(static_cast<std::uint64_t>(p.size()));
    for (const auto& v : p) add(v);
  }
  std::uint64_t value() const { return h_.value(); }

 private:
  bytes::Fnv1a h_;
};

// What view-independent visibility depends on: faces and lights.
inline std::uint64_t geometry_hash(const Scene& s) {
  Hasher h;
  h.add(static_cast<std::uint64_t>(s.faces.size()));
  for (const auto& f : s.faces) h.add(f.vertices);
  h.add(static_cast<std::uint64_t>(s.lights.size()));
  for (const auto& l : s.lights) {
    h.add(l.vertices);
    h.add(static_cast<std::uint64_t>(l.two_sided));
  }
  return h.value();
}

// What an image depends on: geometry, materials, emission, camera.
inline std::uint64_t image_hash(const Scene& s) {
  Hasher h;
  h.add(geometry_hash(s));
  for (const auto& f : s.faces) h.add(static_cast<std::uint64_t>(f.mesh));
  for (const auto& m : s.meshes) h.add(m.albedo);
  for (const auto& l : s.lights) h.add(l.radiance);
  const Camera& c = s.camera;
  for (const auto& v : {c.eye, c.target, c.up}) h.add(v);
  h.add(c.fov);
  h.add(static_cast<std::uint64_t>(c.width) << 32 | static_cast<std::uint64_t>(c.height));
  h.add(s.exposure);
  return h.value();
}

inline std::string hex(std::uint64_t x) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[static_cast<std::size_t>(i)] = digits[x & 15];
  return s;
}

}  // namespace nvis::scene
