// Plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal), driven from the tool.
// Every chart is a .gp file (lutgen/charts/, viewer/charts/, embedded at build time by
// wedge_embed_text) that reads its inputs from variables set with `gnuplot -e`.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wedge {

/// One `gnuplot -e` assignment: a variable name and a gnuplot expression for its value.
using GnuplotVariable = std::pair<std::string, std::string>;

/// `text` as a gnuplot single-quoted string literal (a quote inside is doubled).
std::string gnuplot_string(std::string_view text);

/// `words` joined by spaces as one gnuplot string, for words() and word(); no word may
/// hold a space.
std::string gnuplot_words(const std::vector<std::string>& words);

/// Runs `script` (a .gp file's text) in gnuplot with `variables` assigned through -e, the
/// terminal set to pngcairo and the output to a temporary PNG, then moves it onto `png`
/// atomically. The script must not set the terminal or the output. Throws OutputError
/// naming `png` when gnuplot is missing or fails. `size` is the PNG's width and height.
void render_gnuplot(const std::filesystem::path& png, std::string_view script,
                    const std::vector<GnuplotVariable>& variables,
                    std::pair<int, int> size = {1200, 750});

}  // namespace wedge
