// Occluder fusion under the common plane (`common-union`): the exact union's
// boundary loops, its coverage against closed forms, and the comparison's targets on the
// overlap scene and on single casters.
#include <gtest/gtest.h>

#include <cmath>

#include "lutgen/compare.h"
#include "lutgen/light_shape.h"
#include "lutgen/union_coverage.h"

namespace wedge {
namespace {

Polygon2 box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

TEST(UnionCoverage, BoundariesOfOverlapsAndHoles) {
  // Two overlapping squares (one clockwise): one outer loop of area 4 + 4 - 1.
  const std::vector<Polygon2> merged =
      union_boundaries({box(0, 0, 2, 2), {{1, 1}, {1, 3}, {3, 3}, {3, 1}}});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_DOUBLE_EQ(signed_area(merged[0]), 7.0);
  // A frame of four bars around the hole [1, 2]^2: an outer loop and a clockwise hole.
  const std::vector<Polygon2> frame =
      union_boundaries({box(0, 0, 3, 1), box(0, 2, 3, 3), box(0, 0, 1, 3), box(2, 0, 3, 3)});
  ASSERT_EQ(frame.size(), 2u);
  EXPECT_DOUBLE_EQ(signed_area(frame[0]), 9.0);
  EXPECT_DOUBLE_EQ(signed_area(frame[1]), -1.0);
  // Degenerate input adds nothing.
  EXPECT_TRUE(union_boundaries({{{0, 0}, {1, 1}, {2, 2}}}).empty());
}

TEST(UnionCoverage, CountsOverlapsOnceAndHolesAsHoles) {
  const RectLight rect;  // the square [-1, 1]^2: coverage is area / 4 inside it
  const EdgeTermFunction exact = [&](size_t, glm::dvec2 a, glm::dvec2 b) {
    return perturbed_edge_term(rect, a, b);
  };
  // Two overlapping quarters of the square: the union is 3/8 of it, the sum 4/8.
  EXPECT_NEAR(union_coverage({box(-1, -1, 0, 0), box(-0.5, -1, 0.5, 0)}, exact), 1.5 / 4, 1e-12);
  // The frame around a hole that holds the light's centre: 1 - (hole's share).
  EXPECT_NEAR(union_coverage({box(-2, -2, 2, -0.5), box(-2, 0.5, 2, 2), box(-2, -2, -0.5, 2),
                              box(0.5, -2, 2, 2)},
                             exact),
              1 - 1.0 / 4, 1e-12);
  // Disjoint polygons: the sum.
  EXPECT_NEAR(union_coverage({box(-1, -1, -0.5, -0.5), box(0.5, 0.5, 1, 1)}, exact), 0.125, 1e-12);
}

// The fusion targets for common-union: within 0.01 RMS of truth in the
// penumbra where loops overlap (the additive rule is 0.075 there), and no worse than
// common-exact by more than 0.002 on a single caster.
TEST(UnionCoverage, FusesOverlappingOccludersAndKeepsSingleCasters) {
  const MethodSet set = build_method_set({});
  const auto errors_of = [](const CompareResult& result, const std::string& name) {
    for (const MethodErrors& e : result.errors)
      if (e.name == name) return e.penumbra.rms;
    ADD_FAILURE() << "no method " << name;
    return 1.0;
  };
  const CompareResult overlap =
      run_compare(load_scene(WEDGE_DATA_DIR "/scenes/two_squares.json"), set.methods, 32);
  EXPECT_LT(errors_of(overlap, "common-union"), 0.01);
  EXPECT_GT(errors_of(overlap, "common-exact"), 0.05);
  for (const char* scene : {"square_h2_r0.5.json", "l_prism_mesh.json"}) {
    const CompareResult single =
        run_compare(load_scene(std::string(WEDGE_DATA_DIR "/scenes/") + scene), set.methods, 24);
    EXPECT_LE(errors_of(single, "common-union"), errors_of(single, "common-exact") + 0.002)
        << scene;
  }
}

}  // namespace
}  // namespace wedge
