// `wedgeview bench`'s summary on the terminal, a line per run and per target, printed
// from the report's structs (viewer/bench/report.h) with the limits of
// viewer/bench/limits.h.
#pragma once

#include <cstdio>

#include "viewer/bench/report.h"

namespace wedge::viewer {

/// Prints a line per run of `report` (frame time, RMS, max, share over 0.05, draw calls),
/// then a line per target with its measured figure and its limit.
void print_bench_summary(const BenchReport& report, std::FILE* out);

/// Prints a line per growth row of `report`, then, with a shadow-LOD comparison, a line
/// per penumbra-wedge method: LOD off against auto, in wedges and shadow-pass time.
void print_growth_summary(const BenchReport& report, std::FILE* out);

}  // namespace wedge::viewer
