// The one list of shadow methods (pbrt-v4's single dispatch point, RenderPark's plug-in
// table): each method's name, family, options and factory. The CLI's --method choices and
// help, the bench's runs, the window's M key, the reports and the tests all read it.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "viewer/methods/shadow_method.h"
#include "viewer/reference/traced_casters.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// How a method computes shadows.
enum class MethodFamily {
  shadow_volumes,   ///< hard stencil shadow volumes (thesis 3)
  penumbra_wedges,  ///< soft shadow volumes from penumbra wedges (thesis 4)
  ray_traced,       ///< the Embree reference on the CPU: every light, no culling, CPU time
};

/// wedge-fused's light samples (docs/scenes.md section 10).
struct FusedSampling {
  int samples = 64;     ///< light samples per pixel: 8, 16, 32, 64 or 128
  bool rotated = true;  ///< turn the pattern per pixel (interleaved gradient noise)
  /// The first size of the pool of per-pixel list nodes, per pixel of the frame; the pool
  /// grows to what a light needs (rendering it again) wherever that is more.
  double list_nodes_per_pixel = 4;
  /// The most list nodes the pool may hold: 2^27, 1 GiB. A light that asks for more is
  /// refused with a GraphicsError (exit 5) that says so, not rendered wrong.
  std::uint32_t max_list_nodes = 1u << 27;
};

/// What a factory may use.
struct MethodSettings {
  CoverageMode coverage;  ///< for methods with takes_coverage
  bool horizon = true;    ///< for methods with takes_coverage: clip to the receiver's horizon
  int samples = 64;       ///< for the ray-traced family: rays per pixel and light
  FusedSampling fused;    ///< for wedge-fused
  /// For the ray-traced family: what blocks the rays (viewer/reference/traced_visibility.h).
  TracedCasters traced_casters = TracedCasters::render;
};

/// One registered method. Rows name their fields (method_registry.cpp), and a flag left
/// out is false.
struct MethodEntry {
  std::string_view name;           ///< the --method value
  MethodFamily family;             ///< what kind of method it is
  std::string_view summary;        ///< one line for --help and docs/wedgeview.md
  bool takes_coverage = false;     ///< evaluates E as --coverage says (and takes --no-horizon)
  bool samples_the_light = false;  ///< takes FusedSampling (--fused-samples, --fused-pattern)
  bool in_window = false;          ///< one of the window's M-key cycle (fast enough to orbit)
  bool bench_target = false;       ///< the method `wedgeview bench`'s cost targets measure
  /// Builds the method; needs a current GL context.
  std::unique_ptr<ShadowMethod> (*make)(const MethodSettings& settings) = nullptr;
};

/// Every method, baseline first: hard, wedge-thesis, wedge-loop, wedge-batched, reference.
std::span<const MethodEntry> shadow_methods();

/// The method wedgeview draws unless told otherwise, chosen by `wedgeview bench` on the
/// courtyard (320 x 240, llvmpipe, against 1024 rays): wedge-batched is soft, 0.0018 RMS
/// from the truth where hard shadows are 0.027, at 1.1x hard's frame time; wedge-fused is
/// more accurate again (0.0002) but costs 1.5x wedge-batched there and 4.2x on the
/// colonnade, and refuses meshes its fused adjacency cannot take. wedge-batched draws
/// every asset and every light shape.
inline constexpr std::string_view kDefaultMethod = "wedge-batched";

/// Why kDefaultMethod is the default, in one sentence for --help.
inline constexpr std::string_view kDefaultMethodReason =
    "the default, wedge-batched, is soft and 15x closer to the ray-traced truth than hard "
    "shadows at 1.1x their frame time, and draws every asset and light; wedge-fused is more "
    "accurate where shadows overlap, at 1.5x to 4x its cost";

/// The method called `name`. Throws UsageError listing every name for another.
const MethodEntry& find_method(std::string_view name);

/// "hard, wedge-thesis, wedge-loop, wedge-batched or reference", for help and errors.
std::string method_name_list();

/// The first method of `family` (hard shadows, the wedges, the truth).
const MethodEntry& first_of(MethodFamily family);

/// The method the bench's cost targets measure (wedge-batched): its pass against the hard
/// pass, and its speed against the reference at equal error.
const MethodEntry& bench_target_method();

/// The method that samples the light (wedge-fused), whose sample counts the bench sweeps.
const MethodEntry& light_sampling_method();

/// "gpu" or "reference": the bench's and the reports' `kind` of a method.
std::string_view method_kind(const MethodEntry& entry);

}  // namespace wedge::viewer
