// Loading glTF 2.0 through tinygltf 2.7, shared by the scene importer and the asset
// reader: images are never decoded, external files go through the caller's callbacks,
// and KHR_draco_mesh_compression primitives load although Debian's tinygltf is built
// without Draco (see gltf_load.cpp).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Parses a .glb (`binary`) or .gltf file's bytes. `files` resolves external URIs
/// relative to `base_dir`. Throws InputError starting with `name` when the bytes are not
/// a readable glTF 2.0 file.
tinygltf::Model load_gltf(const std::vector<std::uint8_t>& bytes, bool binary,
                          const std::string& base_dir, const tinygltf::FsCallbacks& files,
                          const std::string& name);

/// File callbacks that refuse every external file (a self-contained asset, a fuzz
/// input): a URI is named in the error tinygltf reports.
tinygltf::FsCallbacks no_external_files();

/// True when `path` names a regular file inside `folder` (an absolute, canonical folder)
/// once symbolic links and ".." are resolved: the sandbox of external glTF files, so a
/// hostile URI cannot pull in /etc/passwd or a device.
bool regular_file_inside(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace wedge
