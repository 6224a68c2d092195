// Serialization of a built visibility structure: a
// round trip keeps the tree and the answers; a damaged, truncated, foreign,
// other-version or other-dimension file is a clear error.
#include <catch2/catch.hpp>
#include <cstdio>

#include "nvis/instances.hpp"
#include "nvis/kernels/kernels.hpp"
#include "nvis/testing/error_rule.hpp"
#include "nvis/testing/visibility_scenes.hpp"
#include "nvis/visibility/region/region.hpp"
#include "nvis/visibility/tree/serialize.hpp"
#include "nvis/visibility/visibility.hpp"

using namespace nvis;
using vis_test::Pts;

namespace {

VisibilityStructure<Filtered, 3> scene() {
  const Pts<3> A = vis_test::slab_face<3>(0, 1, 0), B = vis_test::slab_face<3>(0.25, 1.5, 1);
  const std::vector<Pts<3>> occ = {vis_test::slab_face<3>(0.2, 0.6, 0.4),
                                   vis_test::slab_face<3>(0.5, 0.9, 0.6),
                                   {{0.5, -1, 0.2}, {0.5, 2, 0.2}, {0.5, 2, 0.8}, {0.5, -1, 0.8}}};
  return build_visibility<Filtered, 3>(A, B, occ);
}

using nvis_test::rule_of;

// Re-seal a modified file with a valid checksum.
std::string resealed(std::string data) {
  const std::uint64_t sum = bytes::fnv1a(data.data(), data.size() - 8);
  for (int i = 0; i < 8; ++i)
    data[data.size() - 8 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xff);
  return data;
}

}  // namespace

TEST_CASE("round trip keeps the tree, the planes and the answers") {
  const auto s = scene();
  const std::string data = serialize_visibility(s);
  const auto t = deserialize_visibility<Exact, 3>(data);
  REQUIRE(t.nodes.size() == s.nodes.size());
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    CHECK(t.nodes[i].plane == s.nodes[i].plane);
    CHECK(t.nodes[i].label == s.nodes[i].label);
  }
  REQUIRE(t.planes.size() == s.planes.size());
  for (std::size_t i = 0; i < s.planes.size(); ++i) CHECK(t.planes[i] == Filtered::exact(s.planes[i]));
  const auto a = visibility(s), b = visibility(t);
  CHECK(a.visibility == b.visibility);
  CHECK(a.visible.has_value() == b.visible.has_value());
  if (a.visible && b.visible) CHECK(a.visible->a == b.visible->a);
  for (const Point<3> p : {Point<3>{0.5, 0.5, 1}, Point<3>{1.2, 0.3, 1}})
    CHECK(visible_region(s, p, true).regions == visible_region(t, p, true).regions);
  // Without cells, from-point queries still work (canonical rounding: the
  // built planes may hold their exact values already, the loaded ones not,
  // so only values rounded from exact ones are comparable bit for bit).
  const auto u = deserialize_visibility<Filtered, 3>(data, false);
  CHECK(visible_region(u, Point<3>{0.5, 0.5, 1}, true).fraction ==
        visible_region(s, Point<3>{0.5, 0.5, 1}, true).fraction);
}

TEST_CASE("files on disk") {
  const auto s = scene();
  const std::string path = "test_serialization.nvisvis";
  save_visibility(path, s);
  CHECK(load_visibility<Filtered, 3>(path).nodes.size() == s.nodes.size());
  std::remove(path.c_str());
  CHECK(rule_of([&] { load_visibility<Filtered, 3>(path); }) == "serialization.io");
}

TEST_CASE("damaged, truncated, foreign and mismatched files are errors") {
  const std::string data = serialize_visibility(scene());
  for (std::size_t at :
       {std::size_t{12}, std::size_t{40}, data.size() / 2, data.size() - 9, data.size() - 1}) {
    std::string bad = data;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    INFO("byte " << at);
    CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>(bad); }) == "serialization.damaged");
  }
  for (std::size_t len : {std::size_t{10}, std::size_t{30}, data.size() - 1})
    CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>(data.substr(0, len)); }) ==
          "serialization.damaged");
  CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>("{\"not\": \"a structure\"}"); }) ==
        "serialization.foreign");
  CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>(""); }) == "serialization.foreign");
  CHECK(rule_of([&] { deserialize_visibility<Filtered, 4>(data); }) == "serialization.dimension");
  CHECK(rule_of([&] { deserialize_visibility<Double, 3>(data); }) == "serialization.kernel");
  // Version 3 added the `nearest_a` build option and pending leaves; a
  // version-2 file (or any other) is refused by name, not misread.
  CHECK(visibility_format_version == 3);
  CHECK(static_cast<unsigned char>(data[8]) == 3);
  std::string v2 = data;
  v2[8] = 2;
  CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>(resealed(v2)); }) == "serialization.version");
  // A consistent checksum over inconsistent contents: the last node's label
  // (before the culling counts, the pending count and the checksum).
  std::string bad_label = data;
  bad_label[bad_label.size() - 8 - 4 - 16 - 1] = 7;
  CHECK(rule_of([&] { deserialize_visibility<Filtered, 3>(resealed(bad_label)); }) ==
        "serialization.damaged");
}
