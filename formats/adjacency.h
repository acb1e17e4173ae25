// Edge adjacency of a welded triangle mesh, built in O(n) (thesis 3.2.1: the silhouette
// of a closed mesh is the set of edges between a front- and a back-facing triangle).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/mesh_import.h"
#include "formats/shadow_asset.h"

namespace wedge {

/// Every undirected edge once, and each face's three edges.
struct Adjacency {
  /// Edges in order of first use: face 0 corners 0, 1, 2, then face 1, and so on.
  std::vector<EdgeRecord> edges;
  /// face_edges[f][k] is the edge from corner k to corner k + 1 (mod 3) of face f.
  std::vector<std::array<std::uint32_t, 3>> face_edges;
};

/// Builds the adjacency of `mesh` in time and memory linear in its size, the same on
/// every run. Throws InputError starting with `where` when an edge has three or more
/// faces, when two faces run an edge the same way (inconsistent orientation), or, unless
/// `allow_open`, when an edge has one face (the mesh is not closed). With `allow_open`
/// such an edge gets f1 = kNoFace.
Adjacency build_adjacency(const TriangleMesh& mesh, const std::string& where,
                          bool allow_open = false);

/// The corner k (0..2) of face `face` at which `edge` starts, in that face's direction.
int edge_corner(const Adjacency& adjacency, std::uint32_t face, std::uint32_t edge);

}  // namespace wedge
