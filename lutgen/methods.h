// The shadow methods `lutgen compare` evaluates: a projection (common plane or the
// thesis's lightPlane) paired with a per-edge term (exact, the shader's float ALU form,
// or a baked table). Like RenderPark's plug-ins, each is one object behind one interface,
// evaluated on the same scenes against the same ground truth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lutgen/scene.h"
#include "lutgen/table_file.h"

namespace wedge {

/// Per-edge term in a unit-disk light frame: E for the segment from a to b.
class EdgeTerm {
 public:
  virtual ~EdgeTerm() = default;
  /// Short name used in method names: `exact`, `alu`, or the table's file stem.
  virtual std::string name() const = 0;
  /// E(a, b) for the light seen through the unit disk of `frame`, O at the origin.
  virtual double evaluate(glm::dvec2 a, glm::dvec2 b, const CommonPlaneFrame& frame) const = 0;
  /// True for terms evaluated as a shader would (ALU, tables): they cannot take the
  /// one-sided limits at exact ties, so the method moves O by a fixed 2^-12 (1, 2^-12)
  /// in the light frame first. The exact term needs no such shift with the common plane.
  virtual bool needs_tie_break() const { return true; }
};

/// The closed form, with the symbolically perturbed limits at exact ties.
std::unique_ptr<EdgeTerm> make_exact_edge_term();
/// The closed form in single precision, as a shader's arithmetic evaluates it.
std::unique_ptr<EdgeTerm> make_alu_edge_term();
/// The closed form in solid angle (cap_edge_term.h), with the perturbed limits: `solid`.
std::unique_ptr<EdgeTerm> make_solid_angle_edge_term();
/// The solid-angle closed form in single precision: `solid-alu`.
std::unique_ptr<EdgeTerm> make_solid_angle_alu_edge_term();
/// A baked disk table (sphere3d, or ama4d with light `disk`), looked up as a GPU would.
/// Throws InputError for a table that is not for a sphere light.
std::unique_ptr<EdgeTerm> make_table_edge_term(LoadedTable table, std::string name);
/// The same for a table baked in memory.
std::unique_ptr<EdgeTerm> make_table_edge_term(AnyTable table, std::string name);

/// Which projection a method uses (docs/coverage.md section 6).
enum class Projection { common_plane, thesis };

/// How a method combines the loops' coverages: the wedge methods' sum, clamped
/// (docs/scenes.md section 7), or the exact union of the projected loops (the
/// `common-union`, lutgen/union_coverage.h), which counts no overlap twice.
enum class Combination { additive, exact_union };

/// A projection plus an edge term: the visible fraction at a receiver point, on the CPU.
/// (The viewer's GPU methods are viewer::ShadowMethod; `lutgen compare` evaluates these.)
class CoverageEstimator {
 public:
  /// Combines `projection` with `edge_term` (not owned; must outlive the method), the
  /// loops combined by `combination` (exact_union needs the common plane).
  CoverageEstimator(Projection projection, const EdgeTerm& edge_term,
                    Combination combination = Combination::additive);
  /// `common-<term>` or `thesis-<term>`; `common-union` for the exact union with the
  /// exact term, `common-union-<term>` with another.
  std::string name() const;
  /// The projection it uses.
  Projection projection() const { return projection_; }
  /// The per-edge term it uses.
  const EdgeTerm& edge_term() const { return edge_term_; }
  /// How it combines the loops.
  Combination combination() const { return combination_; }
  /// 1 - clamp(sum over loops of C(P), 0, 1). Signs and [O inside P] always come from the
  /// common-plane polygon under the symbolic perturbation, so both projections share one
  /// consistent classification; the thesis projection changes only the E magnitudes.
  /// Shader-style terms and the thesis projection first shift O off exact ties (see
  /// EdgeTerm::needs_tie_break).
  double visible_fraction(const Scene& scene, glm::dvec3 receiver) const;

 private:
  Projection projection_;
  const EdgeTerm& edge_term_;
  Combination combination_;
};

}  // namespace wedge
