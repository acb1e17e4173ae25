// A content-addressed store of prepared casters (`meshprep build --cache DIR`): the
// repaired mesh or its shadow proxy, the render mesh a proxy stands in for, and the
// report of how they were made, keyed by a hash of everything they depend on. A rebuild
// after one caster changed prepares that caster alone; the asset is byte-identical to a
// clean build's. Repair, the checks and simplification are what an entry saves; its
// adjacency and shadow mesh, a pure function of the stored geometry and several times
// its size, are derived again on load (add_caster_tables), as the silhouette loops and
// the scene tree are, cheaply, from the meshes and the lights.
//
// Entries are written to a temporary file in the cache folder and renamed into place, so
// any number of threads, processes and machines (one network folder) can share a cache:
// a reader sees a whole entry or none, and two writers of one key write the same bytes.
// An entry records its own key and the SHA-256 of its contents: one that cannot be read
// (truncated, foreign, from another version), that is another key's (entries swapped
// among their names) or whose bytes changed (a vertex moved, a bit flipped) is a miss, said
// in a warning, and rebuilt and replaced. So is anything but a regular file at its path (a
// FIFO is never opened). The cache is an optimisation: where it cannot be written (a full
// or read-only disk) the build goes on without it. Temporaries are removed on SIGTERM,
// SIGINT and SIGHUP, and a later run's store removes those a SIGKILL left
// (temporary_files.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "formats/shadow_asset.h"
#include "meshprep/caster.h"

namespace wedge::meshprep {

/// A caster as prepare_caster left it.
struct PreparedCaster {
  AssetMesh mesh;
  CasterReport report;
};

/// What CasterCache::load found.
struct CacheLookup {
  std::optional<PreparedCaster> caster;  ///< the entry, when it is whole and the key's
  /// Why an entry at the key's path was not used; empty when there was none (or it was).
  std::string problem;
};

/// The cache in one folder.
class CasterCache {
 public:
  /// Uses (and creates when needed) `folder`. Throws OutputError when it cannot be made.
  explicit CasterCache(std::filesystem::path folder);

  /// The key of a caster: lower-case hex SHA-256 over the cache format and meshprep
  /// version, the mesh's name, its triangles (double positions and indices, bit for bit),
  /// the caster options but the input's path and, with --shadow-lod, its tolerance field
  /// (the lights that reach it and the boxes of the other meshes, or the fixed
  /// tolerance). The path is left out, so that one caster in two scenes, or a scene moved
  /// or seen from another machine, shares its entry: the report's messages are stored
  /// without the "PATH: " they start with, and load() gives them the current one.
  static std::string key(const std::string& name, const TriangleMesh& input,
                         const CasterOptions& options, const LodTolerance* lod);

  /// The entry of `key`, whose messages name `source` (CasterOptions::source); no caster
  /// when there is none, or when the one there cannot be used (the problem says why). Its
  /// tables are derived again, the shadow mesh only with `shadow_mesh`
  /// (CasterOptions::shadow_mesh).
  CacheLookup load(const std::string& key, const std::string& source,
                   bool shadow_mesh = true) const;

  /// What load makes of the entry bytes `bytes`, read from `file`, for `key` (also the
  /// cache fuzz target's entry point).
  static CacheLookup decode(const std::string& bytes, const std::string& key,
                            const std::string& file, const std::string& source,
                            bool shadow_mesh = true);

  /// Stores `caster`, prepared from `source`, under `key`, atomically. Returns an empty
  /// string, or why the entry could not be written (the build goes on without it).
  std::string store(const std::string& key, const PreparedCaster& caster,
                    const std::string& source) const;

  /// The file of `key`: FOLDER/ab/abcdef....wcache.
  std::filesystem::path entry(const std::string& key) const;

 private:
  std::filesystem::path folder_;
};

}  // namespace wedge::meshprep
