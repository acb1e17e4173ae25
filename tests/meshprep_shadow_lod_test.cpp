// Shadow LOD (meshprep/shadow_lod.h, lod_tolerance.h): the tolerance rule against its
// closed form, and proxies that are closed, outward, smaller, within their tolerance of
// the render surface and inside it, proven with CGAL's Side_of_triangle_mesh on dense
// samples of the render surface (a lit render face inside the proxy would shadow itself).
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/geometry.h"
#include "formats/adjacency.h"
#include "formats/mesh_import.h"
#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/lazy_collapse.h"
#include "meshprep/proxy_checks.h"
#include "meshprep/repair.h"
#include "meshprep/self_shadow.h"
#include "meshprep/shadow_lod.h"
#include "meshprep/silhouette.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

// Rounding slack of points computed on a face: 1e-9 m, far below any tolerance.
constexpr double kSlack = 1e-9;

// The largest distance from `points` to the surface of `mesh`, by CGAL's AABB tree.
double largest_distance(const TriangleMesh& mesh,
                        const std::vector<std::array<double, 3>>& points) {
  const SurfaceMesh surface = halfedge_mesh(mesh);
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(surface).first,
                                                             faces(surface).second, surface);
  double largest = 0;
  for (const auto& p : points)
    largest = std::max(largest, std::sqrt(tree.squared_distance(Point(p[0], p[1], p[2]))));
  return largest;
}

void expect_sound_proxy(const TriangleMesh& full, const ShadowProxy& proxy, double tolerance) {
  const ClosureCheck check = check_closure(proxy.mesh, true);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.polygon_mesh);
  EXPECT_TRUE(check.bounds_volume);
  EXPECT_EQ(check.self_intersections, 0u);
  const std::vector<std::array<double, 3>> samples = surface_samples(full, 6);
  EXPECT_EQ(points_inside(proxy.mesh, samples, kProxySlack * box_diagonal(full)), 0u)
      << "render surface inside the proxy";
  const double sink = kProxyDepthMargin * box_diagonal(full);
  EXPECT_LE(largest_distance(proxy.mesh, full.positions), tolerance + sink * (1 + 1e-6));
}

TEST(ShadowLodTolerance, FollowsThePenumbraBound) {
  // A light of radius 0.5 at height 5 over a ground box whose top is y = 0.
  const LodTolerance field =
      LodTolerance::from_lights({{{0, 5, 0}, 0.5}}, {Aabb{{-10, -1, -10}, {10, 0, 10}}}, 0.1);
  // e 2 R g / (g + d_o), e = epsilon sqrt(d_o / g) for a receiver nearer than d_o: at
  // height 1, g = 1 and d_o = 4.
  EXPECT_NEAR(field.at({0, 1, 0}), 0.1 * std::sqrt(4.0) * 2 * 0.5 * 1 / (1 + 4), 1e-12);
  const double d_o = std::sqrt(9 + 9 + 16);
  EXPECT_NEAR(field.at({3, 2, 4}), 0.1 * std::sqrt(d_o / 2) * 2 * 0.5 * 2 / (2 + d_o), 1e-12);
  // e is at most 1/4, however narrow the penumbra (sqrt(d_o / g) = 22 here).
  EXPECT_NEAR(field.at({0, 0.01, 0}), 0.25 * 2 * 0.5 * 0.01 / (0.01 + 4.99), 1e-12);
  EXPECT_EQ(field.at({0, 0, 0}), 0) << "contact shadows forgive nothing";
  EXPECT_EQ(LodTolerance::from_lights({{{0, 0, 0}, 0.5}}, {Aabb{{-1, -1, -1}, {1, 0, 1}}}, 0.1)
                .at({0, 0, 0}),
            0)
      << "a light on the receiver, at the point";
  // A receiver farther behind than the light is in front: e = epsilon.
  EXPECT_NEAR(field.at({0, 3, 0}), 0.1 * 2 * 0.5 * 3 / (3 + 2), 1e-12);
  // No other mesh: far receivers forgive 2 R epsilon.
  EXPECT_NEAR(LodTolerance::from_lights({{{0, 5, 0}, 0.5}}, {}, 0.1).at({0, 1, 0}), 0.1, 1e-12);
  // The smallest over the lights.
  const LodTolerance two = LodTolerance::from_lights({{{0, 5, 0}, 0.5}, {{0, 2, 0}, 0.1}}, {}, 0.1);
  EXPECT_NEAR(two.at({0, 1, 0}), 0.02, 1e-12);
  EXPECT_EQ(LodTolerance::from_lights({}, {}, 0.1).at({0, 1, 0}), 0) << "no light, no LOD";
  EXPECT_EQ(LodTolerance::uniform(0.03).at({7, 8, 9}), 0.03);
}

// A caster's key sees only the boxes that can be nearest to it: on a 16 x 16 grid of
// unit boxes over a ground, a box keeps its neighbours and the ground, drops the far
// ones, and the tolerance at every point of a grid over the box is the same either way.
TEST(ShadowLodTolerance, FarBoxesNeverNearestAreLeftOut) {
  std::vector<Aabb> others{Aabb{{-40, -1, -40}, {40, 0, 40}}};
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      if (i != 5 || j != 7)
        others.push_back(Aabb{{2.0 * i, 0.5, 2.0 * j}, {2.0 * i + 1, 1.5, 2.0 * j + 1}});
  const Aabb own{{10, 0.5, 14}, {11, 1.5, 15}};
  const std::vector<Aabb> near = boxes_that_can_be_nearest(own, others);
  EXPECT_LT(near.size(), 12u);
  EXPECT_GT(near.size(), 4u) << "the ground and the four neighbours";
  const std::vector<LodLight> lights{{{3, 9, 2}, 0.5}};
  const LodTolerance all = LodTolerance::from_lights(lights, others, 0.1);
  const LodTolerance kept = LodTolerance::from_lights(lights, near, 0.1);
  for (int x = 0; x <= 4; ++x)
    for (int y = 0; y <= 4; ++y)
      for (int z = 0; z <= 4; ++z) {
        const std::array<double, 3> p{10 + x / 4.0, 0.5 + y / 4.0, 14 + z / 4.0};
        EXPECT_EQ(all.at(p), kept.at(p)) << p[0] << " " << p[1] << " " << p[2];
      }
}

TEST(ShadowLodTolerance, ParsesTheFlag) {
  EXPECT_EQ(parse_shadow_lod("off").mode, ShadowLod::Mode::off);
  EXPECT_EQ(parse_shadow_lod("auto").mode, ShadowLod::Mode::automatic);
  const ShadowLod fixed = parse_shadow_lod("0.025");
  EXPECT_EQ(fixed.mode, ShadowLod::Mode::fixed);
  EXPECT_EQ(fixed.metres, 0.025);
  for (const char* bad : {"", "0", "-1", "2cm", "nan", "inf", "Auto"})
    EXPECT_THROW(parse_shadow_lod(bad), UsageError) << bad;
}

// The collapse's own point-to-triangle distance (core/geometry.h) against CGAL's, over
// random points about random triangles, slivers, needles and points of zero area, so
// every Voronoi region and the degenerate fallback are reached.
TEST(ShadowLodDistance, PointToTriangleMatchesCgal) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  const auto point = [&] {
    return glm::dvec3(coordinate(random), coordinate(random), coordinate(random));
  };
  const auto as_point = [](const glm::dvec3& p) { return Point(p.x, p.y, p.z); };
  for (int shape = 0; shape < 4; ++shape)
    for (int trial = 0; trial < 5000; ++trial) {
      glm::dvec3 a = point(), b = point(), c = point();
      if (shape == 1) c = a + 0.3 * (b - a);   // collinear: zero area
      if (shape == 2) b = c = a;               // a point
      if (shape == 3) c = b + 1e-9 * point();  // a needle
      const glm::dvec3 p = point();
      const double ours = squared_distance_to_triangle(p, a, b, c);
      const double theirs = CGAL::to_double(CGAL::squared_distance(
          as_point(p), Kernel::Triangle_3(as_point(a), as_point(b), as_point(c))));
      // A needle 1e-9 wide is measured as its sides: up to 1e-9 nearer.
      const double slack = shape == 3 ? 4e-9 : 1e-12 + 1e-9 * theirs;
      ASSERT_NEAR(ours, theirs, slack) << "shape " << shape << " trial " << trial;
    }
}

// The lazy collapse loop (detail/lazy_collapse.h) under a plain policy: edges shorter than
// 0.3 collapse to their midpoints. Each collapse takes one vertex, three edges and two
// faces, the mesh stays a closed 2-manifold of the sphere's Euler characteristic, and no
// edge shorter than 0.3 is left that CGAL's tests would let collapse.
struct ShortEdges {
  static constexpr double kLongest = 0.3;
  mutable size_t updates = 0;
  template <typename Points>
  void initialize(const SurfaceMesh&, Points, const Kernel&) const {}
  template <typename Profile>
  void update_after_collapse(const Profile&, SurfaceMesh::Vertex_index) const {
    ++updates;
  }
  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile) const {
    return CGAL::midpoint(profile.p0(), profile.p1());
  }
  template <typename Profile>
  boost::optional<double> operator()(const Profile& profile, const boost::optional<Point>&) const {
    const double length2 = CGAL::squared_distance(profile.p0(), profile.p1());
    if (length2 > kLongest * kLongest) return boost::none;
    return length2;
  }
};

TEST(LazyCollapse, KeepsAClosedManifoldAndCollapsesEveryShortEdgeItMay) {
  SurfaceMesh mesh = halfedge_mesh(testing::sphere_mesh({0, 0, 0}, 1, 24, 48));
  const auto vertices = mesh.number_of_vertices(), edges = mesh.number_of_edges(),
             faces = mesh.number_of_faces();
  const ShortEdges policy;
  size_t reported = 0;
  const auto pass = [](const auto&, const boost::optional<Point>& placement) { return placement; };
  const size_t collapses = collapse_lazily(mesh, policy, pass, [&](auto) { ++reported; });
  ASSERT_GT(collapses, 100u);
  EXPECT_EQ(reported, collapses);
  EXPECT_EQ(policy.updates, collapses);
  EXPECT_EQ(mesh.number_of_vertices(), vertices - collapses);
  EXPECT_EQ(mesh.number_of_edges(), edges - 3 * collapses);
  EXPECT_EQ(mesh.number_of_faces(), faces - 2 * collapses);
  mesh.collect_garbage();
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
  EXPECT_TRUE(CGAL::is_closed(mesh));
  EXPECT_EQ(static_cast<long>(mesh.number_of_vertices()) -
                static_cast<long>(mesh.number_of_edges()) +
                static_cast<long>(mesh.number_of_faces()),
            2);
  // What is left short, CGAL's own tests refuse.
  using Profile = lazy_collapse_detail::Profile;
  for (const auto e : mesh.edges()) {
    const Profile profile(mesh.halfedge(e), mesh, Kernel(), get(CGAL::vertex_index, mesh),
                          mesh.points(), get(CGAL::halfedge_index, mesh), false);
    if (!policy(profile, boost::none)) continue;
    const Point middle = CGAL::midpoint(profile.p0(), profile.p1());
    EXPECT_FALSE(lazy_collapse_detail::topologically_valid(mesh, profile) &&
                 lazy_collapse_detail::geometrically_valid(mesh, profile, middle))
        << "edge " << e.idx() << " could still collapse";
  }
}

TEST(ShadowLodContainment, CountsPointsStrictlyInsideACube) {
  const TriangleMesh cube = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(points_inside(cube,
                          {{0.5, 0.5, 0.5},
                           {0.1, 0.9, 0.2},
                           {1.5, 0.5, 0.5},
                           {0.5, 1, 0.5},
                           {0, 0, 0},
                           {-0.1, 0.5, 0.5}},
                          kSlack),
            2u);
  EXPECT_EQ(points_inside(cube, {{0.5, 0.5, 0.5}, {0.05, 0.5, 0.5}}, 0.1), 1u)
      << "within the slack of the surface";
  // Samples lie on the surface: none strictly inside; 6 per face plus the vertices.
  const auto samples = surface_samples(cube, 6);
  EXPECT_EQ(samples.size(), cube.positions.size() + 6 * cube.triangles.size());
  EXPECT_EQ(points_inside(cube, samples, kSlack), 0u);
  for (const auto& p : samples) {
    const double to_face = std::min({p[0], 1 - p[0], p[1], 1 - p[1], p[2], 1 - p[2]});
    EXPECT_NEAR(to_face, 0, 1e-12);
  }
}

TEST(ShadowLod, ADenseSphereShrinksInsideItselfWithinTheTolerance) {
  // A unit sphere of 6336 triangles: chords of 0.05 m sag 3e-4 m, so a 1 cm tolerance
  // leaves room for far fewer.
  const TriangleMesh sphere = repair_mesh(testing::sphere_mesh({0, 0, 0}, 1, 48, 66)).mesh;
  const ShadowProxy proxy = simplify_inside(sphere, LodTolerance::uniform(0.01));
  EXPECT_LT(proxy.mesh.triangles.size() * 5, sphere.triangles.size());
  EXPECT_EQ(proxy.min_tolerance, 0.01);
  EXPECT_EQ(proxy.max_tolerance, 0.01);
  expect_sound_proxy(sphere, proxy, 0.01);
}

TEST(ShadowLod, ATorusSaddleStaysInsideToo) {
  // The inner half of a torus is saddle-shaped: there an endpoint collapse would poke
  // out, and only an inward placement keeps the proxy inside.
  const TriangleMesh torus = testing::torus_mesh(1, 0.35, 96, 40);
  const ShadowProxy proxy = simplify_inside(torus, LodTolerance::uniform(0.01));
  EXPECT_LT(proxy.mesh.triangles.size() * 2, torus.triangles.size());
  expect_sound_proxy(torus, proxy, 0.01);
}

// Facing kept from the light: a torus lit from above keeps its two silhouette loops (the
// terminators at the outer and inner equators) give or take a few, and with fewer edges.
// Left free, the inner hull tilted faces across the terminator into islands: hundreds of
// tiny loops, more edges than the full mesh.
TEST(ShadowLod, AProxyKeepsItsFacingFromTheLights) {
  const TriangleMesh torus = testing::torus_mesh(1, 0.35, 160, 64);
  const std::array<double, 3> light{0.2, 6, 0.1};
  const ShadowProxy proxy = simplify_inside(torus, LodTolerance::uniform(0.01, {{light, 0.5}}));
  const Silhouette full = find_silhouette(torus, build_adjacency(torus, "torus"), light);
  const Silhouette coarse =
      find_silhouette(proxy.mesh, build_adjacency(proxy.mesh, "proxy"), light);
  const auto edges = [](const Silhouette& s) {
    size_t n = 0;
    for (const auto& loop : s.loops) n += loop.edges.size();
    return n;
  };
  EXPECT_LT(proxy.mesh.triangles.size() * 2, torus.triangles.size());
  // Every collapse and the sink keep each face's facing, so no island of small loops is
  // cut out of the terminator (the sink once turned edge-on faces: the 1M-triangle torus
  // had 31 loops for the full mesh's 2).
  EXPECT_EQ(coarse.loops.size(), full.loops.size());
  EXPECT_LT(edges(coarse), edges(full));
}

TEST(ShadowLod, ZeroToleranceKeepsTheMesh) {
  const TriangleMesh sphere = testing::sphere_mesh({0, 0, 0}, 1, 12, 16);
  const ShadowProxy proxy = simplify_inside(sphere, LodTolerance::uniform(0));
  EXPECT_EQ(proxy.collapses, 0u);
  EXPECT_EQ(proxy.mesh.triangles, sphere.triangles);
}

TEST(ShadowLod, AVaryingToleranceKeepsDetailWhereItIsSmall) {
  // Contact at y = -1: a ground box just under the sphere, a light high above.
  const TriangleMesh sphere = repair_mesh(testing::sphere_mesh({0, 0, 0}, 1, 48, 66)).mesh;
  const LodTolerance field =
      LodTolerance::from_lights({{{0, 6, 0}, 0.5}}, {Aabb{{-5, -2, -5}, {5, -1, 5}}}, 0.1);
  const ShadowProxy proxy = simplify_inside(sphere, field);
  EXPECT_LT(proxy.mesh.triangles.size() * 2, sphere.triangles.size());
  expect_sound_proxy(sphere, proxy, proxy.max_tolerance);
  // Every render vertex keeps its own tolerance, the ones near the contact the tightest.
  const SurfaceMesh surface = halfedge_mesh(proxy.mesh);
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(surface).first,
                                                             faces(surface).second, surface);
  const double sink = kProxyDepthMargin * box_diagonal(sphere) * (1 + 1e-6);
  for (const auto& p : sphere.positions)
    EXPECT_LE(std::sqrt(tree.squared_distance(Point(p[0], p[1], p[2]))), field.at(p) + sink);
}

TEST(ShadowLod, TheCastersShadowOnItselfTightensItsTolerance) {
  // One caster of two solids, a sphere 0.2 m over a plate, under a light; no other mesh.
  TriangleMesh caster = repair_mesh(testing::sphere_mesh({0, 1.2, 0}, 1, 48, 66)).mesh;
  const TriangleMesh plate = testing::box_mesh({-3, -0.3, -3}, {3, 0, 3});
  const auto offset = static_cast<std::uint32_t>(caster.positions.size());
  caster.positions.insert(caster.positions.end(), plate.positions.begin(), plate.positions.end());
  for (const auto& t : plate.triangles)
    caster.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const LodTolerance field = LodTolerance::from_lights({{{0, 6, 0}, 0.5}}, {}, 0.1);
  const ShadowProxy proxy = simplify_inside(caster, field);
  EXPECT_LT(proxy.mesh.triangles.size() * 2, caster.triangles.size());
  expect_sound_proxy(caster, proxy, proxy.max_tolerance);
  // The plate receives the whole sphere's shadow: every sphere vertex has less than half
  // of the 0.1 m that nothing else would bound, and lies within its own tolerance.
  const std::vector<double> gaps = self_shadow_gaps(caster, field.lights());
  const SurfaceMesh surface = halfedge_mesh(proxy.mesh);
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(surface).first,
                                                             faces(surface).second, surface);
  const double sink = kProxyDepthMargin * box_diagonal(caster) * (1 + 1e-6);
  for (size_t v = 0; v < offset; ++v) {
    const auto& p = caster.positions[v];
    const double allowed = field.at(p, std::span(gaps).subspan(v, 1));
    EXPECT_LT(allowed, 0.5 * field.at(p));
    EXPECT_LE(std::sqrt(tree.squared_distance(Point(p[0], p[1], p[2]))), allowed + sink);
  }
}

}  // namespace
}  // namespace wedge::meshprep
