// One math, checked on the GPU: a compute shader (tests/shaders/math_probe.comp.glsl)
// runs the viewer's GLSL disk term, cap term, table lookups, common-plane projection and
// edge line on llvmpipe, over grids, random points and the adversarial points `lutgen
// verify` uses, and each result is compared with the C++ the GLSL mirrors:
// disk_edge_term<float>, cap_edge_term<float>, Sphere3dTable::lookup, Ama4dTable::lookup,
// common_plane_frame + project_to_common_plane and edge_line. Each tolerance is stated
// beside its test with the reason it holds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <numbers>
#include <random>

#include "gl_fixture.h"
#include "lutgen/cap_edge_term.h"
#include "lutgen/detail/texture_sampling.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/edge_line.h"
#include "lutgen/light_shape.h"
#include "lutgen/projection.h"
#include "lutgen/verify.h"
#include "shader_interface.h"
#include "test_shaders.h"
#include "viewer/gl/program.h"
#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {
namespace {

constexpr double kFloatEpsilon = 1.0 / (1 << 23);

class ShaderMath : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    program_ = std::make_unique<Program>(
        "math probe", std::initializer_list<std::reference_wrapper<const shaders::StageSource>>{
                          shaders::math_probe_comp});
  }

  /// Runs probe `kind` over `count` results from `inputs`; `uniforms` may set more.
  std::vector<glm::vec4> run(
      int kind, const std::vector<glm::vec4>& inputs, size_t count,
      const std::function<void(const Program&)>& uniforms = [](const Program&) {}) const {
    const Buffer in(inputs);
    const Buffer out{std::vector<glm::vec4>(count)};
    program_->use();
    glUniform1i(program_->uniform("probe"), kind);
    glUniform1i(program_->uniform("count"), GLint(count));
    uniforms(*program_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());
    glDispatchCompute(GLuint((count + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> results(count);
    glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(count * sizeof(glm::vec4)), results.data());
    return results;
  }

  std::unique_ptr<Program> program_;
};

// Edge inputs (d0, a, b) in float: lutgen verify's adversarial sphere3d points (a signed
// by side), then uniform points with d0 in [0, 1.2) and a, b in [-1.5, 1.5), past both
// the chord's clamp and d0 = 1.
std::vector<glm::vec4> edge_inputs() {
  std::vector<glm::vec4> inputs;
  for (const SphereProbe& p : sphere3d_adversarial_probes())
    inputs.emplace_back(p.d0, p.same ? p.d1 : -p.d1, p.d2, 0);
  std::mt19937_64 random(113);
  std::uniform_real_distribution<double> d0(0, 1.2), position(-1.5, 1.5);
  for (int i = 0; i < 20000; ++i)
    inputs.emplace_back(d0(random), position(random), position(random), 0);
  return inputs;
}

// Disk term. Both sides evaluate the same float expression; they differ only in how
// their atan rounds (llvmpipe's and libm's are each within a few ulps of atan's value,
// at most pi), so each of the bracket's two atan terms is off by <= 4 ulp(pi) ~ 1e-6,
// and E, the bracket over 2 pi, by < 4e-7. The tolerance is 2e-6, five times that.
TEST_F(ShaderMath, DiskTermMatchesTheCpp) {
  const std::vector<glm::vec4> inputs = edge_inputs();
  const std::vector<glm::vec4> shader = run(gpu::math_probe::disk, inputs, inputs.size());
  double worst = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const glm::vec4& x = inputs[i];
    const float expected = disk_edge_term<float>(x.x, x.y, x.z);
    worst = std::max(worst, double(std::abs(shader[i].x - expected)));
    ASSERT_NEAR(shader[i].x, expected, 2e-6) << "d0=" << x.x << " a=" << x.y << " b=" << x.z;
  }
  RecordProperty("worst", std::to_string(worst));
}

// Cap term, for cones from 1e-3 to 4 (a light filling 76 degrees of view). The same
// float expression on both sides: every part is free of cancellation (cap_edge_term.h),
// so the atan and sqrt roundings (a few ulps each, of values <= pi) carry into E at the
// same scale as for the disk, and the deficit's division by 1 - cos(theta_max) divides
// a quantity computed to relative, not absolute, accuracy. Tolerance 4e-6.
TEST_F(ShaderMath, CapTermMatchesTheCpp) {
  std::vector<glm::vec4> inputs;
  for (const float tan_cone : {1e-3f, 0.02f, 0.3f, 1.0f, 4.0f})
    for (glm::vec4 x : edge_inputs()) inputs.emplace_back(x.x, x.y, x.z, tan_cone);
  const std::vector<glm::vec4> shader = run(gpu::math_probe::cap, inputs, inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const glm::vec4& x = inputs[i];
    const float expected = cap_edge_term<float>(x.x, x.y, x.z, x.w);
    ASSERT_NEAR(shader[i].x, expected, 4e-6)
        << "d0=" << x.x << " a=" << x.y << " b=" << x.z << " tan_cone=" << x.w;
  }
}

// The spread (max - min) of the texels a lookup at texture coordinate t blends, per axis
// of n texels: what the filtering weights can move the result within.
template <typename TexelAt>
double footprint_spread(const std::vector<LinearTap>& taps, const TexelAt& at) {
  double lo = 1e300, hi = -1e300;
  for (int corner = 0; corner < (1 << taps.size()); ++corner) {
    std::vector<int> index;
    for (size_t axis = 0; axis < taps.size(); ++axis)
      index.push_back(corner >> axis & 1 ? taps[axis].second : taps[axis].first);
    const double value = at(index);
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  return hi - lo;
}

// Sphere3d lookups, in all three parameterizations. The GPU computes the texture
// coordinate in float (an error of about 1e-6, a 1e-5 share of a texel at N = 16) and
// filters with a fixed number of fractional bits of texel position (8 on current
// hardware; lutgen's sampler models 8), so each weight may be off by 2^-9 per axis; both
// move a trilinear result by less than 2^-7 of the spread of the 8 texels it blends.
// Tolerance: 2^-7 of that spread, plus 1e-5 for the float arithmetic. A wrong mapping,
// channel or texel order is off by a whole texel step, far outside it. An endpoint exactly
// at F has no side; the shader counts it as "same" (a * b >= 0), and so does the check.
TEST_F(ShaderMath, Sphere3dLookupsMatchTheCppSampler) {
  for (const std::string& name : sphere3d_parameterization_names()) {
    const Sphere3dParameterization& param = sphere3d_parameterization(name);
    CoverageTable table(bake_sphere3d(param, {16, 16, 16}, PixelStorage::half), name);
    const Sphere3dTable cpu = bake_sphere3d(param, {16, 16, 16}, PixelStorage::half);
    std::vector<SphereProbe> probes = sphere3d_adversarial_probes();
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int i = 0; i < 20000; ++i)
      probes.push_back({unit(random), unit(random), unit(random), unit(random) < 0.5});
    // The GPU sees float inputs, and counts an endpoint at F as "same" (a * b >= 0); the
    // sampler gets the same floats back from the buffer.
    std::vector<glm::vec4> inputs;
    for (const SphereProbe& p : probes) inputs.emplace_back(p.d0, p.same ? p.d1 : -p.d1, p.d2, 0);
    for (size_t i = 0; i < probes.size(); ++i) {
      const glm::vec4& x = inputs[i];
      probes[i] = {x.x, std::abs(x.y), x.z, x.y * x.z >= 0};
    }
    const std::vector<glm::vec4> shader = run(gpu::math_probe::sphere3d, inputs, inputs.size(),
                                              [&](const Program& program) { table.bind(program); });
    size_t checked = 0;
    for (size_t i = 0; i < probes.size(); ++i) {
      const SphereProbe& p = probes[i];
      if (!(p.d0 < 1)) continue;  // the shaders branch to E = 0 before a lookup
      const glm::dvec3 t = param.texcoord(p.d0, p.d1, p.d2, cpu.dims);
      const std::vector<LinearTap> taps = {linear_tap(t.x, 16, 0), linear_tap(t.y, 16, 0),
                                           linear_tap(t.z, 16, 0)};
      const std::vector<float>& channel = p.same ? cpu.same : cpu.diff;
      const double spread = footprint_spread(taps, [&](const std::vector<int>& ijk) {
        return double(channel[size_t((ijk[2] * 16 + ijk[1]) * 16 + ijk[0])]);
      });
      const double expected = cpu.lookup(p.d0, p.d1, p.d2, p.same);
      ASSERT_NEAR(shader[i].x, expected, spread / 128 + 1e-5)
          << name << " i=" << i << " in=" << inputs[i].x << " d0=" << p.d0 << " d1=" << p.d1
          << " d2=" << p.d2 << (p.same ? " same" : " diff");
      ++checked;
    }
    EXPECT_GT(checked, 20000u) << name;
  }
}

// Disk ama4d lookups: the nearest tile for A, bilinear inside it for B. The bilinear part
// holds to 2^-7 of its four texels' spread plus 1e-5, as for sphere3d. The tile is a
// nearest choice: where A's tile coordinate lies within float rounding (1e-4 texel) of a
// tile edge, the GPU's float and the sampler's double may round to neighbouring tiles, so
// there the GPU must match the sampler with A on either side of the edge.
TEST_F(ShaderMath, Ama4dLookupsMatchTheCppSampler) {
  const int n = 16;
  const std::unique_ptr<LightShape> shape = make_light_shape("disk", nullptr);
  const Ama4dTable cpu = bake_ama4d(*shape, n, PixelStorage::half);
  CoverageTable table(bake_ama4d(*shape, n, PixelStorage::half), "disk");
  std::vector<EdgeProbe> probes = ama4d_adversarial_probes(*shape, 21);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  while (probes.size() < 20000) {
    const glm::dvec2 a(unit(random), unit(random)), b(unit(random), unit(random));
    if (glm::length(a) <= 1 && glm::length(b) <= 1) probes.push_back({a, b});
  }
  std::vector<glm::vec4> inputs;
  for (EdgeProbe& p : probes) {
    p = {glm::dvec2(glm::vec2(p.a)), glm::dvec2(glm::vec2(p.b))};
    inputs.emplace_back(p.a.x, p.a.y, p.b.x, p.b.y);
  }
  const std::vector<glm::vec4> shader = run(gpu::math_probe::ama4d, inputs, inputs.size(),
                                            [&](const Program& program) { table.bind(program); });
  size_t at_tile_edges = 0;
  for (size_t i = 0; i < probes.size(); ++i) {
    const EdgeProbe& p = probes[i];
    const std::vector<LinearTap> taps = {linear_tap((p.b.x + 1) * 0.5, n, 0),
                                         linear_tap((p.b.y + 1) * 0.5, n, 0)};
    // A on either side of each tile edge it lies at, in every combination.
    std::vector<glm::dvec2> tile_choices = {p.a};
    for (int axis = 0; axis < 2; ++axis) {
      const double t = (p.a[axis] + 1) * 0.5 * n;
      if (std::abs(t - std::round(t)) >= 1e-4) continue;
      std::vector<glm::dvec2> both;
      for (glm::dvec2 choice : tile_choices) {
        for (const double side : {-1.0, 1.0}) {
          choice[axis] = (std::round(t) + side * 1e-3) / (0.5 * n) - 1;
          both.push_back(choice);
        }
      }
      tile_choices = both;
    }
    at_tile_edges += tile_choices.size() > 1;
    double best = 1e300, tolerance = 0;
    for (const glm::dvec2& a : tile_choices) {
      const int i1 = std::clamp(int(std::floor((a.x + 1) * 0.5 * n)), 0, n - 1);
      const int j1 = std::clamp(int(std::floor((a.y + 1) * 0.5 * n)), 0, n - 1);
      const double spread = footprint_spread(taps, [&](const std::vector<int>& ij) {
        return double(cpu.coverage[size_t((j1 * n + ij[1]) * n * n + i1 * n + ij[0])]);
      });
      const double error = std::abs(shader[i].x - cpu.lookup(a, p.b));
      if (error < best) {
        best = error;
        tolerance = spread / 128 + 1e-5;
      }
    }
    ASSERT_LE(best, tolerance) << "A=(" << p.a.x << ", " << p.a.y << ") B=(" << p.b.x << ", "
                               << p.b.y << ")";
  }
  EXPECT_GT(at_tile_edges, 0u) << "the adversarial points include tile edges";
}

// Sector-triangle ama4d lookups, for the disk and a lopsided textured light. T blends
// four bilinear fetches with float weights in A; each fetch holds to 2^-7 of its four
// texels' spread, as above, and so does the blend. S reads F twice, each a linear fetch
// that holds to 2^-7 of the two nodes' step (the float atan moves the position by about
// 1e-4 of a node, far less). Tolerance: the sum of those, plus 2e-5 for the float
// arithmetic. Where cross(A, B) is within float rounding of 0 the two sides may take
// opposite sweeps (a tie), so those points are left to the tie tests of the sampler.
TEST_F(ShaderMath, SectorTriangleLookupsMatchTheCppSampler) {
  const LightTexture lopsided{4, 3, {1, 2, 3, 4, 0.5, 6, 1, 2, 9, 1, 0.2, 3}};
  for (const std::string light : {"disk", "textured"}) {
    const std::unique_ptr<LightShape> shape = make_light_shape(light, &lopsided);
    const int n = 9;
    const Ama4dTable cpu = bake_ama4d(*shape, n, PixelStorage::half, Ama4dLayout::sector_triangle);
    CoverageTable table(bake_ama4d(*shape, n, PixelStorage::half, Ama4dLayout::sector_triangle),
                        light);
    std::vector<EdgeProbe> probes = ama4d_adversarial_probes(*shape, 23);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    while (probes.size() < 20000) {
      const glm::dvec2 a(unit(random), unit(random)), b(unit(random), unit(random));
      if (light != "disk" || (glm::length(a) <= 1 && glm::length(b) <= 1)) probes.push_back({a, b});
    }
    std::vector<glm::vec4> inputs;
    for (EdgeProbe& p : probes) {
      p = {glm::dvec2(glm::vec2(p.a)), glm::dvec2(glm::vec2(p.b))};
      inputs.emplace_back(p.a.x, p.a.y, p.b.x, p.b.y);
    }
    const std::vector<glm::vec4> shader = run(gpu::math_probe::ama4d_sector, inputs, inputs.size(),
                                              [&](const Program& program) { table.bind(program); });
    const auto node_tap = [&](double x, int count) {
      return linear_tap((0.5 + (count - 1) * std::clamp((x + 1) * 0.5, 0.0, 1.0)) / count, count,
                        0);
    };
    const auto sector_step = [&](glm::dvec2 d) {
      const LinearTap tap = node_tap(std::atan2(d.y, d.x) / std::numbers::pi, kAma4dSectorNodes);
      return double(cpu.sector[size_t(tap.second)] - cpu.sector[size_t(tap.first)]);
    };
    size_t checked = 0;
    for (size_t i = 0; i < probes.size(); ++i) {
      const EdgeProbe& p = probes[i];
      if (std::abs(cross(p.a, p.b)) < 1e-4) continue;
      const std::vector<LinearTap> b_taps = {node_tap(p.b.x, n), node_tap(p.b.y, n)};
      const LinearTap ax = node_tap(p.a.x, n), ay = node_tap(p.a.y, n);
      double spread = 0;
      for (const int i1 : {ax.first, ax.second}) {
        for (const int j1 : {ay.first, ay.second}) {
          spread = std::max(
              spread, footprint_spread(b_taps, [&](const std::vector<int>& ij) {
                return double(cpu.coverage[size_t((j1 * n + ij[1]) * n * n + i1 * n + ij[0])]);
              }));
        }
      }
      const double tolerance = (spread + sector_step(p.a) + sector_step(p.b)) / 128 + 2e-5;
      ASSERT_NEAR(shader[i].x, cpu.lookup(p.a, p.b), tolerance)
          << light << " A=(" << p.a.x << ", " << p.a.y << ") B=(" << p.b.x << ", " << p.b.y << ")";
      ++checked;
    }
    EXPECT_GT(checked, 19000u) << light;
  }
}

// Endpoint pairs for a square light's exact term: `shape`'s adversarial probes, then
// endpoints inside, across and outside the square, rounded to float as the GPU reads them.
std::vector<EdgeProbe> square_probes(const LightShape& shape, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> inside(-1, 1), wide(-2.5, 2.5);
  std::vector<EdgeProbe> probes = ama4d_adversarial_probes(shape, 29);
  while (probes.size() < 20000) {
    const bool far = probes.size() % 3 == 0;
    probes.push_back({{far ? wide(random) : inside(random), far ? wide(random) : inside(random)},
                      {wide(random), inside(random)}});
  }
  for (EdgeProbe& p : probes) p = {glm::dvec2(glm::vec2(p.a)), glm::dvec2(glm::vec2(p.b))};
  return probes;
}

// The largest difference between `shader`'s results and `shape`'s exact E over `probes`,
// asserted within `tolerance` at each, lines through O (ties) left out as above.
double largest_difference_from_exact(const LightShape& shape, const std::vector<EdgeProbe>& probes,
                                     const std::vector<glm::vec4>& shader, double tolerance) {
  size_t checked = 0;
  double worst = 0;
  for (size_t i = 0; i < probes.size(); ++i) {
    const EdgeProbe& p = probes[i];
    if (std::abs(cross(p.a, p.b)) < 1e-4) continue;
    const double exact = shape.edge_term(p.a, p.b);
    worst = std::max(worst, std::abs(shader[i].x - exact));
    EXPECT_NEAR(shader[i].x, exact, tolerance)
        << "A=(" << p.a.x << ", " << p.a.y << ") B=(" << p.b.x << ", " << p.b.y << ")";
    ++checked;
  }
  EXPECT_GT(checked, 19000u);
  return worst;
}

std::vector<glm::vec4> inputs_of(const std::vector<EdgeProbe>& probes) {
  std::vector<glm::vec4> inputs;
  for (const EdgeProbe& p : probes) inputs.emplace_back(p.a.x, p.a.y, p.b.x, p.b.y);
  return inputs;
}

// The ties the test above leaves out, against the closed form: endpoints on one ray
// through O (on the negative x axis with y = +0 and -0, where atan gives pi and -pi, and
// elsewhere), and on a line through O, where the sweep is a half-turn. The rule for a
// sweep past pi (docs/tables.md section 3) gives 0 on one ray, not 1.
TEST_F(ShaderMath, SectorTriangleLookupsHoldOnRaysThroughTheCentre) {
  const std::unique_ptr<LightShape> shape = make_light_shape("disk", nullptr);
  CoverageTable table(bake_ama4d(*shape, 9, PixelStorage::half, Ama4dLayout::sector_triangle),
                      "disk");
  const std::vector<glm::vec4> inputs = {{-0.5f, 0.0f, -0.7f, -0.0f}, {-0.7f, -0.0f, -0.5f, 0.0f},
                                         {-0.6f, 0.0f, -0.2f, 0.0f},  {0.2f, 0.3f, 0.4f, 0.6f},
                                         {0.3f, 0.2f, -0.6f, -0.4f},  {-0.5f, 0.0f, 0.5f, -0.0f}};
  const std::vector<glm::vec4> shader = run(gpu::math_probe::ama4d_sector, inputs, inputs.size(),
                                            [&](const Program& program) { table.bind(program); });
  for (size_t i = 0; i < inputs.size(); ++i) {
    const glm::vec4& p = inputs[i];
    EXPECT_NEAR(shader[i].x, shape->edge_term({p.x, p.y}, {p.z, p.w}), 1.0 / 128)
        << "A=(" << p.x << ", " << p.y << ") B=(" << p.z << ", " << p.w << ")";
  }
}

// The uniform rectangle's exact term in GLSL (light_plane.glsl: the square clip along the
// line, the swept square sector minus the triangle) against RectLight's polygon clipping
// in double. Both are exact; the GPU's float rounding of areas of order 1 is a few 1e-7,
// and the atan that picks the next corner only chooses between two corners that the
// cross product then checks. Tolerance 2e-5.
TEST_F(ShaderMath, RectTermMatchesTheExactPolygonMeasure) {
  const RectLight rect;
  const std::vector<EdgeProbe> probes = square_probes(rect, 17);
  const std::vector<glm::vec4> inputs = inputs_of(probes);
  largest_difference_from_exact(rect, probes, run(gpu::math_probe::rect, inputs, inputs.size()),
                                2e-5);
}

// A textured light's exact term in GLSL (textured_light_term.glsl: Green's theorem over the
// texels the region's boundary crosses) against TexturedLight's exact polygon measure in
// double, for a window of four panes behind dark bars (hard texel edges, half the light
// dark), a single lit texel off centre and a lopsided 4 x 3 texture. Both sides are
// exact; the GPU sums a few dozen trapezoids of float rounding each, of order 1e-7 of the
// light's measure (5e-7 at most, measured), and its texel walk starts each piece from
// float texel coordinates, so a piece can be taken in the neighbouring texel for a float
// ulp of the texel coordinate, which weighs at most the brightest texel's weight over that
// distance. Tolerance 1e-5.
TEST_F(ShaderMath, TexturedTermMatchesTheExactPolygonMeasure) {
  LightTexture window{8, 8, std::vector<double>(64, 1.0)};
  for (int i = 0; i < 8; ++i)
    for (const int bar : {0, 3, 4, 7})
      window.texels[size_t(bar * 8 + i)] = window.texels[size_t(i * 8 + bar)] = 0;
  LightTexture single{5, 4, std::vector<double>(20, 0.0)};
  single.texels[7] = 3;
  const LightTexture lopsided{4, 3, {1, 2, 3, 4, 0.5, 6, 1, 2, 9, 1, 0.2, 3}};
  for (const LightTexture& texture : {window, single, lopsided}) {
    const TexturedLight light(texture);
    CoverageTable table(LightTexels{light.width(), light.height(), light.normalized_texels(), "-"},
                        "texels");
    const std::vector<EdgeProbe> probes = square_probes(light, 19);
    const std::vector<glm::vec4> inputs = inputs_of(probes);
    const double worst =
        largest_difference_from_exact(light, probes,
                                      run(gpu::math_probe::textured, inputs, inputs.size(),
                                          [&](const Program& program) { table.bind(program); }),
                                      1e-5);
    std::printf("%dx%d texture: largest difference %.2e\n", texture.width, texture.height, worst);
  }
}

// The common-plane projection. The GPU projects in float what lutgen projects in double,
// from the same float inputs, with the same basis (core/geometry.h, basis.glsl). Each
// step rounds relative to its operands: the ray scaled by D / depth has size D s, with
// s = |q - p| / depth, and the depth (a dot product with a float w) is off by about
// epsilon |q - p|, a relative s epsilon; the offset subtracts c - p of size D. So the
// plane point is off by a few epsilon times (D s (1 + s) + D + |p| + |c|), and A by that
// over rho. On top,
// rho itself is as ill-conditioned as D^2 / (D^2 - R^2) near the light (D - R comes from
// a float D), which scales A by a relative error of a few epsilon times that.
// Tolerance: 32 float epsilons of the sum over rho, plus 8 epsilons of |A| D^2 / (D^2 -
// R^2). The cases: points near the axis
// (projecting next to O), far to the side, fragments just outside the light (rho much
// larger than R) and far from it, and fragments inside it (no frame on either side).
TEST_F(ShaderMath, CommonPlaneProjectionMatchesTheCpp) {
  const glm::vec3 center(0.3f, 4.0f, -0.2f);
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<glm::vec4> inputs;
  for (int i = 0; i < 6000; ++i) {
    const float radius = std::array{0.05f, 0.5f, 2.0f}[size_t(i % 3)];
    glm::dvec3 p(5 * unit(random), 4 * unit(random), 5 * unit(random));
    if (i % 7 == 0) {  // just outside the light, or inside it
      const glm::dvec3 out = glm::normalize(glm::dvec3(unit(random), unit(random), unit(random)));
      p = glm::dvec3(center) + out * double(radius) * (i % 14 == 0 ? 1.001 : 0.7);
    }
    const glm::dvec3 w = glm::normalize(glm::dvec3(center) - p);
    const double depth = glm::length(glm::dvec3(center) - p) * (0.02 + std::abs(unit(random)));
    const double side = i % 5 == 0 ? 1e-6 : i % 5 == 1 ? 50.0 : 2.0;
    const glm::dvec3 q =
        p + depth * w + side * glm::dvec3(unit(random), unit(random), unit(random));
    inputs.emplace_back(glm::vec3(p), radius);
    inputs.emplace_back(glm::vec3(q), 0);
  }
  const size_t count = inputs.size() / 2;
  const std::vector<glm::vec4> shader =
      run(gpu::math_probe::projection, inputs, count, [&](const Program& program) {
        glUniform3f(program.uniform("light_center"), center.x, center.y, center.z);
      });
  size_t inside = 0;
  for (size_t i = 0; i < count; ++i) {
    const glm::dvec3 p(inputs[2 * i]), q(inputs[2 * i + 1]);
    const SphereLight light{glm::dvec3(center), double(inputs[2 * i].w)};
    const std::optional<CommonPlaneFrame> frame = common_plane_frame(p, light);
    ASSERT_EQ(shader[i].z == 1.0f, !frame.has_value()) << "inside the light, i=" << i;
    if (!frame) {
      ++inside;
      continue;
    }
    const double depth = glm::dot(q - p, frame->w);
    if (!(depth > 1e-3 * frame->distance)) continue;  // the wedge term clips before projecting
    const glm::dvec2 expected = project_to_common_plane(*frame, {q})[0];
    const double slant = glm::length(q - p) / depth;
    const double scale = frame->distance * slant * (1 + slant) + frame->distance + glm::length(p) +
                         glm::length(light.center);
    const double conditioning =
        frame->distance * frame->distance /
        ((frame->distance - light.radius) * (frame->distance + light.radius));
    const double tolerance = 32 * kFloatEpsilon * scale / frame->rho +
                             8 * kFloatEpsilon * glm::length(expected) * conditioning;
    ASSERT_LE(glm::length(glm::dvec2(shader[i].x, shader[i].y) - expected), tolerance)
        << "i=" << i << " expected (" << expected.x << ", " << expected.y << ")";
  }
  EXPECT_GT(inside, 100u);
}

// The edge line (d0 and the endpoints' positions from F), from float endpoints. d0 =
// |A x B| / |B - A|: the cross product rounds to about 2 epsilon |A| |B|, so d0 to about
// 2 epsilon |A| |B| / |B - A| plus its own rounding; each position, a dot product with
// the direction, to about 2 epsilon |A| (1 + |A| / |B - A|), the direction's own error
// scaled by the length. Tolerance: 16 epsilons of (|A| + |B|) (1 + (|A| + |B|) / |B - A|).
// The cases include an endpoint next to O with the other far away (a clipped vertex),
// near-equal endpoints, and A = B (no line on either side).
TEST_F(ShaderMath, EdgeLineMatchesTheCpp) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<glm::vec4> inputs;
  for (int i = 0; i < 20000; ++i) {
    glm::dvec2 a(3 * unit(random), 3 * unit(random)), b(3 * unit(random), 3 * unit(random));
    if (i % 6 == 0) a *= 1e-7, b *= 1e6;   // one endpoint near O, one far
    if (i % 6 == 1) b = a + 1e-4 * b;      // a short edge
    if (i % 6 == 2 && i % 12 == 2) b = a;  // no line
    inputs.emplace_back(a.x, a.y, b.x, b.y);
  }
  const std::vector<glm::vec4> shader = run(gpu::math_probe::edge_line, inputs, inputs.size());
  for (size_t i = 0; i < inputs.size(); ++i) {
    const glm::dvec2 a(inputs[i].x, inputs[i].y), b(inputs[i].z, inputs[i].w);
    ASSERT_EQ(shader[i].w == 1.0f, a != b) << i;
    if (a == b) continue;
    const EdgeLine expected = edge_line(a, b);
    const double size = glm::length(a) + glm::length(b);
    const double tolerance = 16 * kFloatEpsilon * size * (1 + size / glm::length(b - a));
    ASSERT_NEAR(shader[i].x, expected.d0, tolerance) << i;
    ASSERT_NEAR(shader[i].y, expected.a, tolerance) << i;
    ASSERT_NEAR(shader[i].z, expected.b, tolerance) << i;
  }
}

}  // namespace
}  // namespace wedge::viewer
