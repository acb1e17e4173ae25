// Plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal), driven from the tool.
#pragma once

#include <filesystem>
#include <string>

namespace wedge {

/// Runs `script` in gnuplot with its output set to a temporary PNG, then moves it onto
/// `png` atomically. The script must not set the terminal or the output. Throws
/// OutputError naming `png` when gnuplot is missing or fails.
void render_gnuplot(const std::filesystem::path& png, const std::string& script);

}  // namespace wedge
