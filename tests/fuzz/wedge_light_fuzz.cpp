// libFuzzer target for a node's `extras.wedgeLight` (docs/scenes.md section 9): the input
// is the JSON of a node's extras, placed on a node 4 m up whose local -Z points down.
// Reading and placing it must either give a light every consumer can use (finite, within
// kMaxLightExtent, positive sizes, unit axes) or raise InputError; a crash, hang or any
// other exception is a bug. `make fuzz` builds it with libFuzzer; wedge_light_replay runs
// it over a generated corpus in every `make test`.
#include <Imath/ImathMatrix.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/errors.h"
#include "formats/detail/gltf_extras.h"
#include "formats/detail/gltf_load.h"
#include "formats/detail/gltf_wedge_light.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::string text = R"({"asset":{"version":"2.0"},"nodes":[{"name":"light","extras":)";
  text.append(reinterpret_cast<const char*>(data), size);
  text += "}]}";
  try {
    const tinygltf::Model model =
        wedge::load_gltf(std::vector<std::uint8_t>(text.begin(), text.end()), false, "",
                         wedge::no_external_files(), "fuzz.gltf");
    if (model.nodes.empty()) return 0;
    const auto extra = wedge::wedge_light_extra(model.nodes[0].extras, "fuzz node");
    if (!extra) return 0;
    // Local X to world X, local Y to world -Z, so local -Z (the emission) is world -Y.
    const Imath::M44d world(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 4, 0, 1);
    const wedge::ImportedLight light = wedge::place_wedge_light(
        *extra, world, "/nonexistent-wedge-fuzz-folder", "fuzz node", "light");
    wedge::require_light_within_bounds(light, "fuzz node");
    FUZZ_CHECK(std::isfinite(light.radius) && light.radius > 0);
    if (light.shape == wedge::AssetLightShape::rect) {
      FUZZ_CHECK(light.half_size[0] > 0 && light.half_size[1] > 0);
      FUZZ_CHECK(std::abs(light.axis_u[0] * light.axis_u[0] + light.axis_u[1] * light.axis_u[1] +
                          light.axis_u[2] * light.axis_u[2] - 1) < 1e-9);
    }
    FUZZ_CHECK(light.range >= 0);
  } catch (const wedge::InputError&) {
  }
  return 0;
}
