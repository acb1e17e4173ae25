// The constructors of the GPU shadow methods, one per source file in methods/.
#pragma once

#include <memory>

#include "viewer/coverage_table.h"
#include "viewer/shadow_method.h"

namespace wedge::viewer {

/// `hard`: stencil shadow volumes.
std::unique_ptr<ShadowMethod> make_hard_shadows();
/// `wedge-thesis`: the original algorithm, split wedge halves, four draws per wedge.
std::unique_ptr<ShadowMethod> make_wedge_thesis();
/// `wedge-loop`: the per-loop algorithm of thesis 4.4, per-wedge where a loop is not convex;
/// clipped to the receiver's horizon when `horizon` is set.
std::unique_ptr<ShadowMethod> make_wedge_loop(const CoverageMode& coverage, bool horizon);
/// `wedge-batched`: all wedges of a light in one draw, float coverage, E as `coverage` says;
/// clipped to the receiver's horizon when `horizon` is set.
std::unique_ptr<ShadowMethod> make_wedge_batched(const CoverageMode& coverage, bool horizon);

}  // namespace wedge::viewer
