#include "lutgen/methods.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "core/errors.h"
#include "lutgen/cap_edge_term.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/edge_line.h"
#include "lutgen/loop_coverage.h"
#include "lutgen/union_coverage.h"

namespace wedge {

namespace {

// Moving O by delta changes the covered fraction of the unit disk by at most 2 delta / pi
// (1.6e-4 here), while delta stays far above float rounding of light-frame coordinates.
constexpr double kTieBreakDelta = 1.0 / (1 << 12);
const glm::dvec2 kTieBreakOffset(kTieBreakDelta, kTieBreakDelta* kTieBreakDelta);

class ExactEdgeTerm final : public EdgeTerm {
 public:
  std::string name() const override { return "exact"; }
  bool needs_tie_break() const override { return false; }
  double evaluate(glm::dvec2 a, glm::dvec2 b, const CommonPlaneFrame&) const override {
    return perturbed_edge_term(disk_, a, b);
  }

 private:
  DiskLight disk_;
};

class SolidAngleEdgeTerm final : public EdgeTerm {
 public:
  std::string name() const override { return "solid"; }
  bool needs_tie_break() const override { return false; }
  double evaluate(glm::dvec2 a, glm::dvec2 b, const CommonPlaneFrame& frame) const override {
    return perturbed_edge_term(CapLight(frame.rho / frame.distance), a, b);
  }
};

// A shader's analytic form: a closed form in float, with no special cases beyond the
// d0 >= 1 branch a shader needs anyway; kSolidAngle selects the cap over the disk.
template <bool kSolidAngle>
class AluEdgeTerm final : public EdgeTerm {
 public:
  std::string name() const override { return kSolidAngle ? "solid-alu" : "alu"; }
  double evaluate(glm::dvec2 a, glm::dvec2 b, const CommonPlaneFrame& frame) const override {
    const glm::vec2 fa(a), fb(b);
    const glm::vec2 delta = fb - fa;
    const float length = glm::length(delta);
    if (!(length > 0)) return 0.0;
    const glm::vec2 direction = delta / length;
    const float d0 = std::abs(fa.x * direction.y - fa.y * direction.x);
    const float pa = glm::dot(fa, direction), pb = glm::dot(fb, direction);
    if constexpr (kSolidAngle) {
      return cap_edge_term(d0, pa, pb, static_cast<float>(frame.rho / frame.distance));
    } else {
      return disk_edge_term(d0, pa, pb);
    }
  }
};

class TableEdgeTerm final : public EdgeTerm {
 public:
  TableEdgeTerm(LoadedTable table, std::string name)
      : table_(std::move(table)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  double evaluate(glm::dvec2 a, glm::dvec2 b, const CommonPlaneFrame&) const override {
    if (a == b) return 0.0;
    const EdgeLine line = edge_line(a, b);
    if (line.d0 >= 1) return 0.0;  // the edge's plane misses the light: a shader branches here
    if (const auto* sphere = std::get_if<Sphere3dTable>(&table_.table)) {
      return sphere->lookup(line.d0, std::abs(line.a), std::abs(line.b), line.a * line.b > 0);
    }
    // ama4d: clip the endpoints to the disk along the line first, as the AMA shader does.
    const double h = std::sqrt(1 - line.d0 * line.d0);
    const glm::dvec2 a_clipped = line.foot + std::clamp(line.a, -h, h) * line.direction;
    const glm::dvec2 b_clipped = line.foot + std::clamp(line.b, -h, h) * line.direction;
    return std::get<Ama4dTable>(table_.table).lookup(a_clipped, b_clipped);
  }

 private:
  LoadedTable table_;
  std::string name_;
};

}  // namespace

std::unique_ptr<EdgeTerm> make_exact_edge_term() { return std::make_unique<ExactEdgeTerm>(); }

std::unique_ptr<EdgeTerm> make_alu_edge_term() { return std::make_unique<AluEdgeTerm<false>>(); }

std::unique_ptr<EdgeTerm> make_solid_angle_edge_term() {
  return std::make_unique<SolidAngleEdgeTerm>();
}

std::unique_ptr<EdgeTerm> make_solid_angle_alu_edge_term() {
  return std::make_unique<AluEdgeTerm<true>>();
}

std::unique_ptr<EdgeTerm> make_table_edge_term(LoadedTable table, std::string name) {
  const bool sphere = std::holds_alternative<Sphere3dTable>(table.table);
  const auto* ama = std::get_if<Ama4dTable>(&table.table);
  if (!sphere && !(ama && ama->light == "disk")) {
    throw InputError(table.file.string() +
                     ": attribute wedge.kind/wedge.light: compare needs a "
                     "sphere-light table (sphere3d, or ama4d with light disk), found " +
                     table.image.attributes.kind + " with light " + table.image.attributes.light);
  }
  return std::make_unique<TableEdgeTerm>(std::move(table), std::move(name));
}

std::unique_ptr<EdgeTerm> make_table_edge_term(AnyTable table, std::string name) {
  LoadedTable loaded;
  loaded.file = name;
  loaded.table = std::move(table);
  return make_table_edge_term(std::move(loaded), std::move(name));
}

CoverageEstimator::CoverageEstimator(Projection projection, const EdgeTerm& edge_term,
                                     Combination combination)
    : projection_(projection), edge_term_(edge_term), combination_(combination) {}

std::string CoverageEstimator::name() const {
  if (combination_ == Combination::exact_union)
    return edge_term_.name() == "exact" ? "common-union" : "common-union-" + edge_term_.name();
  return (projection_ == Projection::common_plane ? "common-" : "thesis-") + edge_term_.name();
}

double CoverageEstimator::visible_fraction(const Scene& scene, glm::dvec3 receiver) const {
  const auto frame = common_plane_frame(receiver, scene.light);
  if (!frame) return 1.0;  // inside the light
  double coverage = 0;
  // A shader cannot take one-sided limits, so it moves O off every exact tie by a fixed
  // (delta, delta^2) in the light frame: the numeric twin of the symbolic perturbation,
  // costing at most 2 delta / pi in coverage. The thesis projection needs it whatever the
  // edge term, since its per-edge lightPlane cannot carry the symbolic perturbation; it
  // sees the same shift as a moved light centre.
  const bool tie_break = projection_ == Projection::thesis || edge_term_.needs_tie_break();
  SphereLight light = scene.light;
  if (tie_break)
    light.center += frame->rho * (kTieBreakOffset.x * frame->u + kTieBreakOffset.y * frame->v);
  std::vector<Polygon2> projected_loops;  // for the exact union
  const auto add_loop = [&](const Loop3& loop) {
    const Loop3 clipped = clip_in_front(*frame, loop);
    if (clipped.size() < 3) return;
    Polygon2 projected = project_to_common_plane(*frame, clipped);
    if (tie_break) {
      for (glm::dvec2& vertex : projected) vertex -= kTieBreakOffset;
    }
    if (combination_ == Combination::exact_union) {
      projected_loops.push_back(std::move(projected));
    } else if (projection_ == Projection::common_plane) {
      coverage += loop_coverage(projected, [&](size_t, glm::dvec2 a, glm::dvec2 b) {
        return edge_term_.evaluate(a, b, *frame);
      });
    } else {
      coverage += loop_coverage(projected, [&](size_t i, glm::dvec2, glm::dvec2) {
        const ThesisEdge edge =
            project_thesis_edge(receiver, light, clipped[i], clipped[(i + 1) % clipped.size()]);
        const auto [a, b] = thesis_edge_segment(edge);
        return edge_term_.evaluate(a, b, *frame);
      });
    }
  };
  for (const Loop3& loop : scene.loops) add_loop(loop);
  // A closed mesh's faces turned towards the receiver cover its projection; as loops their
  // shared edges cancel exactly (opposite sides, equal E), leaving its silhouette.
  for (const Triangle& t : scene.mesh_triangles) {
    if (glm::dot(glm::cross(t.b - t.a, t.c - t.a), receiver - t.a) > 0) add_loop({t.a, t.b, t.c});
  }
  if (combination_ == Combination::exact_union) {
    coverage = union_coverage(projected_loops, [&](size_t, glm::dvec2 a, glm::dvec2 b) {
      return edge_term_.evaluate(a, b, *frame);
    });
  }
  // The wedge methods' additive rule over loops (docs/scenes.md section 7), or the union's
  // coverage, in [0, 1] up to rounding.
  return 1.0 - std::clamp(coverage, 0.0, 1.0);
}

}  // namespace wedge
