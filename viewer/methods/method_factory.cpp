#include "viewer/methods/method_factory.h"

#include "core/errors.h"

namespace wedge::viewer {

std::unique_ptr<ShadowMethod> make_shadow_method(const std::string& name,
                                                 const CoverageMode& coverage, bool horizon) {
  if (name == "hard") return make_hard_shadows();
  if (name == "wedge-batched") return make_wedge_batched(coverage, horizon);
  if (name == "wedge-thesis") return make_wedge_thesis();
  if (name == "wedge-loop") return make_wedge_loop(coverage, horizon);
  throw UsageError("--method " + name +
                   ": expected hard, wedge-thesis, wedge-loop, wedge-batched or reference");
}

}  // namespace wedge::viewer
