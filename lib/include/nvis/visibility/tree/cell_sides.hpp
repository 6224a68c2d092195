#pragma once
// Which sides of a hyperplane a cell's vertices lie strictly on: the
// builder's most frequent question (build.hpp asks it for every visible
// leaf, every occluder and every one of its hyperplanes). Only `positive`
// and `negative` are answered, and the scan stops once both are known. For
// Filtered the interval dot products of all vertices share one rounding-
// mode switch (the switch costs more than the dot product), and only the
// vertices whose interval contains zero are decided by Filtered::sign_dot,
// exactly; the answers are those of sides_of.
#include <cstddef>
#include <type_traits>
#include <vector>

#include "nvis/kernels/filtered.hpp"
#include "nvis/polytope/face_pair.hpp"

namespace nvis {

template <class K, std::size_t D>
Sides strict_sides(const typename K::template Vec<D>& h,
                   const std::vector<typename K::template Vec<D>>& pts) {
  Sides s;
  if constexpr (std::is_same_v<K, Filtered>) {
    thread_local std::vector<std::size_t> unsure;
    unsure.clear();
    {
      RoundingGuard guard;
      const auto& hb = h.best();
      for (std::size_t i = 0; i < pts.size() && !(s.positive && s.negative); ++i) {
        const auto& v = pts[i].best();
        Interval dot = hb[0] * v[0];
        for (std::size_t j = 1; j < D; ++j) dot += hb[j] * v[j];
        const IntervalSign t = interval_sign(dot);
        if (!t.certain) unsure.push_back(i);
        s.positive = s.positive || (t.certain && t.sign == Sign::Positive);
        s.negative = s.negative || (t.certain && t.sign == Sign::Negative);
      }
    }
    for (std::size_t k = 0; k < unsure.size() && !(s.positive && s.negative); ++k) {
      const Sign t = K::sign_dot(h, pts[unsure[k]]);
      s.positive = s.positive || t == Sign::Positive;
      s.negative = s.negative || t == Sign::Negative;
    }
  } else {
    for (std::size_t i = 0; i < pts.size() && !(s.positive && s.negative); ++i) {
      const Sign t = K::sign_dot(h, pts[i]);
      s.positive = s.positive || t == Sign::Positive;
      s.negative = s.negative || t == Sign::Negative;
    }
  }
  return s;
}

}  // namespace nvis
