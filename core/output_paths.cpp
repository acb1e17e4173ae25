#include "core/output_paths.h"

#include "core/errors.h"
#include "core/file_io.h"

namespace wedge {

namespace fs = std::filesystem;

namespace {

void check_folder_may_exist(const fs::path& folder, const std::string& what, bool allow_mkdir) {
  std::error_code ec;
  if (folder.empty() || fs::is_directory(folder, ec)) return;
  if (fs::exists(folder, ec))
    throw OutputError(what + ": " + folder.string() + " exists and is not a folder");
  // "out/" names the folder out, whose parent is the working folder: parent_path() of
  // "out/" is "out" itself, so the trailing separator goes first.
  const fs::path parent =
      folder.has_filename() ? folder.parent_path() : folder.parent_path().parent_path();
  if (allow_mkdir || parent.empty() || fs::is_directory(parent, ec)) return;
  throw OutputError(what + ": neither " + folder.string() + " nor its parent " + parent.string() +
                    " exists; pass --mkdir to create them");
}

}  // namespace

void check_output_file(const fs::path& path, const std::vector<std::string>& extensions,
                       const std::string& option, bool allow_mkdir) {
  const std::string what = option + " " + path.string();
  const std::string extension = lowercase_extension(path);
  bool known = false;
  std::string expected;
  for (const std::string& e : extensions) {
    known = known || extension == e;
    expected += (expected.empty() ? "" : " or ") + e;
  }
  if (!known)
    throw UsageError(what + ": expected a " + expected + " file, found '" + extension + "'");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputError(what + ": is a folder, not a file");
  check_folder_may_exist(path.parent_path(), what, allow_mkdir);
}

void check_output_folder(const fs::path& path, const std::string& option, bool allow_mkdir) {
  check_folder_may_exist(path, option + " " + path.string(), allow_mkdir);
}

}  // namespace wedge
