// libFuzzer target for the coverage-table reader (`lutgen verify`, `wedgeview --coverage`):
// any byte string must either decode to a table of a known kind or raise InputError.
// A decoded table must answer lookups across its whole domain with finite values, so a
// table that passed the reader cannot crash or poison a shader-side consumer either.
// Built by `make fuzz`; replayed over a generated corpus in every `make test`.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <variant>

#include "core/errors.h"
#include "fuzz/fuzz_check.h"
#include "lutgen/table_file.h"

namespace {

// A few lookups that reach the corners and the interior of every table kind's domain.
void check_lookups(const wedge::AnyTable& table) {
  constexpr double kCoordinates[] = {-1.0, -0.3, 0.0, 0.7, 1.0};
  for (double u : kCoordinates) {
    for (double v : kCoordinates) {
      double value = 0;
      if (const auto* sphere = std::get_if<wedge::Sphere3dTable>(&table)) {
        value = sphere->lookup(std::abs(u) * 0.999, std::abs(v), 0.5, u < v);
      } else if (const auto* ama = std::get_if<wedge::Ama4dTable>(&table)) {
        value = ama->lookup({u, v}, {v, -u});
      } else {
        value = std::get<wedge::Atan2Cube>(table).lookup({u, v, 0.5 - u});
      }
      FUZZ_CHECK(std::isfinite(value));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  try {
    const wedge::ExrTable image = wedge::decode_exr_table(data, size, "fuzz.exr");
    const size_t texels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
    FUZZ_CHECK(image.channels.size() == image.channel_names.size());
    for (const auto& channel : image.channels) FUZZ_CHECK(channel.size() == texels);
    check_lookups(wedge::decode_any_table(image, "fuzz.exr"));
  } catch (const wedge::InputError&) {
  }
  return 0;
}
