#include "lutgen/fused_coverage.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <glm/geometric.hpp>
#include <map>
#include <optional>

#include "core/disjoint_sets.h"
#include "core/errors.h"
#include "lutgen/light_samples.h"
#include "lutgen/light_shape.h"
#include "lutgen/loop_coverage.h"

namespace wedge {

namespace {

int sign_of(double value) { return (value > 0) - (value < 0); }

glm::dvec3 newell_normal(const Loop3& loop) {
  glm::dvec3 normal(0.0);
  for (size_t i = 0, n = loop.size(); i < n; ++i) normal += glm::cross(loop[i], loop[(i + 1) % n]);
  return normal;
}

// A planar loop as a caster: its boundary edges are open, each with a point on the inner
// side (left of the edge, turning about the Newell normal).
FusedCaster loop_caster(const Loop3& loop) {
  FusedCaster caster;
  caster.faces = {loop};
  const glm::dvec3 normal = newell_normal(loop);
  for (size_t i = 0, n = loop.size(); i < n; ++i) {
    FusedEdge edge;
    edge.a = loop[i];
    edge.b = loop[(i + 1) % n];
    edge.open = true;
    edge.witness[0] = 0.5 * (edge.a + edge.b) + glm::cross(normal, edge.b - edge.a);
    caster.edges.push_back(edge);
  }
  // A simple planar polygon projects to a simple polygon (or to nothing, edge-on) from
  // every point: one layer, convex or not.
  caster.one_layer = true;
  return caster;
}

std::string at_vertex(const std::vector<glm::dvec3>& vertices, std::uint32_t v) {
  return "(" + std::to_string(vertices[v].x) + ", " + std::to_string(vertices[v].y) + ", " +
         std::to_string(vertices[v].z) + ")";
}

// The vertex of triangle `t` opposite its edge a -> b, or none when t has no such edge.
std::optional<std::uint32_t> opposite(const std::array<std::uint32_t, 3>& t, std::uint32_t a,
                                      std::uint32_t b) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == a && t[(k + 1) % 3] == b) return t[(k + 2) % 3];
  return std::nullopt;
}

}  // namespace

std::vector<MeshEdge> mesh_edges_by_index(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  // Directed edge (from, to) -> the triangle that runs it.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = triangles[t][k], to = triangles[t][(k + 1) % 3];
      if (!directed.emplace(std::pair(from, to), t).second)
        throw InputError("mesh edge at " + at_vertex(vertices, from) +
                         " runs the same way in two faces: the meshes must be consistently "
                         "oriented 2-manifolds");
    }
  std::vector<MeshEdge> edges;
  for (const auto& [key, face] : directed) {
    const auto twin = directed.find({key.second, key.first});
    if (twin == directed.end())
      throw InputError("mesh edge at " + at_vertex(vertices, key.first) +
                       " has one face: the meshes must be closed");
    if (key.first < key.second) edges.push_back({key.first, key.second, face, twin->second});
  }
  return edges;
}

std::vector<FusedCaster> fused_mesh_casters(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles,
    const std::vector<MeshEdge>& edges) {
  DisjointSets components(triangles.size());  // faces joined by their edges
  std::vector<FusedEdge> fused(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const MeshEdge& e = edges[i];
    const auto witness = [&](std::uint32_t face, std::uint32_t from, std::uint32_t to) {
      const std::optional<std::uint32_t> third =
          face < triangles.size() ? opposite(triangles[face], from, to) : std::nullopt;
      if (!third)
        throw InputError("mesh edge at " + at_vertex(vertices, e.a) + " names face " +
                         std::to_string(face) + ", which does not run it");
      return vertices[*third];
    };
    fused[i].a = vertices[e.a];
    fused[i].b = vertices[e.b];
    fused[i].open = e.face_ba == kNoMeshFace;
    // An open edge's one face lies on its inner side, in its plane (a loop's rule); it
    // is its witness from both sides, so that the viewer's two-face test sees a fin.
    const glm::dvec3 front = witness(e.face_ab, e.a, e.b);
    fused[i].witness = {front, fused[i].open ? front : witness(e.face_ba, e.b, e.a)};
    if (!fused[i].open) components.join(e.face_ab, e.face_ba);
  }
  std::map<size_t, size_t> caster_of_root;
  std::vector<FusedCaster> casters;
  const auto caster_of = [&](size_t triangle) -> FusedCaster& {
    const auto [it, added] =
        caster_of_root.emplace(components.find(std::uint32_t(triangle)), casters.size());
    if (added) {
      casters.emplace_back();
      casters.back().mesh = true;
      casters.back().one_layer = true;
    }
    return casters[it->second];
  };
  // A pinch (one position under two vertex indices of a component, as repair splits a
  // non-manifold vertex or edge) touches the surface to itself: it is not embedded, so
  // the convexity test below proves nothing for it (two cubes pinched along an edge can
  // pass it at every edge).
  std::map<std::pair<size_t, std::array<double, 3>>, std::uint32_t> index_at;
  for (size_t t = 0; t < triangles.size(); ++t) {
    FusedCaster& caster = caster_of(t);
    for (const std::uint32_t v : triangles[t]) {
      const auto [it, added] = index_at.emplace(
          std::pair(components.find(std::uint32_t(t)),
                    std::array<double, 3>{vertices[v].x, vertices[v].y, vertices[v].z}),
          v);
      if (!added && it->second != v) caster.one_layer = false;
    }
    caster.faces.push_back(
        {vertices[triangles[t][0]], vertices[triangles[t][1]], vertices[triangles[t][2]]});
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    FusedCaster& caster = caster_of(edges[i].face_ab);
    const FusedEdge& e = fused[i];
    caster.edges.push_back(e);
    // A surface with a border has no inside to be convex about.
    if (e.open) {
      caster.one_layer = false;
      continue;
    }
    // A closed, connected, embedded surface that is locally convex at every edge bounds a
    // convex solid (Tietze's theorem): the face b -> a must not rise above the plane of
    // a -> b.
    const glm::dvec3 normal = glm::cross(e.b - e.a, e.witness[0] - e.a);
    const double scale = glm::length(normal) * glm::length(e.witness[1] - e.a);
    if (glm::dot(normal, e.witness[1] - e.a) > 1e-9 * scale) caster.one_layer = false;
  }
  return casters;
}

namespace {

// The face normal (not normalized) of face `face` of a mesh edge: (a, b, w0) or (b, a, w1).
glm::dvec3 face_normal(const FusedEdge& edge, int face) {
  return face == 0 ? glm::cross(edge.b - edge.a, edge.witness[0] - edge.a)
                   : glm::cross(edge.a - edge.b, edge.witness[1] - edge.b);
}

// Sign of orient(O', s, q) for the perturbed centre O' = (eps, eps^2) of loop_coverage.h:
// cross(s, q) + eps (s.y - q.y) + eps^2 (q.x - s.x), first non-zero coefficient, so a vertex
// projected exactly onto O (a tie the scenes contain on purpose) is classified as the
// inside test classifies it.
int perturbed_orient(glm::dvec2 s, glm::dvec2 q) {
  if (const int side = sign_of(cross(s, q))) return side;
  if (const int side = sign_of(s.y - q.y)) return side;
  return sign_of(q.x - s.x);
}

// Whether segment O' -> s crosses the projected edge A -> B, for O' on side `centre_side`
// of the edge's line (perturbed_side): s strictly beyond the line, and A and B on opposite
// sides of the line through O' and s.
bool crosses_towards(glm::dvec2 a, glm::dvec2 b, int centre_side, glm::dvec2 s) {
  const int sample_side = sign_of(cross(b - a, s - a));
  if (sample_side == 0 || sample_side == centre_side) return false;
  return perturbed_orient(s, a) != perturbed_orient(s, b);
}

}  // namespace

std::vector<FusedCaster> fused_casters(const Scene& scene) {
  std::vector<FusedCaster> casters;
  for (const Loop3& loop : scene.loops) casters.push_back(loop_caster(loop));
  std::vector<FusedCaster> meshes =
      fused_mesh_casters(scene.mesh_vertices, scene.mesh_corners,
                         mesh_edges_by_index(scene.mesh_vertices, scene.mesh_corners));
  casters.insert(casters.end(), std::make_move_iterator(meshes.begin()),
                 std::make_move_iterator(meshes.end()));
  return casters;
}

int front_faces(const FusedEdge& edge, glm::dvec3 x) {
  if (edge.open) return 1;
  int faces = 0;
  for (int face = 0; face < 2; ++face)
    if (glm::dot(face_normal(edge, face), x - (face == 0 ? edge.a : edge.b)) > 0)
      faces |= 1 << face;
  return faces;
}

namespace {

// Whether some light point lies in front of one face's plane and behind the other's:
// `heights(normal, point)` is the range of n . (x - point) over the light's points x.
bool faces_can_disagree(
    const FusedEdge& edge,
    const std::function<std::pair<double, double>(glm::dvec3, glm::dvec3)>& heights) {
  if (edge.open) return true;
  int above = 0, below = 0;
  for (int face = 0; face < 2; ++face) {
    const auto [lowest, highest] = heights(face_normal(edge, face), edge.a);
    above += lowest > 0;
    below += highest < 0;
  }
  return above < 2 && below < 2;
}

}  // namespace

bool potential_silhouette(const FusedEdge& edge, const SphereLight& light) {
  return faces_can_disagree(edge, [&](glm::dvec3 normal, glm::dvec3 point) {
    const double centre = glm::dot(normal, light.center - point);
    const double reach = light.radius * glm::length(normal);
    return std::pair(centre - reach, centre + reach);
  });
}

bool potential_silhouette(const FusedEdge& edge, const PlanarLight& light) {
  return faces_can_disagree(edge, [&](glm::dvec3 normal, glm::dvec3 point) {
    std::pair<double, double> range(1e300, -1e300);
    for (const glm::dvec2 corner :
         {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)}) {
      const double height = glm::dot(normal, light.point_at(corner) - point);
      range = {std::min(range.first, height), std::max(range.second, height)};
    }
    return range;
  });
}

std::vector<FusedEdge> light_plane_cuts(const FusedCaster& caster, const PlanarLight& light) {
  std::vector<FusedEdge> cuts;
  if (!caster.mesh) return cuts;
  const glm::dvec3 lit_side = light.emission();
  const auto height = [&](glm::dvec3 q) { return glm::dot(q - light.center, lit_side); };
  for (const Loop3& face : caster.faces) {
    std::vector<glm::dvec3> crossings;
    glm::dvec3 witness(0.0);
    for (size_t k = 0; k < 3; ++k) {
      const glm::dvec3 p = face[k], q = face[(k + 1) % 3];
      const double hp = height(p), hq = height(q);
      if (hp > 0) witness = p;
      if ((hp > 0) != (hq > 0)) crossings.push_back(p + (q - p) * (hp / (hp - hq)));
    }
    if (crossings.size() != 2 || crossings[0] == crossings[1]) continue;
    FusedEdge cut;
    cut.a = crossings[0];
    cut.b = crossings[1];
    // Face a -> b winds as the face does (its normal outward), face b -> a is the cap,
    // whose normal cross(a - b, w1 - b) = -|a - b|^2 e points to the unlit side.
    const glm::dvec3 normal = glm::cross(face[1] - face[0], face[2] - face[0]);
    if (glm::dot(glm::cross(cut.b - cut.a, witness - cut.a), normal) < 0) std::swap(cut.a, cut.b);
    cut.witness = {witness, cut.b - glm::cross(lit_side, cut.a - cut.b)};
    cuts.push_back(cut);
  }
  return cuts;
}

namespace {

// How one receiver point sees the light, in the light's 2D frame with O at the origin:
// the common plane's unit disk for a sphere light, the square in the light's own plane
// for a planar one (the slab between p and that plane, docs/scenes.md section 9).
class LightView {
 public:
  LightView(const Scene& scene, glm::dvec3 p) : scene_(scene), p_(p) {
    if (scene.planar_light) {
      sees_light_ = scene.planar_light->lights(p);
      height_ = glm::dot(p - scene.planar_light->center, scene.planar_light->emission());
    } else {
      frame_ = common_plane_frame(p, scene.light);
      sees_light_ = frame_.has_value();
    }
  }
  /// False inside a sphere light or on a planar light's unlit side.
  bool sees_light() const { return sees_light_; }
  /// Clips [a, b] to where it can occlude the light from p and projects it; false when
  /// nothing is left.
  bool project(glm::dvec3& a, glm::dvec3& b, glm::dvec2& pa, glm::dvec2& pb) const {
    if (frame_) {
      // The near distance lutgen's loop clip keeps (clip_in_front).
      const double near = 1e-9 * frame_->distance;
      if (!clip_segment(
              a, b, [&](glm::dvec3 q) { return glm::dot(q - frame_->fragment, frame_->w) - near; }))
        return false;
      const Polygon2 projected = project_to_common_plane(*frame_, {a, b});
      pa = projected[0];
      pb = projected[1];
      return true;
    }
    // project_to_light_plane's slab, for a segment.
    const PlanarLight& light = *scene_.planar_light;
    const glm::dvec3 towards = -light.emission();
    const double near = 1e-9 * height_;
    if (!clip_segment(a, b, [&](glm::dvec3 q) { return glm::dot(q - p_, towards) - near; }) ||
        !clip_segment(a, b, [&](glm::dvec3 q) { return height_ - glm::dot(q - p_, towards); }))
      return false;
    const auto onto_plane = [&](glm::dvec3 q) {
      const glm::dvec3 hit = p_ + (q - p_) * (height_ / glm::dot(q - p_, towards));
      return glm::dvec2(glm::dot(hit - light.center, light.u) / light.half_size.x,
                        glm::dot(hit - light.center, light.v) / light.half_size.y);
    };
    pa = onto_plane(a);
    pb = onto_plane(b);
    return true;
  }
  /// A face or loop clipped and projected as the wedge methods do.
  Polygon2 project(const Loop3& face) const {
    if (!frame_) return project_to_light_plane(*scene_.planar_light, p_, face);
    const Loop3 clipped = clip_in_front(*frame_, face);
    return clipped.size() >= 3 ? project_to_common_plane(*frame_, clipped) : Polygon2{};
  }

 private:
  const Scene& scene_;
  glm::dvec3 p_;
  std::optional<CommonPlaneFrame> frame_;
  double height_ = 0;
  bool sees_light_ = false;
};

}  // namespace

double sampled_visible(FusedRule rule, const std::vector<int>& depths, double mean_depth) {
  const double count = double(depths.size());
  double lit = 0, depth_sum = 0, excess = 0;
  for (const int depth : depths) {
    lit += depth <= 0;
    depth_sum += depth;
    excess += std::max(depth - 1, 0);
  }
  switch (rule) {
    case FusedRule::share:
      return lit / count;
    case FusedRule::control_variate:
      // [DC = 0] = (1 - DC) + max(DC - 1, 0) for DC >= 0: the exact mean of the linear
      // part plus the samples' mean excess.
      return 1.0 - mean_depth + excess / count;
    case FusedRule::regression:
      break;
  }
  // The regression estimator (Rubinstein and Kroese, "Simulation and the Monte Carlo
  // Method", section 5.3): Y = [DC <= 0], control X = DC of known mean mu, Y's mean minus
  // beta (X's sample mean - mu), beta the samples' own least-squares slope of Y on X. The
  // moments are sums of integers, exact in doubles, as the viewer's sample pass sums them.
  double squares = 0, lit_depths = 0;
  for (const int depth : depths) {
    squares += double(depth) * depth;
    lit_depths += depth <= 0 ? depth : 0;
  }
  const double mean_lit = lit / count, mean_sampled = depth_sum / count;
  const double variance = squares - depth_sum * mean_sampled;
  const double covariance = lit_depths - depth_sum * mean_lit;
  // Samples that all see one depth give no slope: the one-layer relation Y = 1 - X where
  // they are lit or in one layer (the control variate's -1), none deeper.
  const double slope = variance > 0 ? covariance / variance : mean_sampled <= 1 ? -1.0 : 0.0;
  return mean_lit - slope * (mean_sampled - mean_depth);
}

FusedEstimator::FusedEstimator(const Scene& scene, int samples, FusedRule rule)
    : scene_(scene),
      rule_(rule),
      shape_(scene.planar_light ? scene.planar_light->shape() : std::make_unique<DiskLight>()),
      casters_(fused_casters(scene)),
      samples_(scene.planar_light ? planar_light_samples(*scene.planar_light, samples)
                                  : disk_samples(samples)) {
  for (const FusedCaster& caster : casters_) {
    cuts_.push_back(scene.planar_light ? light_plane_cuts(caster, *scene.planar_light)
                                       : std::vector<FusedEdge>{});
  }
  for (size_t c = 0; c < casters_.size(); ++c) {
    for (const FusedEdge& edge : casters_[c].edges) {
      const bool potential = scene.planar_light ? potential_silhouette(edge, *scene.planar_light)
                                                : potential_silhouette(edge, scene.light);
      if (potential) edges_.push_back({c, &edge});
    }
    for (const FusedEdge& cut : cuts_[c]) edges_.push_back({c, &cut});
  }
}

FusedEstimate FusedEstimator::estimate(glm::dvec3 receiver) const {
  FusedEstimate result;
  const LightView view(scene_, receiver);
  if (!view.sees_light()) {  // inside a sphere light (lit), or behind a planar one (dark)
    result.visible = scene_.planar_light ? 0.0 : 1.0;
    return result;
  }
  // DC(O): the layers between p and the light's centre, which the hard shadow volumes
  // count (a closed mesh's faces turned towards p, a planar loop either way).
  for (const FusedCaster& caster : casters_) {
    for (const Loop3& face : caster.faces) {
      if (caster.mesh &&
          glm::dot(glm::cross(face[1] - face[0], face[2] - face[0]), receiver - face[0]) <= 0)
        continue;
      const Polygon2 projected = view.project(face);
      if (projected.size() >= 3 && classify_loop(projected).inside) ++result.centre_count;
    }
  }
  // The silhouette edges that cross the light, as the samples see them.
  struct Crossing {
    glm::dvec2 a, b;
    int centre_side, sigma;
  };
  std::vector<Crossing> crossings;
  double edge_sum = 0;  // sum of sigma_e E_e
  constexpr size_t kNone = ~size_t(0);
  size_t only_caster = kNone;
  bool several_casters = false;
  for (const LightEdge& light_edge : edges_) {
    const FusedEdge& edge = *light_edge.edge;
    const int faces = front_faces(edge, receiver);
    if (faces != 1 && faces != 2) continue;  // not a silhouette from p: DC does not change
    glm::dvec3 a = edge.a, b = edge.b;
    glm::dvec2 pa, pb;
    if (!view.project(a, b, pa, pb) || pa == pb) continue;
    const double term = perturbed_edge_term(*shape_, pa, pb);
    if (!(term > 0)) continue;  // the edge crosses none of the light
    // sigma = +1 when O is on the caster's side of the plane through p and the edge: the
    // front face's witness's side in 3D (it may lie behind p, where it does not project;
    // it is never in that plane, the face being strictly in front), O's side in the
    // projection under the perturbation, the two related by det(a-p, b-p, q-p) =
    // orient(A, B, Q) for q in front of p in the right-handed frame.
    const int centre_side = perturbed_side(pa, pb);
    const glm::dvec3 normal = glm::cross(a - receiver, b - receiver);
    const int caster_side = sign_of(glm::dot(normal, edge.witness[faces == 2 ? 1 : 0] - receiver));
    if (caster_side == 0) continue;  // an open edge seen edge-on: its loop has no area
    const int sigma = caster_side == centre_side ? 1 : -1;
    edge_sum += sigma * term;
    if (only_caster == kNone) only_caster = light_edge.caster;
    several_casters = several_casters || only_caster != light_edge.caster;
    crossings.push_back({pa, pb, centre_side, sigma});
  }
  // The samples matter only where layers can overlap on the light: not where the one
  // caster that crosses it has one layer (the proof in the header).
  result.sampled = several_casters || (only_caster != kNone && !casters_[only_caster].one_layer);
  const double mean_depth = result.centre_count - edge_sum;  // exact mean of DC
  if (!result.sampled) {
    result.visible = 1.0 - std::clamp(mean_depth, 0.0, 1.0);
    return result;
  }
  std::vector<int> depths;
  depths.reserve(samples_.size());
  for (const glm::dvec2 sample : samples_) {
    int depth = result.centre_count;  // DC(s) = DC(O) - sum over the edges beyond s of sigma
    for (const Crossing& c : crossings)
      if (crosses_towards(c.a, c.b, c.centre_side, sample)) depth -= c.sigma;
    depths.push_back(depth);
  }
  result.visible = std::clamp(sampled_visible(rule_, depths, mean_depth), 0.0, 1.0);
  return result;
}

}  // namespace wedge
