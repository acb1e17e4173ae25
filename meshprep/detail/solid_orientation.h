// Orientation of closed meshes by what they enclose, a test that still holds when the
// mesh self-intersects. CGAL's does_bound_a_volume and orient_to_bound_a_volume assume a
// mesh without self-intersections (their preconditions in CGAL 5.5's PMP), and multi-part
// CAD exports often break that: there they can report an inside-out part as sound.
//
// The rule used instead: split the mesh into connected components (faces that share a
// vertex); component C lies inside another component D when D's generalized winding
// number at a point of C is at least 1/2 in magnitude (the solid-angle sum of
// van Oosterom and Strackee, "The solid angle of a plane triangle", IEEE TBME 1983, which
// is defined for any closed surface, self-intersecting or not). A component nested in an
// even number of others must enclose positive signed volume, one nested in an odd number
// (a cavity) negative volume. This is what does_bound_a_volume decides for meshes without
// self-intersections, and it stays meaningful with them: the signed volume is the
// integral of the winding number, so an outward part has positive volume however its
// faces cross.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// One connected component of a mesh.
struct SolidComponent {
  std::vector<std::uint32_t> faces;
  /// The signed volume its triangles enclose (divergence theorem), cubic metres.
  double signed_volume = 0;
  /// Its area, square metres.
  double area = 0;
  /// How many other components enclose it; odd means it bounds a cavity.
  std::uint32_t nesting = 0;
  /// True when it encloses no volume to speak of (kFlatThickness): a sheet that repair
  /// closed into a zero-thickness slab, which has no outside to face.
  bool flat = false;
  /// True when flat, or when the sign of signed_volume is the one its nesting asks for.
  bool outward() const {
    return flat || (nesting % 2 == 0 ? signed_volume > 0 : signed_volume < 0);
  }
};

/// A component is flat when its mean thickness 3|V|/A is below this share of its box
/// diagonal, or below kFlatFloatUlps float ulps of its largest coordinate: rounding
/// noise, not a volume (a float-stored slab measures about 1e-8).
inline constexpr double kFlatThickness = 1e-6;
inline constexpr double kFlatFloatUlps = 4;

/// The nesting tests' work budget, in triangle visits of winding-number sums: this many
/// per triangle of the mesh, and never less than kNestingBudgetFloor. Real models use a
/// small share of it (a shell inside another costs 9 visits of the outer's triangles);
/// a soup of thousands of overlapping pieces would need minutes.
inline constexpr double kNestingBudgetPerTriangle = 64;
inline constexpr double kNestingBudgetFloor = 1 << 24;

/// The orientation analysis of a closed mesh.
struct SolidOrientation {
  std::vector<SolidComponent> components;
  /// False when the nesting tests would exceed their budget: then no component counts as
  /// nested, and each is outward by the sign of its own volume (linear time).
  bool nesting_tested = true;
  /// The total area of the triangles, square metres.
  double area = 0;
  /// The sum of the components' absolute signed volumes less twice the cavities', i.e.
  /// the volume the solid occupies, cubic metres.
  double volume = 0;
  /// True when every component is outward.
  bool outward() const;
};

/// Analyses `mesh`, whose faces must be consistently oriented within each component. The
/// result is a function of the mesh alone, the budget decision included.
SolidOrientation analyze_orientation(const TriangleMesh& mesh);

/// Reverses every component of `mesh` that is not outward; returns the faces reversed.
size_t orient_outward(TriangleMesh& mesh);

/// The generalized winding number of `mesh`'s faces `faces` at `point`: 1 inside a closed
/// outward surface, 0 outside, an integer for any closed surface (up to rounding).
double winding_number(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces,
                      const std::array<double, 3>& point);

}  // namespace wedge::meshprep
