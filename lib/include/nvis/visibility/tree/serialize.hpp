#pragma once
// A built visibility structure on disk, so a precomputation can be stored
// and reused. Version 3 layout, little-endian:
//   "NVISVIS\0"  magic (8 bytes)       u32 version   u32 n
//   u8 certified kernel                u8 x 5 build options (cull, skip_uncut,
//                                      prune, order, nearest_a)
//   faces: A, B, then u32 m occluders; each face u32 k points, k x n f64
//   u32 pieces (must match the pieces the input gives)
//   u32 planes, each (u32 piece, u32 occluder, u32 flat id of blocker.hpp)
//   u32 roots, each u32 node;  u32 nodes, each (u32 plane + 1 or 0,
//   u32 pos, u32 neg, u8 label)   u64 culled_empty, u64 culled_shaft
//   u32 pending leaves of a lazy tree (lazy.hpp), each (u32 node, u32 next
//   blocker); their blockers are admitted again from the input on reading
//   u64 FNV-1a checksum of everything before it
// Hyperplanes are stored by provenance and recomputed from the input points
// on reading, so they are exact on any kernel; a certified kernel reads what
// another certified kernel wrote (their trees are identical). A foreign file
// (bad magic), another version, another dimension, a failed checksum or
// inconsistent contents are errors that say so (rules serialization.*).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "nvis/visibility/tree/build.hpp"
#include "nvis/visibility/tree/bytes.hpp"
#include "nvis/visibility/tree/cells.hpp"

namespace nvis {

inline constexpr char visibility_magic[9] = "NVISVIS";
inline constexpr std::uint32_t visibility_format_version = 3;

namespace detail {

template <std::size_t n>
void write_face(bytes::Writer& w, const std::vector<Point<n>>& pts) {
  w.u32(static_cast<std::uint32_t>(pts.size()));
  for (const auto& p : pts)
    for (double x : p) w.f64(x);
}

template <std::size_t n>
std::vector<Point<n>> read_face(bytes::Reader& r) {
  std::vector<Point<n>> pts(r.count(8 * n));
  for (auto& p : pts)
    for (auto& x : p) x = r.f64();
  return pts;
}

}  // namespace detail

template <class K, std::size_t n>
std::string serialize_visibility(const VisibilityStructure<K, n>& s) {
  bytes::Writer w;
  w.raw(std::string(visibility_magic, 8));
  w.u32(visibility_format_version);
  w.u32(static_cast<std::uint32_t>(n));
  w.u8(K::certified ? 1 : 0);
  w.u8(s.options.cull);
  w.u8(s.options.skip_uncut);
  w.u8(s.options.prune);
  w.u8(s.options.order);
  w.u8(s.options.nearest_a);
  detail::write_face<n>(w, s.a_points);
  detail::write_face<n>(w, s.b_points);
  w.u32(static_cast<std::uint32_t>(s.occluder_points.size()));
  for (const auto& o : s.occluder_points) detail::write_face<n>(w, o);
  w.u32(static_cast<std::uint32_t>(s.shaft.pieces.size()));
  w.u32(static_cast<std::uint32_t>(s.sources.size()));
  for (const auto& src : s.sources) {
    w.u32(src.piece);
    w.u32(src.occluder);
    w.u32(src.flat);
  }
  w.u32(static_cast<std::uint32_t>(s.roots.size()));
  for (auto r : s.roots) w.u32(r);
  w.u32(static_cast<std::uint32_t>(s.nodes.size()));
  for (const auto& node : s.nodes) {
    w.u32(static_cast<std::uint32_t>(node.plane + 1));
    w.u32(node.pos);
    w.u32(node.neg);
    w.u8(static_cast<std::uint8_t>(node.label));
  }
  w.u64(s.stats.culled_empty);
  w.u64(s.stats.culled_shaft);
  std::vector<std::uint32_t> pending;
  for (std::uint32_t id = 0; id < s.nodes.size(); ++id)
    if (s.is_pending(id)) pending.push_back(id);
  w.u32(static_cast<std::uint32_t>(pending.size()));
  for (const std::uint32_t id : pending) {
    w.u32(id);
    w.u32(s.pending[id]);
  }
  const std::uint64_t sum = bytes::fnv1a(w.data().data(), w.data().size());
  w.u64(sum);
  return w.data();
}

namespace detail {

template <class K, std::size_t n>
void read_tree(bytes::Reader& r, VisibilityStructure<K, n>& s) {
  const std::uint32_t planes = r.count(12);
  for (std::uint32_t i = 0; i < planes; ++i) s.sources.push_back({r.u32(), r.u32(), r.u32()});
  const std::uint32_t roots = r.count(4);
  for (std::uint32_t i = 0; i < roots; ++i) s.roots.push_back(r.u32());
  const std::uint32_t nodes = r.count(13);
  for (std::uint32_t i = 0; i < nodes; ++i) {
    BspNode node;
    node.plane = static_cast<std::int32_t>(r.u32()) - 1;
    node.pos = r.u32();
    node.neg = r.u32();
    const std::uint8_t label = r.u8();
    if (label > 2) bytes::Reader::damaged("a leaf label is not one of visible, occluded, empty");
    node.label = static_cast<Label>(label);
    // Children always follow their parent, so the tree has no cycle.
    if (!node.leaf() && (node.plane >= static_cast<std::int32_t>(planes) || node.pos <= i || node.neg <= i ||
                         node.pos >= nodes || node.neg >= nodes))
      bytes::Reader::damaged("node " + std::to_string(i) + " refers to a missing plane or child");
    s.nodes.push_back(node);
  }
  if (roots != s.shaft.pieces.size())
    bytes::Reader::damaged("the number of trees differs from the shaft's pieces");
  for (auto root : s.roots)
    if (root >= nodes) bytes::Reader::damaged("a root is not a node");
  s.stats.culled_empty = r.u64();
  s.stats.culled_shaft = r.u64();
  const std::uint32_t pending = r.count(8);
  if (pending > 0) s.pending.assign(nodes, no_pending);
  for (std::uint32_t i = 0; i < pending; ++i) {
    const std::uint32_t id = r.u32(), next = r.u32();
    if (id >= nodes || !s.nodes[id].leaf() || s.nodes[id].label != Label::Visible || next == no_pending)
      bytes::Reader::damaged("a pending leaf is not a visible leaf");
    s.pending[id] = next;
  }
}

// The blockers of a lazy tree's pieces, admitted again, and each pending
// leaf's next blocker checked against its piece's.
template <class K, std::size_t n>
void readmit_blockers(VisibilityStructure<K, n>& s) {
  if (s.pending.empty()) return;
  BuildStats stats;
  s.blockers = admitted_per_piece<K, n>(s, stats);
  for (std::size_t p = 0; p < s.roots.size(); ++p) {
    for_each_leaf_below(s.nodes, s.roots[p], [&](std::uint32_t id) {
      if (s.is_pending(id) && s.pending[id] >= s.blockers[p].size())
        bytes::Reader::damaged("a pending leaf names a blocker its piece does not have");
    });
  }
}

// Each plane again from the occluder flat it is dual to.
template <class K, std::size_t n>
void recompute_planes(VisibilityStructure<K, n>& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, Blocker<K, n>> blockers;
  for (const auto& src : s.sources) {
    if (src.piece >= s.shaft.pieces.size() || src.occluder >= s.occluders.size())
      bytes::Reader::damaged("a plane names a missing piece or occluder");
    auto key = std::make_pair(src.piece, src.occluder);
    auto it = blockers.find(key);
    if (it == blockers.end()) {
      // An occluder whose O' is empty has no planes (blocker.hpp): a file
      // naming one is not what the builder writes.
      auto b = make_blocker<K, n>(s.shaft, s.shaft.pieces[src.piece], s.occluders[src.occluder], false);
      if (!b) bytes::Reader::damaged("a plane names an occluder that blocks nothing");
      it = blockers.emplace(key, std::move(*b)).first;
    }
    std::size_t k = 0;
    while (k < it->second.ids.size() && it->second.ids[k] != src.flat) ++k;
    if (k == it->second.ids.size()) bytes::Reader::damaged("a plane names a flat its occluder does not have");
    s.planes.push_back(it->second.planes[k]);
  }
}

}  // namespace detail

template <class K, std::size_t n>
VisibilityStructure<K, n> deserialize_visibility(const std::string& data, bool with_cells = true) {
  if (data.size() < 8 || data.compare(0, 8, std::string(visibility_magic, 8)) != 0)
    throw Error("serialization.foreign", "not an nvis visibility file (its first bytes are not \"NVISVIS\")");
  if (data.size() < 24) bytes::Reader::damaged("it ends early");
  bytes::Reader r(data, 8, data.size() - 8);
  const std::uint32_t version = r.u32();
  if (version != visibility_format_version)
    throw Error("serialization.version", "the visibility file has format version " + std::to_string(version) +
                                             "; this nvis reads version " +
                                             std::to_string(visibility_format_version));
  bytes::Reader sum(data, data.size() - 8, data.size());
  if (sum.u64() != bytes::fnv1a(data.data(), data.size() - 8))
    bytes::Reader::damaged("its checksum does not match its contents");
  const std::uint32_t dim = r.u32();
  if (dim != n)
    throw Error("serialization.dimension",
                "the visibility file is for n = " + std::to_string(dim) + ", not n = " + std::to_string(n));
  if ((r.u8() == 1) != K::certified)
    throw Error("serialization.kernel", std::string("the visibility file was built with a ") +
                                            (K::certified ? "non-certified" : "certified") +
                                            " kernel, read with " + K::name);
  VisibilityStructure<K, n> s;
  s.options.cull = r.u8();
  s.options.skip_uncut = r.u8();
  s.options.prune = r.u8();
  s.options.order = r.u8();
  s.options.nearest_a = r.u8();
  s.a_points = detail::read_face<n>(r);
  s.b_points = detail::read_face<n>(r);
  s.occluder_points.resize(r.count(4));
  for (auto& o : s.occluder_points) o = detail::read_face<n>(r);
  s.shaft = make_shaft<K, n>(detail::named_face<K, n>(s.a_points, "face a"),
                             detail::named_face<K, n>(s.b_points, "face b"));
  for (std::size_t i = 0; i < s.occluder_points.size(); ++i)
    s.occluders.push_back(detail::named_face<K, n>(s.occluder_points[i], "occluder " + std::to_string(i)));
  if (r.u32() != s.shaft.pieces.size()) bytes::Reader::damaged("the number of shaft pieces differs");
  detail::read_tree(r, s);
  if (!r.at_end()) bytes::Reader::damaged("it has bytes after its contents");
  detail::recompute_planes(s);
  detail::readmit_blockers(s);
  count_nodes(s);
  if (with_cells) rebuild_cells(s);
  return s;
}

template <class K, std::size_t n>
void save_visibility(const std::string& path, const VisibilityStructure<K, n>& s) {
  const std::string data = serialize_visibility(s);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f.write(data.data(), static_cast<std::streamsize>(data.size())) || !f.flush())
    throw Error("serialization.io", "cannot write the visibility file " + path);
}

template <class K, std::size_t n>
VisibilityStructure<K, n> load_visibility(const std::string& path, bool with_cells = true) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("serialization.io", "cannot open the visibility file " + path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return deserialize_visibility<K, n>(ss.str(), with_cells);
}

}  // namespace nvis
