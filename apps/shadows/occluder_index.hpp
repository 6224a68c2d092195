#pragma once
// A bounding-volume hierarchy over the scene's faces, so the occluders of a
// (light, receiver) pair are found from the shaft's bounding box without
// testing every polygon. Boxes are closed and compared
// exactly: a face whose box touches the query box is returned, and the
// visibility layer's exact culling (blocker.hpp) decides what it blocks.
#include <cstdint>
#include <vector>

#include "shadows/scene/scene.hpp"

namespace nvis::shadows {

struct Box {
  scene::Vec3 lo{}, hi{};
  static Box of(const scene::Polygon& p);
  void extend(const Box& b);
  bool meets(const Box& b) const;
};

class OccluderIndex {
 public:
  explicit OccluderIndex(const std::vector<scene::Face>& faces);
  // Appends the faces whose boxes meet `box`, in increasing order.
  void query(const Box& box, std::vector<std::uint32_t>& out) const;
  std::size_t nodes() const { return nodes_.size(); }

 private:
  struct Node {
    Box box;
    std::uint32_t first = 0, count = 0;  // a leaf's faces: order_[first, first + count)
    std::uint32_t left = 0, right = 0;   // an inner node's children (count == 0)
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);

  std::vector<Box> boxes_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace nvis::shadows
