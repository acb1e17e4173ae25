#include "lutgen/gnuplot.h"

#include <cstdio>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace wedge {

void render_gnuplot(const std::filesystem::path& png, const std::string& script) {
  write_atomically(png, [&](const std::filesystem::path& temporary) {
    FILE* pipe = ::popen("gnuplot 2>&1", "w");
    if (!pipe)
      throw OutputError(png.string() + ": cannot start gnuplot (Debian package gnuplot-nox)");
    std::string full = "set terminal pngcairo size 1200,750 enhanced font 'sans,11'\n";
    full += "set output '" + temporary.string() + "'\n" + script + "\nset output\n";
    std::fwrite(full.data(), 1, full.size(), pipe);
    const int status = ::pclose(pipe);
    if (status != 0 || !std::filesystem::exists(temporary) ||
        std::filesystem::file_size(temporary) == 0) {
      throw OutputError(png.string() + ": gnuplot failed (status " + std::to_string(status) +
                        "); is gnuplot-nox installed?");
    }
  });
}

}  // namespace wedge
