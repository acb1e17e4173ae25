#include "meshprep/self_shadow.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/embree_triangles.h"
#include "core/geometry.h"
#include "formats/area_normal.h"

namespace wedge::meshprep {

namespace {

// The light's centre and four points of its rim across `axis` (unit): the penumbra of a
// point spans the rays from the whole light, and its edge rays from the rim.
std::array<glm::dvec3, 5> light_points(const LodLight& light, const glm::dvec3& axis) {
  const auto [u, w] = orthonormal_basis(axis);
  const glm::dvec3 c = to_dvec3(light.centre);
  const double r = light.radius;
  return {c, c + r * u, c - r * u, c + r * w, c - r * w};
}

// A point of the caster's surface that rays start from: a vertex or a face's centroid,
// with its outward normal, the faces that hold it (a ray from it meets them only there)
// and the vertices that move it.
struct SurfacePoint {
  glm::dvec3 at, normal;
  std::uint32_t vertex = kNoIndex;  ///< the vertex it is, or kNoIndex
  size_t face = kNoFace;            ///< the face it is the centroid of, or kNoFace
  static constexpr std::uint32_t kNoIndex = ~std::uint32_t{0};
  static constexpr size_t kNoFace = ~size_t{0};
};

// The caster's faces with an area (a zero-area face receives and casts nothing) in an
// Embree scene (robust, watertight traversal), with their outward normals and corners, in
// one order. Embree's float rays replace an exact CGAL AABB tree: the gaps it measures
// bound a tolerance, where a float's relative 6e-8 is far below anything that matters,
// and each ray costs about a seventh as much.
class CasterFaces {
 public:
  explicit CasterFaces(const TriangleMesh& caster) {
    for (const auto& t : caster.triangles) {
      const glm::dvec3 n = to_dvec3(area_normal(caster, t));
      if (glm::dot(n, n) == 0) continue;
      normals_.push_back(n);
      corners_.push_back(t);
    }
    device_ = rtcNewDevice("threads=1");
    if (device_ == nullptr) throw std::runtime_error("Embree: could not create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    add_embree_triangles(device_, scene_, caster.positions, corners_);
    rtcCommitScene(scene_);
    for (size_t f = 0; f < corners_.size(); ++f) {
      glm::dvec3 sum(0);
      for (std::uint32_t v : corners_[f]) sum += to_dvec3(caster.positions[v]);
      centroids_.push_back(sum / 3.0);
    }
  }
  ~CasterFaces() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  CasterFaces(const CasterFaces&) = delete;
  CasterFaces& operator=(const CasterFaces&) = delete;

  size_t size() const { return corners_.size(); }
  const std::array<std::uint32_t, 3>& corners(size_t f) const { return corners_[f]; }
  const glm::dvec3& normal(size_t f) const { return normals_[f]; }
  const glm::dvec3& centroid(size_t f) const { return centroids_[f]; }

  /// The face nearest `from` along the unit `direction` that does not hold `from`, and the
  /// distance to where the ray enters it; with `entering`, only faces whose outside
  /// faces the ray's origin (the ray leaves by the others).
  struct Hit {
    size_t face = 0;
    double distance = std::numeric_limits<double>::infinity();
  };
  std::optional<Hit> first_face(const SurfacePoint& from, const glm::dvec3& direction,
                                bool entering) const {
    RayQuery query;
    rtcInitIntersectContext(&query.context);
    query.context.filter = &skip_faces;
    query.faces = this;
    query.from = &from;
    query.direction = direction;
    query.entering = entering;
    RTCRayHit ray{};
    ray.ray.org_x = float(from.at.x);
    ray.ray.org_y = float(from.at.y);
    ray.ray.org_z = float(from.at.z);
    ray.ray.dir_x = float(direction.x);
    ray.ray.dir_y = float(direction.y);
    ray.ray.dir_z = float(direction.z);
    ray.ray.tnear = 0;
    ray.ray.tfar = std::numeric_limits<float>::infinity();
    ray.ray.mask = 0xffffffffu;
    ray.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &query.context, &ray);
    if (ray.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return Hit{ray.hit.primID, double(ray.ray.tfar)};
  }

 private:
  // One ray's question, read back by the filter through Embree's context (its first
  // member, so the context's address is the query's).
  struct RayQuery {
    RTCIntersectContext context;
    const CasterFaces* faces = nullptr;
    const SurfacePoint* from = nullptr;
    glm::dvec3 direction{0};
    bool entering = false;
  };

  // Rejects the faces that hold the ray's origin, and with `entering` those the ray
  // leaves by; Embree then goes on to the next nearest face.
  static void skip_faces(const RTCFilterFunctionNArguments* args) {
    const auto* query = reinterpret_cast<const RayQuery*>(args->context);
    const CasterFaces& faces = *query->faces;
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] == 0) continue;
      const size_t f = RTCHitN_primID(args->hit, args->N, i);
      const auto& t = faces.corners_[f];
      const std::uint32_t v = query->from->vertex;
      const bool holds = f == query->from->face || t[0] == v || t[1] == v || t[2] == v;
      if (holds || (query->entering && glm::dot(faces.normals_[f], query->direction) >= 0))
        args->valid[i] = 0;
    }
  }

  std::vector<glm::dvec3> normals_, centroids_;
  std::vector<std::array<std::uint32_t, 3>> corners_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// The caster's vertices, with area-weighted normals, then its faces' centroids.
std::vector<SurfacePoint> surface_points(const TriangleMesh& caster, const CasterFaces& faces) {
  const std::vector<std::array<double, 3>> normals = area_vertex_normals(caster);
  std::vector<SurfacePoint> points(caster.positions.size());
  for (std::uint32_t v = 0; v < points.size(); ++v) {
    points[v].at = to_dvec3(caster.positions[v]);
    points[v].normal = to_dvec3(normals[v]);
    points[v].vertex = v;
  }
  for (size_t f = 0; f < faces.size(); ++f) {
    SurfacePoint centroid;
    centroid.at = faces.centroid(f);
    centroid.normal = faces.normal(f);
    centroid.face = f;
    points.push_back(centroid);
  }
  return points;
}

// The vertices that move a surface point: the vertex itself, or the face's corners.
template <typename Visit>
void movers(const SurfacePoint& point, const CasterFaces& faces, Visit&& visit) {
  if (point.vertex != SurfacePoint::kNoIndex) {
    visit(point.vertex);
  } else {
    for (std::uint32_t v : faces.corners(point.face)) visit(v);
  }
}

}  // namespace

std::vector<double> self_shadow_gaps(const TriangleMesh& caster,
                                     const std::vector<LodLight>& lights) {
  const size_t light_count = lights.size();
  const double unbounded = std::numeric_limits<double>::infinity();
  std::vector<double> gaps(caster.positions.size() * light_count, unbounded);
  const CasterFaces faces(caster);
  if (faces.size() == 0 || light_count == 0) return gaps;
  const std::vector<SurfacePoint> points = surface_points(caster, faces);

  // Each thread lowers its own copy; the copies meet by their minimum, which does not
  // depend on the order, so the gaps are the same for every thread count.
  tbb::enumerable_thread_specific<std::vector<double>> lowered(gaps);
  const auto lower = [&](std::vector<double>& into, std::uint32_t v, size_t l, double gap) {
    double& at = into[v * light_count + l];
    at = std::min(at, gap);
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size()), [&](const auto& range) {
    std::vector<double>& own = lowered.local();
    for (size_t i = range.begin(); i != range.end(); ++i) {
      const SurfacePoint& point = points[i];
      for (size_t l = 0; l < light_count; ++l) {
        const glm::dvec3 axis = point.at - to_dvec3(lights[l].centre);
        if (glm::dot(axis, axis) == 0) continue;
        // As a receiver: the occluders its rays to the light meet, of those rays above
        // its tangent plane (its own surface blocks the rest).
        std::array<std::optional<CasterFaces::Hit>, 5> occluders;
        size_t open = 0, blocked = 0;
        const std::array<glm::dvec3, 5> sources = light_points(lights[l], axis / glm::length(axis));
        for (size_t k = 0; k < sources.size(); ++k) {
          const glm::dvec3 away = glm::normalize(point.at - sources[k]);
          // As an occluder: the light's rays through the point go on to the surface they
          // next enter (the surface they leave by lies in the point's umbra, where a moved
          // silhouette changes nothing); that surface is the gap behind it.
          if (const auto behind = faces.first_face(point, away, true))
            movers(point, faces, [&](std::uint32_t v) { lower(own, v, l, behind->distance); });
          if (glm::dot(-away, point.normal) <= 0) continue;
          occluders[k] = faces.first_face(point, -away, false);
          if (occluders[k] && occluders[k]->distance >= glm::length(sources[k] - point.at))
            occluders[k].reset();
          ++(occluders[k] ? blocked : open);
        }
        // A receiver in penumbra (some rays blocked, some not) changes as its occluders
        // move, from as close as they are; one in umbra or in full light does not.
        if (open == 0 || blocked == 0) continue;
        for (const auto& occluder : occluders)
          if (occluder)
            for (std::uint32_t v : faces.corners(occluder->face))
              lower(own, v, l, occluder->distance);
      }
    }
  });
  lowered.combine_each([&](const std::vector<double>& own) {
    for (size_t k = 0; k < gaps.size(); ++k) gaps[k] = std::min(gaps[k], own[k]);
  });
  return gaps;
}

}  // namespace wedge::meshprep
