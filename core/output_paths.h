// The one output-path rule of all three tools, checked before any work starts:
// - a file output must carry one of the extensions of its format (`-o x.png` for an EXR
//   is a usage error, exit 1);
// - an output's folder is created when missing, but only when that folder's own parent
//   exists; a deeper missing path needs --mkdir (otherwise an output error, exit 4), so a
//   mistyped folder does not silently grow a new tree.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wedge {

/// Checks a file output `path` given for `option` (e.g. "--output"). `extensions` are
/// lower-case with the dot (".exr"). Throws UsageError for another extension, OutputError
/// when `path` is a folder or its folder may not be created.
void check_output_file(const std::filesystem::path& path,
                       const std::vector<std::string>& extensions, const std::string& option,
                       bool allow_mkdir);

/// Checks a folder output `path`: throws OutputError when it is a file, or when it is
/// missing and may not be created.
void check_output_folder(const std::filesystem::path& path, const std::string& option,
                         bool allow_mkdir);

}  // namespace wedge
