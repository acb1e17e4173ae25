#include "formats/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "formats/errors.h"

namespace wedge {

namespace fs = std::filesystem;

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) {
      throw OutputError(target.string() + ": cannot create folder " +
                        target.parent_path().string() + ": " + ec.message());
    }
  }
  fs::path temporary = target;
  temporary += ".tmp-" + std::to_string(::getpid());
  try {
    write(temporary);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw OutputError(target.string() +
                      ": cannot move the finished file into place: " + ec.message());
  }
}

void write_text_atomically(const fs::path& target, const std::string& contents) {
  write_atomically(target, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << contents;
    out.close();
    if (!out) throw OutputError(target.string() + ": write failed");
  });
}

}  // namespace wedge
