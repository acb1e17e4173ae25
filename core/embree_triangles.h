// A triangle mesh as an Embree geometry, for the rooms that cast rays with Embree
// (meshprep's self-shadow rays, the viewer's reference). Header only: it needs Embree
// where it is included, and core itself links nothing of it.
#pragma once

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>

namespace wedge {

/// Attaches `triangles` (index triples into `positions`, whose points convert to float)
/// to `scene` as one committed triangle geometry; nothing for no triangles.
template <typename Positions, typename Triangles>
void add_embree_triangles(RTCDevice device, RTCScene scene, const Positions& positions,
                          const Triangles& triangles) {
  if (triangles.empty()) return;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), positions.size()));
  for (size_t i = 0; i < positions.size(); ++i)
    for (size_t a = 0; a < 3; ++a) vertices[3 * i + a] = static_cast<float>(positions[i][a]);
  auto* indices = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(std::uint32_t), triangles.size()));
  for (size_t t = 0; t < triangles.size(); ++t)
    for (size_t k = 0; k < 3; ++k) indices[3 * t + k] = triangles[t][k];
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
}

}  // namespace wedge
