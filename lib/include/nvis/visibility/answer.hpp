#pragma once
// The answer of a `visible` query (PROTOCOL.md): none, partial or full, in
// the measure sense, with a witness segment of each label it holds.
#include <cstddef>
#include <optional>
#include <string_view>

#include "nvis/geometry/segment.hpp"

namespace nvis {

enum class Visibility { None, Partial, Full };

constexpr std::string_view to_string(Visibility v) {
  switch (v) {
    case Visibility::None:
      return "none";
    case Visibility::Partial:
      return "partial";
    case Visibility::Full:
      return "full";
  }
  return "?";
}

template <std::size_t n>
struct VisibilityAnswer {
  Visibility visibility = Visibility::Full;
  std::optional<Segment<n>> visible, occluded;
};

}  // namespace nvis
