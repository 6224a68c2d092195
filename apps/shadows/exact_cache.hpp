#pragma once
// The exact method's cache file: every (light, receiver) pair of a scene,
// each pair's structure in the visibility layer's own format
// (visibility/tree/serialize.hpp, checksummed). Layout, little-endian:
//   "NVISSHDW" u32 version  u32 length, the builder's id (NVIS_BUILD_ID)
//   u64 scene geometry hash  u8 kernel certified  u32 lights  u32 faces
//   per pair: u8 kind, u64 size   the structures
//   u64 FNV-1a checksum of everything before it
// It is written to a temporary file and renamed, so an interrupted run
// leaves the old file or none, never a truncated one.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nvis::shadows {

// What a pair holds: no light reaches the receiver, the whole light does
// (no candidate occluder), or a structure decides.
enum class PairKind : std::uint8_t { Unlit = 0, Unoccluded = 1, Structure = 2 };

struct CacheEntry {
  PairKind kind = PairKind::Unlit;
  std::string data;  // the structure's serialization, for PairKind::Structure
};

struct CacheKey {
  std::uint64_t hash = 0;  // scene::geometry_hash
  bool certified = true;   // certified kernels share trees (serialize.hpp)
  std::uint32_t lights = 0, faces = 0;
};

void write_cache(const std::string& path, const CacheKey& key, const std::vector<CacheEntry>& entries);

// The entries, or nullopt when the file is of another format version, was
// written by another build of nvis (whose trees may differ), or is for
// another scene or kernel class (stale: rebuilt and overwritten). A file that is not a cache, or a
// damaged one, is an Error (shadows.cache_foreign, shadows.cache_damaged).
std::optional<std::vector<CacheEntry>> read_cache(const std::string& path, const CacheKey& key);

}  // namespace nvis::shadows
