#include "shadows/occluder_index.hpp"

#include <algorithm>

namespace nvis::shadows {

namespace {

// Few enough faces per leaf that a leaf's box test is worth its descent.
constexpr std::uint32_t kLeafSize = 4;

double centre(const Box& b, int axis) { return b.lo[std::size_t(axis)] + b.hi[std::size_t(axis)]; }

}  // namespace

Box Box::of(const scene::Polygon& p) {
  Box b{p.front(), p.front()};
  for (const auto& v : p)
    for (std::size_t k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], v[k]), b.hi[k] = std::max(b.hi[k], v[k]);
  return b;
}

void Box::extend(const Box& b) {
  for (std::size_t k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b.lo[k]), hi[k] = std::max(hi[k], b.hi[k]);
}

bool Box::meets(const Box& b) const {
  for (std::size_t k = 0; k < 3; ++k)
    if (b.hi[k] < lo[k] || hi[k] < b.lo[k]) return false;
  return true;
}

OccluderIndex::OccluderIndex(const std::vector<scene::Face>& faces) {
  for (std::uint32_t i = 0; i < faces.size(); ++i) {
    boxes_.push_back(Box::of(faces[i].vertices));
    order_.push_back(i);
  }
  if (!faces.empty()) build(0, std::uint32_t(faces.size()));
}

// Median split of the centres along the box's longest axis.
std::uint32_t OccluderIndex::build(std::uint32_t first, std::uint32_t count) {
  const std::uint32_t id = std::uint32_t(nodes_.size());
  nodes_.emplace_back();
  Box box = boxes_[order_[first]];
  for (std::uint32_t i = first; i < first + count; ++i) box.extend(boxes_[order_[i]]);
  nodes_[id].box = box;
  if (count <= kLeafSize) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (box.hi[std::size_t(k)] - box.lo[std::size_t(k)] > box.hi[std::size_t(axis)] - box.lo[std::size_t(axis)]) axis = k;
  const auto begin = order_.begin() + first, mid = begin + count / 2, end = begin + count;
  std::nth_element(begin, mid, end, [&](std::uint32_t a, std::uint32_t b) {
    return centre(boxes_[a], axis) < centre(boxes_[b], axis);
  });
  const std::uint32_t left = build(first, count / 2);
  const std::uint32_t right = build(first + count / 2, count - count / 2);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

void OccluderIndex::query(const Box& box, std::vector<std::uint32_t>& out) const {
  if (nodes_.empty()) return;
  const std::size_t start = out.size();
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!node.box.meets(box)) continue;
    if (node.count == 0) {
      stack.push_back(node.left);
      stack.push_back(node.right);
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
      if (boxes_[order_[i]].meets(box)) out.push_back(order_[i]);
  }
  std::sort(out.begin() + std::ptrdiff_t(start), out.end());
}

}  // namespace nvis::shadows
