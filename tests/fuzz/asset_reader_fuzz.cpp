// libFuzzer target for the shadow-asset reader: any byte string must either decode to an
// asset or raise InputError; a crash, hang, leak or any other exception is a bug.
// Build with `make fuzz` (clang, -fsanitize=fuzzer,address); the same entry point also
// runs over a generated corpus in every `make test` through asset_reader_replay.
#include <cstddef>
#include <cstdint>

#include "core/errors.h"
#include "formats/shadow_asset.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const wedge::ShadowAsset asset = wedge::decode_shadow_asset(data, size, "fuzz.glb");
    // A decoded asset is internally consistent: every index the reader accepted is in range.
    for (const wedge::AssetLoops& loops : asset.loops) {
      FUZZ_CHECK(loops.mesh < asset.meshes.size() && loops.light < asset.lights.size());
      FUZZ_CHECK(loops.offsets.size() == loops.flags.size() + 1);
    }
    for (const wedge::AssetMesh& mesh : asset.meshes)
      FUZZ_CHECK(mesh.shadow.positions.size() == 3 * mesh.triangles.size());
  } catch (const wedge::InputError&) {
  }
  return 0;
}
