#include "shadows/exact_cache.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "nvis/kernels/error.hpp"
#include "nvis/visibility/tree/bytes.hpp"
#include "shadows/build_id.hpp"

namespace nvis::shadows {

namespace {

constexpr char kMagic[9] = "NVISSHDW";
// 2: structures in visibility format 2; 3: the builder's id after the version.
constexpr std::uint32_t kVersion = 3;
constexpr std::size_t kKey = 8 + 1 + 4 + 4, kPerPair = 1 + 8;

std::string builder_id() {
  return NVIS_BUILD_ID;
}

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw Error("shadows.cache_damaged",
              path + ": the exact method's cache file is damaged (" + what + "); delete it to rebuild");
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error("shadows.cache_io", path + ": cannot open the exact method's cache file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

void write_cache(const std::string& path, const CacheKey& key, const std::vector<CacheEntry>& entries) {
  bytes::Writer w;
  w.raw(std::string(kMagic, 8));
  w.u32(kVersion);
  w.u32(static_cast<std::uint32_t>(builder_id().size()));
  w.raw(builder_id());
  w.u64(key.hash);
  w.u8(key.certified ? 1 : 0);
  w.u32(key.lights);
  w.u32(key.faces);
  for (const auto& e : entries) {
    w.u8(static_cast<std::uint8_t>(e.kind));
    w.u64(e.data.size());
  }
  for (const auto& e : entries) w.raw(e.data);
  w.u64(bytes::fnv1a(w.data().data(), w.data().size()));
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f.write(w.data().data(), std::streamsize(w.data().size())) || !f.flush())
      throw Error("shadows.cache_io", tmp + ": cannot write the exact method's cache file");
  }
  std::filesystem::rename(tmp, path);
}

std::optional<std::vector<CacheEntry>> read_cache(const std::string& path, const CacheKey& key) {
  const std::string d = slurp(path);
  if (d.size() < 8 || d.compare(0, 8, std::string(kMagic, 8)) != 0)
    throw Error("shadows.cache_foreign", path + ": not an nvis shadows cache file (use another --cache)");
  if (d.size() < 8 + 4 + 8) damaged(path, "it ends early");
  if (bytes::Reader(d, d.size() - 8, d.size()).u64() != bytes::fnv1a(d.data(), d.size() - 8))
    damaged(path, "its checksum does not match its contents");
  bytes::Reader r(d, 8, d.size() - 8);
  if (r.u32() != kVersion) return std::nullopt;
  const std::uint32_t id_size = r.u32();
  if (id_size > d.size() - 8 - 12) damaged(path, "its builder id runs past the end");
  if (r.raw(id_size) != builder_id()) return std::nullopt;
  const std::size_t header = 8 + 4 + 4 + id_size + kKey;
  if (d.size() < header + 8) damaged(path, "it ends early");
  const std::uint64_t hash = r.u64();
  const bool certified = r.u8() == 1;
  const std::uint32_t lights = r.u32(), faces = r.u32();
  if (hash != key.hash || certified != key.certified || lights != key.lights || faces != key.faces)
    return std::nullopt;
  const std::size_t pairs = std::size_t(lights) * faces;
  if ((d.size() - 8 - header) / kPerPair < pairs) damaged(path, "its pair table ends early");
  std::vector<CacheEntry> out(pairs);
  std::size_t offset = header + pairs * kPerPair;
  for (auto& e : out) {
    const std::uint8_t kind = r.u8();
    const std::uint64_t size = r.u64();
    if (kind > 2) damaged(path, "a pair's kind is unknown");
    if (size > d.size() - 8 - offset) damaged(path, "a structure runs past the end");
    e.kind = static_cast<PairKind>(kind);
    e.data = d.substr(offset, size);
    offset += size;
  }
  if (offset != d.size() - 8) damaged(path, "it has bytes after its contents");
  return out;
}

}  // namespace nvis::shadows
