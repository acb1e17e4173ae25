#include "viewer/methods/method_registry.h"

#include <stdexcept>

#include "core/errors.h"
#include "core/suggest.h"
#include "viewer/methods/factories.h"

namespace wedge::viewer {

namespace {

constexpr MethodEntry kMethods[] = {
    {.name = "hard",
     .family = MethodFamily::shadow_volumes,
     .summary = "stencil shadow volumes, z-fail (thesis 3.2, 3.3)",
     .in_window = true,
     .make = make_hard_shadows},
    {.name = "wedge-thesis",
     .family = MethodFamily::penumbra_wedges,
     .summary = "the original penumbra wedges: split halves, four draws per wedge, the "
                "thesis's projection (thesis 4.1 to 4.3)",
     .in_window = true,
     .make = make_wedge_thesis},
    {.name = "wedge-loop",
     .family = MethodFamily::penumbra_wedges,
     .summary = "one draw per silhouette loop and its coverage transfer (thesis 4.4)",
     .takes_coverage = true,
     .in_window = true,
     .make = make_wedge_loop},
    {.name = "wedge-batched",
     .family = MethodFamily::penumbra_wedges,
     .summary = "every wedge of a light in one draw, float coverage (beyond the thesis)",
     .takes_coverage = true,
     .in_window = true,
     .bench_target = true,
     .make = make_wedge_batched},
    {.name = "wedge-fused",
     .family = MethodFamily::penumbra_wedges,
     .summary = "every silhouette seen from the pixel, occluders fused by depth-complexity "
                "sampling where layers overlap (beyond the thesis, after Laine et al. 2005)",
     .takes_coverage = true,
     .samples_the_light = true,
     .in_window = true,
     .make = make_wedge_fused},
    {.name = "reference",
     .family = MethodFamily::ray_traced,
     .summary = "the Embree ray-traced ground truth, --samples rays per pixel and light",
     .make = make_ray_traced_reference},
};

}  // namespace

std::span<const MethodEntry> shadow_methods() { return kMethods; }

std::string method_name_list() {
  std::string list;
  for (size_t i = 0; i < std::size(kMethods); ++i) {
    if (i > 0) list += i + 1 == std::size(kMethods) ? " or " : ", ";
    list += kMethods[i].name;
  }
  return list;
}

const MethodEntry& find_method(std::string_view name) {
  for (const MethodEntry& entry : kMethods)
    if (entry.name == name) return entry;
  std::vector<std::string> names;
  for (const MethodEntry& entry : kMethods) names.emplace_back(entry.name);
  throw UsageError("--method " + std::string(name) + did_you_mean(std::string(name), names) +
                   ": expected " + method_name_list());
}

const MethodEntry& first_of(MethodFamily family) {
  for (const MethodEntry& entry : kMethods)
    if (entry.family == family) return entry;
  throw std::logic_error("the method registry has no method of a family");
}

const MethodEntry& bench_target_method() {
  for (const MethodEntry& entry : kMethods)
    if (entry.bench_target) return entry;
  throw std::logic_error("the method registry names no bench target");
}

const MethodEntry& light_sampling_method() {
  for (const MethodEntry& entry : kMethods)
    if (entry.samples_the_light) return entry;
  throw std::logic_error("the method registry has no method that samples the light");
}

std::string_view method_kind(const MethodEntry& entry) {
  return entry.family == MethodFamily::ray_traced ? "reference" : "gpu";
}

}  // namespace wedge::viewer
