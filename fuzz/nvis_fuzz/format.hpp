#pragma once
// Inputs printed as hexadecimal floats, so that a failure message is an
// exact, replayable description of the input.
#include <array>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace nvis::fuzz {

inline std::string hex(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

template <std::size_t N>
std::string hex(const std::array<double, N>& p) {
  std::string s = "{";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + hex(p[i]);
  return s + "}";
}

template <std::size_t N>
std::string hex(const std::vector<std::array<double, N>>& pts) {
  std::string s = "{";
  for (std::size_t i = 0; i < pts.size(); ++i) s += (i ? ", " : "") + hex(pts[i]);
  return s + "}";
}

}  // namespace nvis::fuzz
