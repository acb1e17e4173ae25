#include "meshprep/caster_cache.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "core/sha256.h"
#include "core/temporary_files.h"

namespace wedge::meshprep {

// The report's fields, for nlohmann's to_json and from_json (the cache's JSON part).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RepairReport, points_merged, polygons_removed,
                                   polygons_reoriented, points_split, border_edges_stitched,
                                   non_manifold_vertices_split, degenerate_faces_removed,
                                   holes_filled, holes_fanned, hole_triangles_added,
                                   hole_area_added, holes_unfilled, faces_flipped_outward)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ClosureCheck, polygon_mesh, closed, boundary_edges,
                                   bounds_volume, components, flat_components, nesting_tested,
                                   volume, area, self_intersections)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CasterReport, name, triangles_in, repairs, check,
                                   shadow_triangles, shadow_vertices, edges, warnings, capped_share,
                                   mean_thickness, proxy_triangles, lod_min_tolerance,
                                   lod_max_tolerance, lod_self_shadowed, lod_rounds,
                                   enclosed_shells, enclosed_triangles)

namespace {

// Bumped whenever an entry's layout or what prepare_caster computes changes.
constexpr char kMagic[] = "WEDGECACHE5\n";
constexpr size_t kMagicSize = sizeof kMagic - 1;
// After the magic: the entry's key and the SHA-256 of everything after them, both as
// 64 hex digits, then the JSON report's size, the report and the geometry.
constexpr size_t kHexSize = 64;
constexpr size_t kBodyAt = kMagicSize + 2 * kHexSize;
// Stands for "PATH: " at the start of a stored message (never in a path or a message).
constexpr char kSourceMark[] = "\x01source\x01";

template <typename T>
void append_raw(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
void append_array(std::string& bytes, const std::vector<T>& values) {
  append_raw(bytes, static_cast<std::uint64_t>(values.size()));
  bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// The geometry an entry stores, in native byte order (an entry is read back by the
// meshprep version that wrote it, the key says so): closed and LOD flags, the shadow
// geometry's positions and triangles, and a proxy's render mesh and tolerances. Its
// tables are derived again on load (add_caster_tables).
std::string geometry_bytes(const AssetMesh& mesh) {
  std::string bytes;
  append_raw(bytes, static_cast<std::uint8_t>(mesh.closed));
  append_raw(bytes, static_cast<std::uint8_t>(mesh.lod.has_value()));
  append_array(bytes, mesh.positions);
  append_array(bytes, mesh.triangles);
  if (mesh.lod) {
    append_array(bytes, mesh.lod->render_positions);
    append_array(bytes, mesh.lod->render_triangles);
    append_raw(bytes, mesh.lod->min_tolerance);
    append_raw(bytes, mesh.lod->max_tolerance);
  }
  return bytes;
}

// Reads what geometry_bytes wrote; every read is bounded, and a short or overlong entry,
// or one whose render triangles name missing vertices, is refused (nullopt: a miss).
class GeometryReader {
 public:
  GeometryReader(const char* data, size_t size) : at_(data), end_(data + size) {}

  std::optional<AssetMesh> mesh() {
    AssetMesh mesh;
    std::uint8_t closed = 0, proxied = 0;
    if (!raw(closed) || !raw(proxied) || closed > 1 || proxied > 1) return std::nullopt;
    mesh.closed = closed == 1;
    // The shadow geometry's indices are checked by build_adjacency on load.
    if (!array(mesh.positions) || !array(mesh.triangles)) return std::nullopt;
    if (proxied) {
      AssetShadowLod& lod = mesh.lod.emplace();
      if (!array(lod.render_positions) || !array(lod.render_triangles) ||
          !indices_within(lod.render_triangles, lod.render_positions.size()) ||
          !raw(lod.min_tolerance) || !raw(lod.max_tolerance))
        return std::nullopt;
    }
    if (at_ != end_) return std::nullopt;
    for (const auto& p : mesh.positions) mesh.bounds.add(std::array<double, 3>{p[0], p[1], p[2]});
    return mesh;
  }

 private:
  template <typename T>
  bool raw(T& value) {
    if (static_cast<size_t>(end_ - at_) < sizeof value) return false;
    std::memcpy(&value, at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  template <typename T>
  bool array(std::vector<T>& values) {
    std::uint64_t count = 0;
    if (!raw(count) || count > static_cast<size_t>(end_ - at_) / sizeof(T)) return false;
    values.resize(count);
    // An empty vector's data() may be null, which memcpy may not be given even for 0 bytes.
    if (count > 0) std::memcpy(values.data(), at_, count * sizeof(T));
    at_ += count * sizeof(T);
    return true;
  }
  static bool indices_within(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                             size_t vertices) {
    return std::all_of(triangles.begin(), triangles.end(), [&](const auto& t) {
      return t[0] < vertices && t[1] < vertices && t[2] < vertices;
    });
  }

  const char* at_;
  const char* end_;
};

}  // namespace

CasterCache::CasterCache(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (!std::filesystem::is_directory(folder_))
    throw OutputError(folder_.string() + ": cannot create the cache folder" +
                      (ec ? " (" + ec.message() + ")" : ""));
}

std::string CasterCache::key(const std::string& name, const TriangleMesh& input,
                             const CasterOptions& options, const LodTolerance* lod) {
  std::string bytes(kMagic, kMagicSize);
  bytes += WEDGE_VERSION;
  append_raw(bytes, name.size());
  bytes += name;
  append_raw(bytes, input.positions.size());
  for (const auto& p : input.positions) append_raw(bytes, p);
  append_raw(bytes, input.triangles.size());
  for (const auto& t : input.triangles) append_raw(bytes, t);
  for (bool flag : {options.repair, options.strict, options.check_self_intersections})
    append_raw(bytes, flag);
  append_raw(bytes, static_cast<int>(options.on_open));
  append_raw(bytes, lod != nullptr);
  if (lod) bytes += lod->fingerprint();
  return sha256_hex(bytes.data(), bytes.size());
}

std::filesystem::path CasterCache::entry(const std::string& key) const {
  return folder_ / key.substr(0, 2) / (key + ".wcache");
}

CacheLookup CasterCache::load(const std::string& key, const std::string& source,
                              bool shadow_mesh) const {
  const std::filesystem::path file = entry(key);
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) return {};
  const auto refused = [&](const std::string& why) {
    return CacheLookup{std::nullopt, file.string() + ": " + why + "; rebuilt"};
  };
  // A FIFO would block the read, a folder cannot be read: neither is opened.
  if (status.type() != std::filesystem::file_type::regular) return refused("not a regular file");
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? std::streamoff(in.tellg()) : -1;
  if (size < 0) return refused("cannot be read");
  std::string bytes(static_cast<size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    return refused("cannot be read");
  return decode(bytes, key, file.string(), source, shadow_mesh);
}

CacheLookup CasterCache::decode(const std::string& bytes, const std::string& key,
                                const std::string& file, const std::string& source,
                                bool shadow_mesh) {
  const auto refused = [&](const std::string& why) {
    return CacheLookup{std::nullopt, file + ": " + why + "; rebuilt"};
  };
  std::uint64_t json_size = 0;
  if (bytes.size() < kBodyAt + sizeof json_size || bytes.compare(0, kMagicSize, kMagic) != 0)
    return refused("not an entry of this meshprep version");
  if (bytes.compare(kMagicSize, kHexSize, key) != 0) return refused("the entry of another caster");
  if (bytes.compare(kMagicSize + kHexSize, kHexSize,
                    sha256_hex(bytes.data() + kBodyAt, bytes.size() - kBodyAt)) != 0)
    return refused("its contents do not match their SHA-256");
  std::memcpy(&json_size, bytes.data() + kBodyAt, sizeof json_size);
  const size_t json_at = kBodyAt + sizeof json_size;
  if (json_size > bytes.size() - json_at) return refused("damaged");
  try {
    PreparedCaster caster;
    caster.report =
        nlohmann::json::parse(bytes.data() + json_at, bytes.data() + json_at + json_size)
            .get<CasterReport>();
    const size_t geometry_at = json_at + json_size;
    std::optional<AssetMesh> mesh =
        GeometryReader(bytes.data() + geometry_at, bytes.size() - geometry_at).mesh();
    if (!mesh) return refused("damaged");
    mesh->name = caster.report.name;
    add_caster_tables(*mesh, file, !mesh->closed, caster.report, shadow_mesh);
    caster.mesh = std::move(*mesh);
    caster.report.cached = true;
    for (std::string& warning : caster.report.warnings)
      if (warning.rfind(kSourceMark, 0) == 0)
        warning = (source.empty() ? "" : source + ": ") + warning.substr(sizeof kSourceMark - 1);
    return {std::move(caster), {}};
  } catch (const std::exception&) {  // a damaged entry is a miss, rebuilt and replaced
    return refused("damaged");
  }
}

std::string CasterCache::store(const std::string& key, const PreparedCaster& caster,
                               const std::string& source) const {
  const std::string geometry = geometry_bytes(caster.mesh);
  CasterReport report = caster.report;
  const std::string prefix = source.empty() ? "" : source + ": ";
  for (std::string& warning : report.warnings)
    if (warning.rfind(prefix, 0) == 0) warning = kSourceMark + warning.substr(prefix.size());
  const std::string json = nlohmann::json(report).dump();
  std::string body;
  const std::uint64_t json_size = json.size();
  append_raw(body, json_size);
  body += json;
  body += geometry;
  const std::filesystem::path target = entry(key);
  std::error_code ec;
  std::filesystem::create_directories(target.parent_path(), ec);
  remove_stale_temporaries(target.parent_path());
  // A name no other writer uses (its PID and a counter), renamed onto the key: POSIX
  // rename is atomic within a folder, also on NFS, so readers never see part of an entry.
  const std::filesystem::path temporary = temporary_for(target);
  track_temporary(temporary);
  const auto failed = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    untrack_temporary(temporary);
    return target.string() + ": " + why;
  };
  {
    std::ofstream out(temporary, std::ios::binary);
    out.write(kMagic, kMagicSize);
    out << key << sha256_hex(body.data(), body.size()) << body;
    if (!out.flush()) return failed("cannot write the cache entry");
  }
  std::filesystem::rename(temporary, target, ec);
  if (ec) return failed("cannot store the cache entry (" + ec.message() + ")");
  untrack_temporary(temporary);
  return {};
}

}  // namespace wedge::meshprep
