// The constructors of the shadow methods, one per source file in methods/; only
// viewer/methods/method_registry.cpp calls them.
#pragma once

#include <memory>

#include "viewer/methods/method_registry.h"

namespace wedge::viewer {

/// `hard`: stencil shadow volumes.
std::unique_ptr<ShadowMethod> make_hard_shadows(const MethodSettings& settings);
/// `wedge-thesis`: the original algorithm, split wedge halves, four draws per wedge.
std::unique_ptr<ShadowMethod> make_wedge_thesis(const MethodSettings& settings);
/// `wedge-loop`: the per-loop algorithm of thesis 4.4, per-wedge where a loop is not convex.
std::unique_ptr<ShadowMethod> make_wedge_loop(const MethodSettings& settings);
/// `wedge-batched`: all wedges of a light in one draw, float coverage.
std::unique_ptr<ShadowMethod> make_wedge_batched(const MethodSettings& settings);
/// `wedge-fused`: depth-complexity sampling over potential silhouettes, occluders fused.
std::unique_ptr<ShadowMethod> make_wedge_fused(const MethodSettings& settings);
/// `reference`: the Embree ray tracer, `settings.samples` rays per pixel and light.
std::unique_ptr<ShadowMethod> make_ray_traced_reference(const MethodSettings& settings);

}  // namespace wedge::viewer
