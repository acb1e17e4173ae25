// libFuzzer target for the caster cache's entry reader (meshprep/caster_cache.h): any byte
// string must either decode to a caster or be refused with a reason; a crash, hang, leak
// or any exception is a bug. An entry's header holds its key and the SHA-256 of its body,
// which random bytes never match, so the target seals each input the way a forger would
// (its own key, its body's hash) and reaches the JSON report, the geometry reader and the
// tables derived on load. `make fuzz` builds it with libFuzzer; cache_entry_replay runs
// it over a generated corpus in every `make test`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/sha256.h"
#include "fuzz/fuzz_check.h"
#include "meshprep/caster_cache.h"

namespace {

// The entry layout (caster_cache.cpp): a 12-byte magic, the key and the body's SHA-256
// as 64 hex digits each, then the body.
constexpr size_t kMagic = 12, kHex = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string key(kHex, '0');
  if (bytes.size() >= kMagic + 2 * kHex) {
    key = bytes.substr(kMagic, kHex);
    bytes.replace(
        kMagic + kHex, kHex,
        wedge::sha256_hex(bytes.data() + kMagic + 2 * kHex, bytes.size() - kMagic - 2 * kHex));
  }
  const wedge::meshprep::CacheLookup found =
      wedge::meshprep::CasterCache::decode(bytes, key, "fuzz.wcache", "fuzz.gltf");
  FUZZ_CHECK(found.caster.has_value() != !found.problem.empty());
  if (found.caster) {
    const wedge::AssetMesh& mesh = found.caster->mesh;
    FUZZ_CHECK(mesh.shadow.positions.size() == 3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      FUZZ_CHECK(t[0] < mesh.positions.size() && t[1] < mesh.positions.size() &&
                 t[2] < mesh.positions.size());
  }
  return 0;
}
